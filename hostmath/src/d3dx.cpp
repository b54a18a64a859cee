#include "hostmath/d3dx.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstring>

namespace hostmath {

namespace {

using RowMajor4 = Eigen::Matrix<float, 4, 4, Eigen::RowMajor>;
Eigen::Map<RowMajor4> view(Matrix& m) {
  return Eigen::Map<RowMajor4>(&m.m[0][0]);
}
Eigen::Map<const RowMajor4> view(const Matrix& m) {
  return Eigen::Map<const RowMajor4>(&m.m[0][0]);
}
Eigen::Vector3f v3(const Vector3& v) {
  return {v.x, v.y, v.z};
}
Vector3 v3(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}

Matrix from(const RowMajor4& e) {
  Matrix m;
  view(m) = e;
  return m;
}

Matrix rows(std::initializer_list<float> values) {
  Matrix m;
  auto it = values.begin();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.m[r][c] = *it++;
  return m;
}

// The view matrix shared by LookAtLH/RH once the z axis is chosen.
Matrix look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& zaxis, const Vector3& up) {
  Eigen::Vector3f x = v3(up).cross(zaxis).normalized();
  Eigen::Vector3f y = zaxis.cross(x);
  return rows({x.x(), y.x(), zaxis.x(), 0, x.y(), y.y(), zaxis.y(), 0, x.z(), y.z(), zaxis.z(), 0,
               -x.dot(eye), -y.dot(eye), -zaxis.dot(eye), 1});
}

}  // namespace

bool Matrix::operator==(const Matrix& o) const {
  return std::memcmp(m, o.m, sizeof m) == 0;
}

Matrix MatrixIdentity() {
  return Matrix();
}
bool MatrixIsIdentity(const Matrix& m) {
  return m == Matrix();
}
Matrix MatrixMultiply(const Matrix& a, const Matrix& b) {
  return from(view(a) * view(b));
}
Matrix MatrixMultiplyTranspose(const Matrix& a, const Matrix& b) {
  return from((view(a) * view(b)).transpose());
}
Matrix MatrixTranspose(const Matrix& m) {
  return from(view(m).transpose());
}
float MatrixDeterminant(const Matrix& m) {
  return view(m).determinant();
}

std::optional<Matrix> MatrixInverse(const Matrix& m, float* determinant) {
  float det = view(m).determinant();
  if (determinant) *determinant = det;
  if (det == 0.0f) return std::nullopt;  // D3DX tests exactly zero
  return from(view(m).inverse());
}

