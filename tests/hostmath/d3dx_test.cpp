// D3DX math against D3DX's documented formulas and independently computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "hostmath/d3dx.h"

namespace {

using namespace hostmath;
constexpr float kPi = 3.14159265358979f;

void expect_near(const Matrix& a, const Matrix& b, float tol = 1e-5f) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(a.m[r][c], b.m[r][c], tol) << "m[" << r << "][" << c << "]";
}
void expect_near(const Vector3& a, const Vector3& b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(D3DX, LayoutMatchesD3DXTypes) {
  Matrix t = MatrixTranslation(1, 2, 3);
  const float* f = &t.m[0][0];
  EXPECT_EQ(f[12], 1);  // translation in the fourth row: _41 _42 _43
  EXPECT_EQ(f[13], 2);
  EXPECT_EQ(f[14], 3);
  EXPECT_TRUE(MatrixIsIdentity(MatrixIdentity()));
  EXPECT_FALSE(MatrixIsIdentity(t));
}

TEST(D3DX, RowVectorsTransformLeftToRight) {
  // Scale then translate: v S T.
  Matrix m = MatrixMultiply(MatrixScaling(2, 3, 4), MatrixTranslation(1, 1, 1));
  expect_near(Vec3TransformCoord({1, 1, 1}, m), {3, 4, 5});
  expect_near(Vec3TransformNormal({1, 1, 1}, m), {2, 3, 4});  // no translation for normals
  Vector4 h = Vec3Transform({1, 0, 0}, m);
  EXPECT_FLOAT_EQ(h.w, 1);
  expect_near(MatrixMultiplyTranspose(MatrixScaling(2, 3, 4), MatrixTranslation(1, 1, 1)),
              MatrixTranspose(m));
}

TEST(D3DX, RotationsAreLeftHandedAndAgree) {
  // LH: rotating +x by +90 degrees about z gives +y; about y gives -z.
  expect_near(Vec3TransformCoord({1, 0, 0}, MatrixRotationZ(kPi / 2)), {0, 1, 0});
  expect_near(Vec3TransformCoord({1, 0, 0}, MatrixRotationY(kPi / 2)), {0, 0, -1});
  expect_near(Vec3TransformCoord({0, 1, 0}, MatrixRotationX(kPi / 2)), {0, 0, 1});
  expect_near(MatrixRotationAxis({1, 0, 0}, 0.7f), MatrixRotationX(0.7f));
  expect_near(MatrixRotationAxis({0, 2, 0}, 0.7f),
              MatrixRotationY(0.7f));  // the axis is normalized
  expect_near(MatrixRotationAxis({0, 0, 1}, -1.1f), MatrixRotationZ(-1.1f));
  Vector3 axis{1, 2, 3};
  expect_near(MatrixRotationQuaternion(QuaternionRotationAxis(axis, 0.9f)),
              MatrixRotationAxis(axis, 0.9f));
  // YawPitchRoll = roll (z), then pitch (x), then yaw (y).
  Matrix ypr = MatrixRotationYawPitchRoll(0.3f, -0.4f, 0.5f);
  expect_near(ypr, MatrixMultiply(MatrixMultiply(MatrixRotationZ(0.5f), MatrixRotationX(-0.4f)),
                                  MatrixRotationY(0.3f)));
  EXPECT_NEAR(MatrixDeterminant(ypr), 1, 1e-5f);
}

TEST(D3DX, QuaternionsComposeInD3DXOrder) {
  Quaternion a = QuaternionRotationAxis({0, 0, 1}, 0.4f),
             b = QuaternionRotationAxis({1, 0, 0}, 0.8f);
  // "a followed by b" == M(a) M(b) for row vectors.
  expect_near(MatrixRotationQuaternion(QuaternionMultiply(a, b)),
              MatrixMultiply(MatrixRotationQuaternion(a), MatrixRotationQuaternion(b)));
  Quaternion back = QuaternionRotationMatrix(MatrixRotationAxis({1, 2, 3}, 0.9f));
  Quaternion want = QuaternionRotationAxis({1, 2, 3}, 0.9f);
  EXPECT_NEAR(std::fabs(back.x * want.x + back.y * want.y + back.z * want.z + back.w * want.w), 1,
              1e-5f);
  Quaternion half = QuaternionSlerp(QuaternionRotationAxis({0, 1, 0}, 0),
                                    QuaternionRotationAxis({0, 1, 0}, 1.0f), 0.5f);
  expect_near(MatrixRotationQuaternion(half), MatrixRotationY(0.5f));
}

TEST(D3DX, InverseAndDeterminant) {
  Matrix m = MatrixMultiply(
      MatrixMultiply(MatrixScaling(2, 0.5f, 4), MatrixRotationYawPitchRoll(0.1f, 0.2f, 0.3f)),
      MatrixTranslation(5, -6, 7));
  float det = 0;
  auto inv = MatrixInverse(m, &det);
  ASSERT_TRUE(inv);
  EXPECT_NEAR(det, 4.0f, 1e-4f);  // 2 * 0.5 * 4, rotations have det 1
  expect_near(MatrixMultiply(m, *inv), MatrixIdentity(), 1e-5f);
  Matrix singular = MatrixScaling(1, 0, 1);
  det = 99;
  EXPECT_FALSE(MatrixInverse(singular, &det));
  EXPECT_EQ(det, 0.0f);
}

TEST(D3DX, PerspectiveMapsNearToZeroAndFarToOne) {
  const float zn = 0.5f, zf = 100;
  Matrix lh = MatrixPerspectiveFovLH(kPi / 3, 4.0f / 3, zn, zf);
  // D3DX's documented form: ys = cot(fov/2), xs = ys / aspect.
  float ys = 1 / std::tan(kPi / 6);
  EXPECT_NEAR(lh.m[1][1], ys, 1e-5f);
  EXPECT_NEAR(lh.m[0][0], ys * 3 / 4, 1e-5f);
  EXPECT_FLOAT_EQ(lh.m[2][3], 1);
  EXPECT_NEAR(Vec3TransformCoord({0, 0, zn}, lh).z, 0, 1e-6f);
  EXPECT_NEAR(Vec3TransformCoord({0, 0, zf}, lh).z, 1, 1e-5f);
  Matrix rh = MatrixPerspectiveFovRH(kPi / 3, 4.0f / 3, zn, zf);
  EXPECT_NEAR(Vec3TransformCoord({0, 0, -zn}, rh).z, 0, 1e-6f);  // RH looks down -z
  EXPECT_NEAR(Vec3TransformCoord({0, 0, -zf}, rh).z, 1, 1e-5f);
  Matrix p = MatrixPerspectiveLH(2, 1, 1, 10);
  expect_near(Vec3TransformCoord({1, 0.5f, 1}, p), {1, 1, 0});
  Matrix off = MatrixPerspectiveOffCenterLH(-1, 3, -2, 2, 1, 10);
  expect_near(Vec3TransformCoord({3, 2, 1}, off), {1, 1, 0});
  expect_near(Vec3TransformCoord({-1, -2, 1}, off), {-1, -1, 0});
  Matrix offr = MatrixPerspectiveOffCenterRH(-1, 3, -2, 2, 1, 10);
  expect_near(Vec3TransformCoord({3, 2, -1}, offr), {1, 1, 0});
}

TEST(D3DX, OrthographicProjections) {
  expect_near(Vec3TransformCoord({2, 1, 10}, MatrixOrthoLH(4, 2, 0, 10)), {1, 1, 1});
  expect_near(Vec3TransformCoord({2, 1, -10}, MatrixOrthoRH(4, 2, 0, 10)), {1, 1, 1});
  Matrix o = MatrixOrthoOffCenterLH(10, 20, -5, 5, 1, 3);
  expect_near(Vec3TransformCoord({10, -5, 1}, o), {-1, -1, 0});
  expect_near(Vec3TransformCoord({20, 5, 3}, o), {1, 1, 1});
  expect_near(Vec3TransformCoord({20, 5, -3}, MatrixOrthoOffCenterRH(10, 20, -5, 5, 1, 3)),
              {1, 1, 1});
}

TEST(D3DX, LookAtPutsTheTargetOnThePositiveOrNegativeZAxis) {
  Matrix lh = MatrixLookAtLH({0, 0, -5}, {0, 0, 0}, {0, 1, 0});
  expect_near(Vec3TransformCoord({0, 0, 0}, lh), {0, 0, 5});
  expect_near(Vec3TransformCoord({1, 0, 0}, lh), {1, 0, 5});
  Matrix rh = MatrixLookAtRH({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  expect_near(Vec3TransformCoord({0, 0, 0}, rh), {0, 0, -5});
  expect_near(Vec3TransformCoord({1, 0, 0}, rh), {1, 0, -5});
  Matrix any = MatrixLookAtLH({3, 4, 5}, {-1, 2, 0}, {0, 1, 0});
  EXPECT_NEAR(MatrixDeterminant(any), 1, 1e-5f);
}

TEST(D3DX, DecomposeRecoversScaleRotationTranslation) {
  Quaternion q = QuaternionRotationAxis({1, 1, 0}, 0.6f);
  Matrix m = MatrixMultiply(MatrixMultiply(MatrixScaling(2, 3, 4), MatrixRotationQuaternion(q)),
                            MatrixTranslation(7, 8, 9));
  auto d = MatrixDecompose(m);
  ASSERT_TRUE(d);
  expect_near(d->scale, {2, 3, 4});
  expect_near(d->translation, {7, 8, 9});
  EXPECT_NEAR(std::fabs(d->rotation.x * q.x + d->rotation.y * q.y + d->rotation.z * q.z +
                        d->rotation.w * q.w),
              1, 1e-5f);
  EXPECT_FALSE(MatrixDecompose(MatrixScaling(1, 0, 1)));
}

TEST(D3DX, Vectors) {
  EXPECT_FLOAT_EQ(Vec3Dot({1, 2, 3}, {4, 5, 6}), 32);
  expect_near(Vec3Cross({1, 0, 0}, {0, 1, 0}), {0, 0, 1});
  EXPECT_FLOAT_EQ(Vec3Length({3, 4, 0}), 5);
  expect_near(Vec3Normalize({0, 0, 2}), {0, 0, 1});
  expect_near(Vec3Normalize({0, 0, 0}), {0, 0, 0});
  expect_near(Vec3Lerp({0, 0, 0}, {2, 4, 6}, 0.25f), {0.5f, 1, 1.5f});
}

}  // namespace
