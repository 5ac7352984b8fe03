#include "shapes.h"

#include <numbers>

#include "affine.h"

namespace fm {
namespace {

// q(p) = (p-c)ᵀ A (p-c) + L·(p-c) + q0, expanded around the origin.
Quadric<double> Centered(const Mat3<double>& a, Vec3<double> l, double q0, Vec3<double> c) {
  return Substitute(QuadricFromParts(a, l, q0), Affine{Mat3<double>(1.0), -c});
}

Mat3<double> Outer(Vec3<double> a) { return glm::outerProduct(a, a); }

}  // namespace

Quadric<double> SphereQuadric(Vec3<double> center, double radius) {
  return EllipsoidQuadric(center, Vec3<double>(radius));
}

Quadric<double> EllipsoidQuadric(Vec3<double> center, Vec3<double> radii) {
  const Vec3<double> w = 1.0 / (radii * radii);
  const Mat3<double> a(-w.x, 0, 0, 0, -w.y, 0, 0, 0, -w.z);
  return Centered(a, Vec3<double>(0.0), 1.0, center);
}

Quadric<double> PlaneQuadric(Vec3<double> normal, double offset) {
  const Vec3<double> n = glm::normalize(normal);
  return QuadricFromParts(Mat3<double>(0.0), -n, offset);
}

Quadric<double> CylinderQuadric(Vec3<double> center, Vec3<double> axis, double radius) {
  const Vec3<double> n = glm::normalize(axis);
  const Mat3<double> perp = Mat3<double>(1.0) - Outer(n);
  return Centered(perp * (-1.0 / (radius * radius)), Vec3<double>(0.0), 1.0, center);
}

Quadric<double> ConeQuadric(Vec3<double> apex, Vec3<double> axis, double halfAngleDegrees) {
  const Vec3<double> n = glm::normalize(axis);
  const double c = std::cos(halfAngleDegrees * std::numbers::pi / 180.0);
  return Centered(Outer(n) - Mat3<double>(c * c), Vec3<double>(0.0), 0.0, apex);
}

Quadric<double> ParaboloidQuadric(Vec3<double> vertex, Vec3<double> axis, double radius) {
  const Vec3<double> n = glm::normalize(axis);
  const Mat3<double> perp = Mat3<double>(1.0) - Outer(n);
  return Centered(perp * (-1.0 / (radius * radius)), n, 0.0, vertex);
}

Quadric<double> HyperboloidQuadric(Vec3<double> center, Vec3<double> axis, double radius,
                                   double height, int sheets) {
  const Vec3<double> n = glm::normalize(axis);
  const Mat3<double> along = Outer(n) * (1.0 / (height * height));
  const Mat3<double> perp = (Mat3<double>(1.0) - Outer(n)) * (1.0 / (radius * radius));
  return Centered(along - perp, Vec3<double>(0.0), sheets == 2 ? -1.0 : 1.0, center);
}

}  // namespace fm
