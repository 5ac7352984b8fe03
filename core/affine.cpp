#include "affine.h"

#include <numbers>

namespace fm {

Affine AffineFromTrs(Vec3<double> translate, Vec3<double> rotateDegrees, Vec3<double> scale) {
  const Vec3<double> r = rotateDegrees * (std::numbers::pi / 180.0);
  const double cx = std::cos(r.x), sx = std::sin(r.x);
  const double cy = std::cos(r.y), sy = std::sin(r.y);
  const double cz = std::cos(r.z), sz = std::sin(r.z);
  // glm matrices are column-major: m[col][row].
  Mat3<double> rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  Mat3<double> ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  Mat3<double> rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  Mat3<double> s(scale.x, 0, 0, 0, scale.y, 0, 0, 0, scale.z);
  return {rz * ry * rx * s, translate};
}

Mat3<double> QuadraticMatrix(const Quadric<double>& q) {
  const double* c = q.c;
  return Mat3<double>(c[kXX], 0.5 * c[kXY], 0.5 * c[kXZ],  //
                      0.5 * c[kXY], c[kYY], 0.5 * c[kYZ],  //
                      0.5 * c[kXZ], 0.5 * c[kYZ], c[kZZ]);
}

Vec3<double> LinearPart(const Quadric<double>& q) { return {q.c[kX], q.c[kY], q.c[kZ]}; }

Quadric<double> QuadricFromParts(const Mat3<double>& a, Vec3<double> l, double q0) {
  // Symmetrise so that rounding in MᵀAM cannot leave an asymmetric A.
  return {{a[0][0], a[1][1], a[2][2], a[0][1] + a[1][0], a[0][2] + a[2][0], a[1][2] + a[2][1], l.x,
           l.y, l.z, q0}};
}

Quadric<double> Substitute(const Quadric<double>& q, const Affine& map) {
  const Mat3<double> a = QuadraticMatrix(q);
  const Mat3<double> mt = glm::transpose(map.linear);
  const Mat3<double> a2 = mt * a * map.linear;
  const Vec3<double> l2 = mt * (2.0 * (a * map.offset) + LinearPart(q));
  return QuadricFromParts(a2, l2, q.Value(map.offset));
}

}  // namespace fm
