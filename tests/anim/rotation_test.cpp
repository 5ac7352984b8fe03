// Euler angles to quaternions and back, shortest-arc slerp, and the continuity of interpolated
// angles across ±180° and through gimbal lock.
#include "anim/rotation.h"

#include <gtest/gtest.h>

#include <random>

#include "core/affine.h"

namespace fm {
namespace {

using V = Vec3<double>;

// The rotation part of the scene's own transform (core/affine.h), R = Rz Ry Rx.
Mat3<double> SceneRotation(V degrees) { return AffineFromTrs(V(0.0), degrees, V(1.0)).linear; }

double MaxDifference(const Mat3<double>& a, const Mat3<double>& b) {
  double d = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::fabs(a[c][r] - b[c][r]));
  return d;
}

TEST(Rotation, QuaternionsFromEulerMatchTheSceneTransform) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-400.0, 400.0);
  for (int i = 0; i < 500; ++i) {
    const V e(angle(rng), angle(rng), angle(rng));
    EXPECT_LT(MaxDifference(MatrixFromQuaternion(QuaternionFromEuler(e)), SceneRotation(e)), 1e-14)
        << e.x << " " << e.y << " " << e.z;
  }
}

TEST(Rotation, EulerFromQuaternionRoundTripsAndPrefersTheNearestAngles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-179.0, 179.0), yAngle(-89.0, 89.0);
  for (int i = 0; i < 500; ++i) {
    const V e(angle(rng), yAngle(rng), angle(rng));
    const V back = EulerFromQuaternion(QuaternionFromEuler(e), e);
    EXPECT_NEAR(back.x, e.x, 1e-9);
    EXPECT_NEAR(back.y, e.y, 1e-9);
    EXPECT_NEAR(back.z, e.z, 1e-9);
    // Near a reference a whole turn away, the same rotation is spelt a whole turn away.
    const V shifted = EulerFromQuaternion(QuaternionFromEuler(e), e + V(360.0, -720.0, 360.0));
    EXPECT_NEAR(shifted.x, e.x + 360.0, 1e-9);
    EXPECT_NEAR(shifted.y, e.y - 720.0, 1e-9);
    EXPECT_NEAR(shifted.z, e.z + 360.0, 1e-9);
  }
}

TEST(Rotation, EulerFromQuaternionIsExactNearAndInGimbalLock) {
  for (double y : {90.0, -90.0, 89.9999999, 90.0000001, 89.99, -89.999999999}) {
    const V e(30.0, y, -50.0);
    const Quaternion q = QuaternionFromEuler(e);
    const V back = EulerFromQuaternion(q, e);
    EXPECT_LT(MaxDifference(SceneRotation(back), SceneRotation(e)), 1e-12) << y;
  }
}

TEST(Rotation, HalfwayFromZeroToHalfATurnAboutYIsAQuarterTurn) {
  const Quaternion a = QuaternionFromEuler(V(0.0)), b = QuaternionFromEuler(V(0, 180, 0));
  EXPECT_NEAR(AngleBetweenDegrees(a, b), 180.0, 1e-12);
  const V half = EulerFromQuaternion(Slerp(a, b, 0.5), V(0.0));
  EXPECT_NEAR(half.x, 0.0, 1e-12);
  EXPECT_NEAR(half.y, 90.0, 1e-12);
  EXPECT_NEAR(half.z, 0.0, 1e-12);
  const V quarter = EulerFromQuaternion(Slerp(a, b, 0.25), V(0.0));
  EXPECT_NEAR(quarter.y, 45.0, 1e-12);
  // -180 is the same rotation but the other way round at exactly half a turn.
  const V other = EulerFromQuaternion(Slerp(a, QuaternionFromEuler(V(0, -180, 0)), 0.5), V(0.0));
  EXPECT_NEAR(other.y, -90.0, 1e-12);
}

TEST(Rotation, SlerpTakesTheShortWayAcrossPlusMinus180) {
  // 170° to −170° about z is a 20° turn through 180°, not 340° through 0.
  const V from(0, 0, 170), to(0, 0, -170);
  const Quaternion a = QuaternionFromEuler(from), b = QuaternionFromEuler(to);
  EXPECT_NEAR(AngleBetweenDegrees(a, b), 20.0, 1e-9);
  for (double u = 0.0; u <= 1.0; u += 0.125) {
    const V e = EulerFromQuaternion(Slerp(a, b, u), from);
    EXPECT_NEAR(e.z, 170.0 + 20.0 * u, 1e-9) << u;
    EXPECT_NEAR(e.x, 0.0, 1e-9);
    EXPECT_NEAR(e.y, 0.0, 1e-9);
  }
  // The same about y, where the twin Euler solution (x + 180, 180 − y, z + 180) must be chosen.
  const Quaternion c = QuaternionFromEuler(V(0, 170, 0)), d = QuaternionFromEuler(V(0, -170, 0));
  for (double u = 0.0; u <= 1.0; u += 0.125) {
    const V e = EulerFromQuaternion(Slerp(c, d, u), V(0, 170, 0));
    EXPECT_NEAR(e.y, 170.0 + 20.0 * u, 1e-9) << u;
    EXPECT_NEAR(e.x, 0.0, 1e-9);
    EXPECT_NEAR(e.z, 0.0, 1e-9);
  }
}

TEST(Rotation, SlerpTurnsAtAConstantRateAboutOneAxis) {
  const Quaternion a = QuaternionFromEuler(V(10, 20, 30)), b = QuaternionFromEuler(V(-40, 60, 5));
  const double total = AngleBetweenDegrees(a, b);
  for (double u : {-0.5, 0.1, 0.5, 0.9, 1.5}) {
    const Quaternion q = Slerp(a, b, u);
    EXPECT_NEAR(AngleBetweenDegrees(a, q), std::fabs(u) * total, 1e-9) << u;
    EXPECT_NEAR(AngleBetweenDegrees(q, b), std::fabs(1 - u) * total, 1e-9) << u;
  }
  EXPECT_LT(MaxDifference(MatrixFromQuaternion(Slerp(a, b, 1.0)), MatrixFromQuaternion(b)), 1e-14);
}

}  // namespace
}  // namespace fm