Matrix MatrixTranslation(float x, float y, float z) {
  return rows({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1});
}
Matrix MatrixScaling(float sx, float sy, float sz) {
  return rows({sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, sz, 0, 0, 0, 0, 1});
}
Matrix MatrixRotationX(float a) {
  float c = std::cos(a), s = std::sin(a);
  return rows({1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1});
}
Matrix MatrixRotationY(float a) {
  float c = std::cos(a), s = std::sin(a);
  return rows({c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1});
}
Matrix MatrixRotationZ(float a) {
  float c = std::cos(a), s = std::sin(a);
  return rows({c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}
Matrix MatrixRotationAxis(const Vector3& axis, float angle) {
  // Row-vector form: the transpose of Eigen's (column-vector) angle-axis rotation.
  Eigen::Matrix3f r =
      Eigen::AngleAxisf(angle, v3(axis).normalized()).toRotationMatrix().transpose();
  Matrix m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] = r(i, j);
  return m;
}
Matrix MatrixRotationYawPitchRoll(float yaw, float pitch, float roll) {
  // Roll about z, then pitch about x, then yaw about y (row vectors multiply left to right).
  return MatrixMultiply(MatrixMultiply(MatrixRotationZ(roll), MatrixRotationX(pitch)),
                        MatrixRotationY(yaw));
}
Matrix MatrixRotationQuaternion(const Quaternion& q) {
  float x = q.x, y = q.y, z = q.z, w = q.w;
  return rows({1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
               2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
               2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0, 0, 0, 0, 1});
}
Matrix MatrixLookAtLH(const Vector3& eye, const Vector3& at, const Vector3& up) {
  return look_at(v3(eye), (v3(at) - v3(eye)).normalized(), up);
}
Matrix MatrixLookAtRH(const Vector3& eye, const Vector3& at, const Vector3& up) {
  return look_at(v3(eye), (v3(eye) - v3(at)).normalized(), up);
}
Matrix MatrixPerspectiveFovLH(float fovy, float aspect, float zn, float zf) {
  float ys = 1.0f / std::tan(fovy / 2), xs = ys / aspect;
  return rows({xs, 0, 0, 0, 0, ys, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0, -zn * zf / (zf - zn), 0});
}
Matrix MatrixPerspectiveFovRH(float fovy, float aspect, float zn, float zf) {
  float ys = 1.0f / std::tan(fovy / 2), xs = ys / aspect;
  return rows({xs, 0, 0, 0, 0, ys, 0, 0, 0, 0, zf / (zn - zf), -1, 0, 0, zn * zf / (zn - zf), 0});
}
Matrix MatrixPerspectiveLH(float w, float h, float zn, float zf) {
  return rows({2 * zn / w, 0, 0, 0, 0, 2 * zn / h, 0, 0, 0, 0, zf / (zf - zn), 1, 0, 0,
               zn * zf / (zn - zf), 0});
}
Matrix MatrixPerspectiveRH(float w, float h, float zn, float zf) {
  return rows({2 * zn / w, 0, 0, 0, 0, 2 * zn / h, 0, 0, 0, 0, zf / (zn - zf), -1, 0, 0,
               zn * zf / (zn - zf), 0});
}
Matrix MatrixPerspectiveOffCenterLH(float l, float r, float b, float t, float zn, float zf) {
  return rows({2 * zn / (r - l), 0, 0, 0, 0, 2 * zn / (t - b), 0, 0, (l + r) / (l - r),
               (t + b) / (b - t), zf / (zf - zn), 1, 0, 0, zn * zf / (zn - zf), 0});
}
Matrix MatrixPerspectiveOffCenterRH(float l, float r, float b, float t, float zn, float zf) {
  return rows({2 * zn / (r - l), 0, 0, 0, 0, 2 * zn / (t - b), 0, 0, (l + r) / (r - l),
               (t + b) / (t - b), zf / (zn - zf), -1, 0, 0, zn * zf / (zn - zf), 0});
}
Matrix MatrixOrthoLH(float w, float h, float zn, float zf) {
  return rows({2 / w, 0, 0, 0, 0, 2 / h, 0, 0, 0, 0, 1 / (zf - zn), 0, 0, 0, zn / (zn - zf), 1});
}
Matrix MatrixOrthoRH(float w, float h, float zn, float zf) {
  return rows({2 / w, 0, 0, 0, 0, 2 / h, 0, 0, 0, 0, 1 / (zn - zf), 0, 0, 0, zn / (zn - zf), 1});
}
Matrix MatrixOrthoOffCenterLH(float l, float r, float b, float t, float zn, float zf) {
  return rows({2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, 1 / (zf - zn), 0,
               (l + r) / (l - r), (t + b) / (b - t), zn / (zn - zf), 1});
}
Matrix MatrixOrthoOffCenterRH(float l, float r, float b, float t, float zn, float zf) {
  return rows({2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, 1 / (zn - zf), 0,
               (l + r) / (l - r), (t + b) / (b - t), zn / (zn - zf), 1});
}

std::optional<Decomposition> MatrixDecompose(const Matrix& m) {
  Decomposition d;
  d.translation = {m.m[3][0], m.m[3][1], m.m[3][2]};
  float s[3];
  for (int r = 0; r < 3; ++r) s[r] = Eigen::Vector3f(m.m[r][0], m.m[r][1], m.m[r][2]).norm();
  if (s[0] == 0 || s[1] == 0 || s[2] == 0) return std::nullopt;
  d.scale = {s[0], s[1], s[2]};
  Matrix rot;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot.m[r][c] = m.m[r][c] / s[r];
  d.rotation = QuaternionRotationMatrix(rot);
  return d;
}

float Vec3Dot(const Vector3& a, const Vector3& b) {
  return v3(a).dot(v3(b));
}
Vector3 Vec3Cross(const Vector3& a, const Vector3& b) {
  return v3(v3(a).cross(v3(b)));
}
float Vec3Length(const Vector3& v) {
  return v3(v).norm();
}
Vector3 Vec3Normalize(const Vector3& v) {
  float n = v3(v).norm();
  return n == 0 ? Vector3{} : v3(v3(v) / n);
}
Vector3 Vec3Lerp(const Vector3& a, const Vector3& b, float s) {
  return v3(v3(a) + s * (v3(b) - v3(a)));
}
Vector4 Vec4Transform(const Vector4& v, const Matrix& m) {
  Eigen::RowVector4f r = Eigen::RowVector4f(v.x, v.y, v.z, v.w) * view(m);
  return {r(0), r(1), r(2), r(3)};
}
Vector4 Vec3Transform(const Vector3& v, const Matrix& m) {
  return Vec4Transform({v.x, v.y, v.z, 1}, m);
}
Vector3 Vec3TransformCoord(const Vector3& v, const Matrix& m) {
  Vector4 r = Vec3Transform(v, m);
  return {r.x / r.w, r.y / r.w, r.z / r.w};
}
Vector3 Vec3TransformNormal(const Vector3& v, const Matrix& m) {
  Vector4 r = Vec4Transform({v.x, v.y, v.z, 0}, m);
  return {r.x, r.y, r.z};
}

Quaternion QuaternionRotationAxis(const Vector3& axis, float angle) {
  Eigen::Vector3f a = v3(axis).normalized() * std::sin(angle / 2);
  return {a.x(), a.y(), a.z(), std::cos(angle / 2)};
}
Quaternion QuaternionMultiply(const Quaternion& a, const Quaternion& b) {
  // D3DX: the rotation a followed by b, i.e. the Hamilton product b * a.
  Eigen::Quaternionf r =
      Eigen::Quaternionf(b.w, b.x, b.y, b.z) * Eigen::Quaternionf(a.w, a.x, a.y, a.z);
  return {r.x(), r.y(), r.z(), r.w()};
}
Quaternion QuaternionNormalize(const Quaternion& q) {
  Eigen::Quaternionf r(q.w, q.x, q.y, q.z);
  r.normalize();
  return {r.x(), r.y(), r.z(), r.w()};
}
Quaternion QuaternionRotationMatrix(const Matrix& m) {
  // m is the row-vector (transposed) rotation; Eigen wants the column-vector one.
  Eigen::Matrix3f r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m.m[j][i];
  Eigen::Quaternionf q(r);
  return {q.x(), q.y(), q.z(), q.w()};
}
Quaternion QuaternionSlerp(const Quaternion& a, const Quaternion& b, float t) {
  Eigen::Quaternionf r =
      Eigen::Quaternionf(a.w, a.x, a.y, a.z).slerp(t, Eigen::Quaternionf(b.w, b.x, b.y, b.z));
  return {r.x(), r.y(), r.z(), r.w()};
}

}  // namespace hostmath
