#include "core/blend.h"

#include <algorithm>
#include <cmath>

namespace fm {
namespace {

// The offsets feed bounding boxes, which must not clip the solid where h is computed slightly
// above its exact value near −c: round them a few ulps outward.
double Outward(double x) {
  return std::nextafter(x * (1 + 16 * Epsilon<double>()), Infinity<double>());
}

BlendReach UnionReach(double ca, double cb) {
  return {NodeOp::Union, Outward(ca), Outward(cb), true};
}
BlendReach IntersectionReach(double ca, double cb) {
  return {NodeOp::Intersection, Outward(ca), Outward(cb), true};
}

// R_α∪ is increasing, so with M = max(a, b) < 0 it is at most R_α∪(M, M) = κM,
// κ = (2 − sqrt(2 − 2α))/(1 + α) = 2/(2 + sqrt(2 − 2α)) (the second form does not cancel at α
// near −1). Hence h >= −c needs M >= −c/κ.
double InverseKappa(double alpha) { return 1 + std::sqrt((1 - alpha) / 2); }

}  // namespace

BlendReach ReachOf(const BlendOp<double>& op, double c) {
  const double* p = op.p;
  const double ln2 = std::log(2.0);
  switch (op.op) {
    case NodeOp::Leaf:
    case NodeOp::Subtraction:  // min(a, −b) <= a
      return {NodeOp::Leaf, Outward(c), Outward(c), true};
    case NodeOp::Negate:  // −a >= −c is a <= c: the outside of a solid, unbounded
      return {NodeOp::Leaf, 0, 0, false};
    case NodeOp::Union:
    case NodeOp::Morph:  // (1 − s)a + sb <= max(a, b) for s in [0, 1]
      return UnionReach(c, c);
    case NodeOp::RUnion: return UnionReach(c * InverseKappa(p[0]), c * InverseKappa(p[0]));
    case NodeOp::R0mUnion: {
      // Both operands negative: |R0| >= κ|M| and h = (a² + b²)^(1/2) >= |M|, so
      // |R0 h^m| >= κ|M|^(m+1), and h >= −c needs |M| <= (c/κ)^(1/(m+1)). m = 0 is R0 itself.
      const double reach = std::pow(c * InverseKappa(0), 1 / (p[0] + 1));
      return UnionReach(reach, reach);
    }
    case NodeOp::R0mIntersection: {
      // R0∩ <= min(a, b) < 0 and h >= |min|, so |R0∩ h^m| >= |min|^(m+1).
      const double reach = std::pow(c, 1 / (p[0] + 1));
      return IntersectionReach(reach, reach);
    }
    case NodeOp::RicciUnion: return UnionReach(c + ln2 / p[0], c + ln2 / p[0]);  // <= max + ln2/p
    case NodeOp::PaskoUnion: {  // R0 plus a bump of at most max(a0, 0)
      const double reach = (c + std::max(p[0], 0.0)) * InverseKappa(0);
      return UnionReach(reach, reach);
    }
    case NodeOp::PaskoIntersection:  // R0∩ <= min, plus a bump of at most max(a0, 0)
      return IntersectionReach(c + std::max(p[0], 0.0), c + std::max(p[0], 0.0));
    case NodeOp::SuperellipticUnion: {
      // The two terms must sum to 1 − c, so one is at least (1 − c)/2: (1 + a/r_a)^w >= (1 − c)/2.
      // From c >= 1 on, the flat −1 already reaches −c everywhere.
      if (c >= 1) return {NodeOp::Union, 0, 0, false};
      const double t = (1 - c) / 2;
      return UnionReach(p[0] * (1 - std::pow(t, 1 / p[2])), p[1] * (1 - std::pow(t, 1 / p[2])));
    }
    case NodeOp::SuperellipticIntersection:
      // 1 − (1 − a/r_a)₊^w − (…)_b >= −c needs (1 − a/r_a)^w <= 1 + c, and likewise for b.
      return IntersectionReach(p[0] * (std::pow(1 + c, 1 / p[2]) - 1),
                               p[1] * (std::pow(1 + c, 1 / p[2]) - 1));
    case NodeOp::LimingUnion:
      // −G(1, 1) = 2u − 1 wherever a <= −r_a and b <= −r_b: below −c only while c < 1 − 2u.
      if (c >= 1 - 2 * p[2]) return {NodeOp::Union, 0, 0, false};
      return UnionReach(p[0], p[1]);
    case NodeOp::SmoothUnion: return UnionReach(c + p[0] / 6, c + p[0] / 6);  // <= max + k/6
    case NodeOp::Intersection:
    case NodeOp::RIntersection:  // R_α∩ <= min: S >= max − α·min as S² − (max − α·min)² >= 0
    case NodeOp::RicciIntersection:
    case NodeOp::SmoothIntersection:
      return IntersectionReach(c, c);
    case NodeOp::LimingIntersection:
      // G(Ā, B̄) <= 1 − u, so value >= −c needs min(A, 0) >= −(c + 1 − u), and likewise B.
      return IntersectionReach(p[0] * (c + 1 - p[2]), p[1] * (c + 1 - p[2]));
  }
  return {NodeOp::Leaf, 0, 0, false};
}

}  // namespace fm
