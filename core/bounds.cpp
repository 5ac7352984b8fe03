#include "bounds.h"

#include "affine.h"

namespace fm {

QuadricSetBounds BoundsOfQuadricSet(const Quadric<double>& q) {
  const Mat3<double> a = QuadraticMatrix(q);
  const Mat3<double> negA = -a;
  // Sylvester's criterion on -A, with minors measured against the matrix's scale: a rotated slab
  // or cylinder (rank 1 or 2) has minors of rounding size, 1e-17 of its scale, whose sign means
  // nothing. A set that thin along an axis, 1e-12 of its other extents, is taken as unbounded.
  double scale2 = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) scale2 += negA[i][j] * negA[i][j];
  const double s = std::sqrt(scale2);
  const double m1 = negA[0][0];
  const double m2 = negA[0][0] * negA[1][1] - negA[0][1] * negA[1][0];
  const double m3 = glm::determinant(negA);
  constexpr double kRelative = 1e-12;
  if (!(m1 > kRelative * s && m2 > kRelative * s * s && m3 > kRelative * s * s * s))
    return {QuadricSetKind::Unbounded, {}};
  const Mat3<double> inv = glm::inverse(negA);
  const Vec3<double> center = 0.5 * (inv * LinearPart(q));  // -½A⁻¹L = ½(-A)⁻¹L
  const double peak = q.Value(center);
  if (peak < 0) return {QuadricSetKind::Empty, {}};
  const Vec3<double> half(std::sqrt(peak * inv[0][0]), std::sqrt(peak * inv[1][1]),
                          std::sqrt(peak * inv[2][2]));
  // Widen by a few ulps of the extent so rounding in the box never cuts the surface.
  const Vec3<double> pad = (glm::abs(center) + half) * 1e-12;
  return {QuadricSetKind::Bounded, {center - half - pad, center + half + pad}};
}

std::optional<Box<double>> AutomaticBounds(const Quadric<double>& base,
                                           std::span<const Perturbation<double>> perturbations) {
  Box<double> all{Vec3<double>(Infinity<double>()), Vec3<double>(-Infinity<double>())};
  auto include = [&](const Quadric<double>& q) {
    const QuadricSetBounds b = BoundsOfQuadricSet(q);
    if (b.kind == QuadricSetKind::Unbounded) return false;
    if (b.kind == QuadricSetKind::Bounded) {
      all.lo = glm::min(all.lo, b.box.lo);
      all.hi = glm::max(all.hi, b.box.hi);
    }
    return true;
  };
  if (!include(base)) return std::nullopt;
  for (const Perturbation<double>& p : perturbations)
    if (p.factor > 0 && !include(p.quadric)) return std::nullopt;
  return all;
}

}  // namespace fm
