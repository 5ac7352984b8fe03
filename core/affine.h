#pragma once
// Affine maps p = M x + m and their action on quadric coefficients (MATH.md §2).
#include "quadric.h"

namespace fm {

struct Affine {
  Mat3<double> linear{1.0};
  Vec3<double> offset{0.0};

  Vec3<double> operator()(Vec3<double> x) const { return linear * x + offset; }
};

inline Affine Compose(const Affine& outer, const Affine& inner) {
  return {outer.linear * inner.linear, outer.linear * inner.offset + outer.offset};
}

inline Affine Inverse(const Affine& a) {
  const Mat3<double> inv = glm::inverse(a.linear);
  return {inv, -(inv * a.offset)};
}

// worldFromObject = translate · rotate · scale, the rotation applied about x, then y, then z
// (R = Rz Ry Rx), angles in degrees.
Affine AffineFromTrs(Vec3<double> translate, Vec3<double> rotateDegrees, Vec3<double> scale);

// The quadric Q∘a, i.e. x ↦ Q(M x + m): A' = MᵀAM, L' = Mᵀ(2Am + L), q0' = Q(m).
Quadric<double> Substitute(const Quadric<double>& q, const Affine& a);

// A quadric given in object coordinates, expressed in world coordinates.
inline Quadric<double> ToWorld(const Quadric<double>& qObject, const Affine& worldFromObject) {
  return Substitute(qObject, Inverse(worldFromObject));
}

// Symmetric matrix A and linear part L of a quadric, and back.
Mat3<double> QuadraticMatrix(const Quadric<double>& q);
Vec3<double> LinearPart(const Quadric<double>& q);
Quadric<double> QuadricFromParts(const Mat3<double>& a, Vec3<double> l, double q0);

}  // namespace fm
