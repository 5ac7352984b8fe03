#include "anim/rotation.h"

#include <cmath>
#include <numbers>

namespace fm {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kRadians = std::numbers::pi / 180.0;

Quaternion AboutAxis(int axis, double radians) {
  Quaternion q{std::cos(radians / 2.0), 0.0, 0.0, 0.0};
  const double s = std::sin(radians / 2.0);
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

Quaternion Normalized(Quaternion q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

Quaternion Conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

double Dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// `degrees` plus the multiple of 360 that brings it nearest `near`.
double Nearest(double degrees, double near) {
  return degrees + 360.0 * std::round((near - degrees) / 360.0);
}

// Row r, column c of a glm (column-major) matrix.
double At(const Mat3<double>& m, int r, int c) { return m[c][r]; }

}  // namespace

Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quaternion QuaternionFromEuler(Vec3<double> degrees) {
  const Vec3<double> r = degrees * kRadians;
  return Normalized(AboutAxis(2, r.z) * (AboutAxis(1, r.y) * AboutAxis(0, r.x)));
}

Mat3<double> MatrixFromQuaternion(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  // Columns of the matrix, glm being column-major.
  return Mat3<double>(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                      2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                      2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
}

double AngleBetweenDegrees(const Quaternion& a, const Quaternion& b) {
  const Quaternion r = Conjugate(a) * b;
  const double v = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  return 2.0 * std::atan2(v, std::fabs(r.w)) * kDegrees;
}

Quaternion Slerp(const Quaternion& a, Quaternion b, double u) {
  if (Dot(a, b) < 0.0) b = {-b.w, -b.x, -b.y, -b.z};
  const Quaternion r = Conjugate(a) * b;
  const double v = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  if (v == 0.0) return a;
  const double half = std::atan2(v, r.w) * u;
  const double s = std::sin(half) / v;
  return Normalized(a * Quaternion{std::cos(half), r.x * s, r.y * s, r.z * s});
}

Vec3<double> EulerFromQuaternion(const Quaternion& q, Vec3<double> nearDegrees) {
  const Mat3<double> m = MatrixFromQuaternion(q);
  // R = Rz Ry Rx: cos y = |(R00, R10)|, and z = atan2(R10, R00) unless cos y vanishes.
  const double cosY = std::hypot(At(m, 0, 0), At(m, 1, 0));
  double zs[2];
  int count = 0;
  if (cosY > 1e-9) {
    zs[count++] = std::atan2(At(m, 1, 0), At(m, 0, 0));
    zs[count++] = zs[0] + std::numbers::pi;
  } else {
    zs[count++] = nearDegrees.z * kRadians;
  }
  Vec3<double> best(0.0);
  double bestDistance = Infinity<double>();
  for (int i = 0; i < count; ++i) {
    // y and x are read from Ry Rx = Rz(z)ᵀ R, so that a rounding error in z is absorbed by x
    // near gimbal lock rather than added to it.
    const double cz = std::cos(zs[i]), sz = std::sin(zs[i]);
    auto rest = [&](int r, int c) {
      if (r == 0) return cz * At(m, 0, c) + sz * At(m, 1, c);
      if (r == 1) return -sz * At(m, 0, c) + cz * At(m, 1, c);
      return At(m, 2, c);
    };
    const double y = std::atan2(-rest(2, 0), rest(0, 0));
    const double x = std::atan2(-rest(1, 2), rest(1, 1));
    const Vec3<double> e(Nearest(x * kDegrees, nearDegrees.x), Nearest(y * kDegrees, nearDegrees.y),
                         Nearest(zs[i] * kDegrees, nearDegrees.z));
    const Vec3<double> d = e - nearDegrees;
    const double distance = glm::dot(d, d);
    if (distance < bestDistance) {
      best = e;
      bestDistance = distance;
    }
  }
  return best;
}

}  // namespace fm
