// D3DX-compatible math: the types have D3DXMATRIX / D3DXVECTOR / D3DXQUATERNION's memory
// layout (so effect parameters take them as they are: Effect::set_matrix(h, &m.m[0][0])), and
// the functions D3DX's semantics: row vectors (v' = v M), translation in the fourth row, left-
// and right-handed variants, D3DXMatrixInverse returning null on a singular matrix.
// Computation goes through Eigen (mapped row-major views), so nothing is hand-rolled that
// Eigen does better.
#pragma once

#include <optional>

namespace hostmath {

struct Vector2 {
  float x = 0, y = 0;
};
struct Vector3 {
  float x = 0, y = 0, z = 0;
};
struct Vector4 {
  float x = 0, y = 0, z = 0, w = 0;
};
struct Quaternion {
  float x = 0, y = 0, z = 0, w = 1;
};
struct Matrix {  // D3DXMATRIX: m[row][column]
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  float& operator()(int r, int c) { return m[r][c]; }
  float operator()(int r, int c) const { return m[r][c]; }
  bool operator==(const Matrix& o) const;
};

static_assert(sizeof(Matrix) == 64 && sizeof(Vector4) == 16 && sizeof(Vector3) == 12 &&
              sizeof(Quaternion) == 16);

// ---- matrices (D3DXMatrix*) ----
Matrix MatrixIdentity();
bool MatrixIsIdentity(const Matrix& m);
Matrix MatrixMultiply(const Matrix& a, const Matrix& b);           // a * b
Matrix MatrixMultiplyTranspose(const Matrix& a, const Matrix& b);  // (a * b)^T
Matrix MatrixTranspose(const Matrix& m);
float MatrixDeterminant(const Matrix& m);
// nullopt when singular (D3DX returns NULL and leaves the output alone); `determinant` is set
// either way when given.
std::optional<Matrix> MatrixInverse(const Matrix& m, float* determinant = nullptr);
Matrix MatrixTranslation(float x, float y, float z);
Matrix MatrixScaling(float sx, float sy, float sz);
Matrix MatrixRotationX(float angle);
Matrix MatrixRotationY(float angle);
Matrix MatrixRotationZ(float angle);
Matrix MatrixRotationAxis(const Vector3& axis, float angle);
Matrix MatrixRotationYawPitchRoll(float yaw, float pitch, float roll);
Matrix MatrixRotationQuaternion(const Quaternion& q);
Matrix MatrixLookAtLH(const Vector3& eye, const Vector3& at, const Vector3& up);
Matrix MatrixLookAtRH(const Vector3& eye, const Vector3& at, const Vector3& up);
Matrix MatrixPerspectiveFovLH(float fovy, float aspect, float zn, float zf);
Matrix MatrixPerspectiveFovRH(float fovy, float aspect, float zn, float zf);
Matrix MatrixPerspectiveLH(float w, float h, float zn, float zf);
Matrix MatrixPerspectiveRH(float w, float h, float zn, float zf);
Matrix MatrixPerspectiveOffCenterLH(float l, float r, float b, float t, float zn, float zf);
Matrix MatrixPerspectiveOffCenterRH(float l, float r, float b, float t, float zn, float zf);
Matrix MatrixOrthoLH(float w, float h, float zn, float zf);
Matrix MatrixOrthoRH(float w, float h, float zn, float zf);
Matrix MatrixOrthoOffCenterLH(float l, float r, float b, float t, float zn, float zf);
Matrix MatrixOrthoOffCenterRH(float l, float r, float b, float t, float zn, float zf);
struct Decomposition {
  Vector3 scale;
  Quaternion rotation;
  Vector3 translation;
};
// nullopt when the matrix has a zero scale (D3DXMatrixDecompose fails).
std::optional<Decomposition> MatrixDecompose(const Matrix& m);

// ---- vectors (D3DXVec3*) ----
float Vec3Dot(const Vector3& a, const Vector3& b);
Vector3 Vec3Cross(const Vector3& a, const Vector3& b);
float Vec3Length(const Vector3& v);
Vector3 Vec3Normalize(const Vector3& v);  // zero stays zero, as D3DX
Vector3 Vec3Lerp(const Vector3& a, const Vector3& b, float s);
Vector4 Vec3Transform(const Vector3& v, const Matrix& m);        // (x, y, z, 1) M
Vector3 Vec3TransformCoord(const Vector3& v, const Matrix& m);   // divided by w
Vector3 Vec3TransformNormal(const Vector3& v, const Matrix& m);  // (x, y, z, 0) M
Vector4 Vec4Transform(const Vector4& v, const Matrix& m);

// ---- quaternions (D3DXQuaternion*) ----
Quaternion QuaternionRotationAxis(const Vector3& axis, float angle);
Quaternion QuaternionMultiply(const Quaternion& a, const Quaternion& b);  // rotation a then b
Quaternion QuaternionNormalize(const Quaternion& q);
Quaternion QuaternionRotationMatrix(const Matrix& m);
Quaternion QuaternionSlerp(const Quaternion& a, const Quaternion& b, float t);

}  // namespace hostmath
