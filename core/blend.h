#pragma once
// Set operations and blends of two functions (MATH.md §5), all in the F >= 0 convention: each
// gives its value with both partial derivatives (normals by the chain rule), an interval bound
// (MATH.md §6), the side it collapses to over a region where it is decided, and how far outside
// its inputs' solids it can add material (for bounding boxes).
#include "interval.h"

namespace fm {

// The kinds of node of a density-function tree. Binary operators take (a, b) in that order.
enum class NodeOp : int {
  Leaf,          // a free form: pushes the value of leaf `TreeNode::leaf`
  Negate,        // -a: what a subtraction decided to its second side keeps
  Union,         // max(a, b)
  Intersection,  // min(a, b)
  Subtraction,   // min(a, -b)
  Morph,         // (1 - s) a + s b; p[0] = s in [0, 1]
  RUnion,        // Rvachev R_α union; p[0] = α in (-1, 1]
  RIntersection,
  R0mUnion,      // R0 · (a² + b²)^(m/2); p[0] = m >= 0
  R0mIntersection,
  RicciUnion,    // Ricci's p-norm on g = exp(-f), mapped back by -ln; p[0] = p > 0
  RicciIntersection,
  PaskoUnion,    // R0 + a0 / (1 + (a/a1)² + (b/a2)²); p = {a0, a1 > 0, a2 > 0}
  PaskoIntersection,
  SuperellipticUnion,  // (1 + a/r_a)₊^w + (1 + b/r_b)₊^w − 1; p = {r_a > 0, r_b > 0, w >= 1}
  SuperellipticIntersection,
  LimingUnion,  // G(Ā, B̄) + min(A, 0) + min(B, 0), G = (1 − u)AB − u(A + B − 1)²; p = {r_a, r_b, u}
  LimingIntersection,
  SmoothUnion,  // max(a, b) + h³k/6, h = max(k − |a − b|, 0)/k; p[0] = k > 0
  SmoothIntersection,
};

template <class T> struct BlendOp {
  NodeOp op = NodeOp::Union;
  T p[3] = {T(0), T(0), T(0)};

  template <class U> FM_CPU_GPU BlendOp<U> Cast() const {
    return {op, {U(p[0]), U(p[1]), U(p[2])}};
  }
};

// A binary operator's value and its partials ∂h/∂a, ∂h/∂b. Where a partial has no limit (R0 at
// a = b = 0) the documented finite choice is returned; never NaN for finite inputs.
template <class T> struct Blended {
  T value, da, db;
};

// Negate is unary: b is ignored and db is 0. Leaf is not an operator.
template <class T> FM_CPU_GPU Blended<T> ApplyBlend(const BlendOp<T>& op, T a, T b);

// Contains ApplyBlend(op, x, y).value for every x in a, y in b (outward rounded).
template <class T> FM_CPU_GPU Interval<T> BlendRange(const BlendOp<T>& op, Interval<T> a,
                                                     Interval<T> b);

// Over a region where a and b lie in the given ranges, the operator may equal one side exactly,
// bit for bit (max with a.lo >= b.hi is a; a smooth max with a.lo - b.hi >= k is a).
enum class Side : int { Both, First, Second, NegatedSecond };
template <class T> FM_CPU_GPU Side BlendDecided(const BlendOp<T>& op, Interval<T> a,
                                                Interval<T> b);

// {h(a, b) >= -c} for c >= 0 lies inside {a >= -ca} ∪ {b >= -cb} (combine == Union),
// {a >= -ca} ∩ {b >= -cb} (Intersection), or {a >= -ca} alone (First). `bounded` false: no such
// offsets exist (the operator adds material everywhere).
struct BlendReach {
  NodeOp combine;  // Union, Intersection or Leaf for "first only"
  double ca, cb;
  bool bounded;
};
BlendReach ReachOf(const BlendOp<double>& op, double c);

// ---------------------------------------------------------------------------------------------
// Definitions. Each intersection-like operator is the mirror h(a, b) = −g(−a, −b) of its union
// (R_α, Ricci, Pasko with a0 negated, superelliptic, smooth; Liming the other way round), so the
// two can never drift apart and share one interval bound and one decision rule.

namespace blend_detail {

template <class T> FM_CPU_GPU inline Blended<T> First(T a) { return {a, T(1), T(0)}; }
template <class T> FM_CPU_GPU inline Blended<T> Second(T b) { return {b, T(0), T(1)}; }

// h(a, b) = −g(−a, −b): the value negates, and ∂h/∂a (a, b) = ∂g/∂a (−a, −b).
template <class T> FM_CPU_GPU inline Blended<T> Mirrored(Blended<T> g) {
  return {-g.value, g.da, g.db};
}

template <class T> FM_CPU_GPU inline Blended<T> Morph(T a, T b, T s) {
  if (s == T(0)) return First(a);  // exactly A, even where b is huge or infinite
  if (s == T(1)) return Second(b);
  return {(T(1) - s) * a + s * b, T(1) - s, s};
}

// Rvachev's R_α union (a + b + S)/(1 + α), S = sqrt(a² + b² − 2αab).
template <class T> FM_CPU_GPU inline Blended<T> RvachevUnion(T a, T b, T alpha) {
  const T onePlusAlpha = T(1) + alpha;
  const T m = Max(Abs(a), Abs(b));
  // At a = b = 0 the gradient has no limit: ∂h/∂a = (1 + (a − αb)/S)/(1 + α) sweeps
  // [0, 2/(1 + α)] with the direction of approach. We return the mean over all directions,
  // 1/(1 + α) for both partials ((a − αb)/S is odd in the direction, so it averages to 0). The
  // same choice is made where S = 0 away from the origin (α = 1, a = b: the kink of the max).
  const T singular = T(1) / onePlusAlpha;
  if (!(m > T(0))) return {(a + b) / onePlusAlpha, singular, singular};
  const T x = a / m, y = b / m;  // |x|, |y| <= 1: nothing below squares out of range at 1e200
  T bigS, s;                      // S and S/m
  if (alpha == T(0)) {
    bigS = std::hypot(a, b);
    s = bigS / m;
  } else {
    // a² + b² − 2αab as a sum of non-negative terms, so with a small relative error even for α
    // near ±1: (a − b)² + 2(1 − α)ab for operands of one sign (where a − b cannot overflow),
    // (a + b)² − 2(1 + α)ab for opposite signs (where a + b cannot).
    T q;
    if ((a >= T(0)) == (b >= T(0))) {
      const T d = (a - b) / m;
      q = d * d + T(2) * (T(1) - alpha) * (x * y);
    } else {
      const T d = (a + b) / m;
      q = d * d - T(2) * onePlusAlpha * (x * y);
    }
    s = Sqrt(q);
    bigS = m * s;
  }
  T value;
  if (a + b < T(0)) {
    // a + b + S cancels here; (a + b + S)(a + b − S) = 2(1 + α)ab gives it as a quotient of
    // same-signed terms. The larger operand over the denominator is O(1), so 2ab never forms.
    const bool aLarger = Abs(a) >= Abs(b);
    const T big = aLarger ? a : b, small = aLarger ? b : a;
    value = T(2) * small * (big / (a + b - bigS));
  } else {
    value = (a + b + bigS) / onePlusAlpha;
  }
  if (!(s > T(0))) return {value, singular, singular};
  // ∂h/∂a = (1 + u/S)/(1 + α), u = a − αb. For u < 0 that cancels; S² − u² = (1 − α²)b² turns
  // it into (1 − α)b²/(S(S − u)). Likewise for b with v = b − αa. Evaluated in units of m.
  const T u = x - alpha * y, v = y - alpha * x;
  const T da = u >= T(0) ? (T(1) + u / s) / onePlusAlpha : (T(1) - alpha) * y * (y / (s * (s - u)));
  const T db = v >= T(0) ? (T(1) + v / s) / onePlusAlpha : (T(1) - alpha) * x * (x / (s * (s - v)));
  return {value, da, db};
}

// R0 · h^m with h = hypot(a, b) = (a² + b²)^(1/2).
template <class T> FM_CPU_GPU inline Blended<T> R0mUnion(T a, T b, T m) {
  const Blended<T> r = RvachevUnion(a, b, T(0));
  if (m == T(0)) return r;
  const T h = std::hypot(a, b);
  if (!(h > T(0))) return {T(0), T(0), T(0)};  // the C^m point: value and gradient vanish
  const T hm = Pow(h, m);
  // ∂/∂a (R0 h^m) = h^m (∂R0/∂a + m (R0/h)(a/h)); |R0/h| <= 1 + √2, so nothing overflows early.
  const T rh = r.value / h;
  const T value = r.value == T(0) ? T(0) : r.value * hm;  // 0, not 0·inf, where h^m overflows
  return {value, hm * (r.da + m * rh * (a / h)), hm * (r.db + m * rh * (b / h))};
}

// Ricci's p-norm is defined on positive g with inside g <= 1. The documented map from our
// F >= 0 convention is g = exp(−f) (f >= 0 exactly where g <= 1), and back F = −ln G. Then the
// union G = (g_a^(−p) + g_b^(−p))^(−1/p) becomes
//   F = (1/p) ln(exp(p a) + exp(p b)) = max(a, b) + (1/p) log1p(exp(−p |a − b|)),
// and the intersection G = (g_a^p + g_b^p)^(1/p) becomes min(a, b) − (1/p) log1p(exp(−p |a − b|)).
// This is the scaled evaluation M · (Σ (g_i/M)^p)^(1/p) in logarithms: the exponent is never
// positive, so p = 400 cannot overflow and p = 1e-3 cannot lose the max. The partials are the
// softmax weights 1/(1 + e) for the larger operand and e/(1 + e) for the other, e = exp(−p|a − b|).
template <class T> FM_CPU_GPU inline Blended<T> RicciUnion(T a, T b, T p) {
  const bool aLarger = a >= b;
  const T d = aLarger ? a - b : b - a;
  const T e = std::exp(-(p * d));
  // The correction underflowed: the max itself, bit for bit (RicciUnionDecided relies on this).
  if (e == T(0)) return aLarger ? First(a) : Second(b);
  const T value = (aLarger ? a : b) + std::log1p(e) / p;
  const T wBig = T(1) / (T(1) + e), wSmall = e / (T(1) + e);
  return aLarger ? Blended<T>{value, wBig, wSmall} : Blended<T>{value, wSmall, wBig};
}

// R0 union + a0 / (1 + (a/a1)² + (b/a2)²).
template <class T> FM_CPU_GPU inline Blended<T> PaskoUnion(T a, T b, T a0, T a1, T a2) {
  const Blended<T> r = RvachevUnion(a, b, T(0));
  const T ta = a / a1, tb = b / a2;
  const T den = T(1) + ta * ta + tb * tb;
  const T bump = a0 / den;
  if (!IsFinite(den)) return {r.value + bump, r.da, r.db};  // the bump and its slope are 0 there
  // ∂/∂a a0/den = −2 a0 (ta/a1)/den² = −2 bump (ta/den)/a1.
  return {r.value + bump, r.da - T(2) * bump * (ta / den) / a1,
          r.db - T(2) * bump * (tb / den) / a2};
}

// (1 + a/r_a)₊^w + (1 + b/r_b)₊^w − 1.
template <class T>
FM_CPU_GPU inline Blended<T> SuperellipticUnion(T a, T b, T ra, T rb, T w) {
  const T ta = Max(T(1) + a / ra, T(0)), tb = Max(T(1) + b / rb, T(0));
  // A clamped term has neither value nor slope (pow(0, w − 1) would be 1 at w = 1): where both
  // are clamped the value is the constant −1 and the gradient exactly 0, which callers detect.
  const T pa = ta > T(0) ? Pow(ta, w) : T(0), pb = tb > T(0) ? Pow(tb, w) : T(0);
  const T da = ta > T(0) ? w * (pa / ta) / ra : T(0), db = tb > T(0) ? w * (pb / tb) / rb : T(0);
  return {pa + pb - T(1), da, db};
}

// The seed's conic blend, G = (1 − u)·A·B − u·(A + B − 1)² with A = a/r_a, B = b/r_b, on the
// box 0 <= A, B <= 1, extended continuously: G(Ā, B̄) + min(A, 0) + min(B, 0), Ā and B̄ clamped
// to [0, 1]. Its zero set runs from (r_a, 0) to (0, r_b) inside the box and along the faces
// a = 0, b = 0 beyond it. Switching to min(a, b) outside the box instead would be discontinuous:
// on the face b = 0 min tends to 0 from below while G is −u(A − 1)², a limit of 0 that bounds
// cannot tell from a surface. Values are in units of r (A and B).
template <class T>
FM_CPU_GPU inline Blended<T> LimingIntersection(T a, T b, T ra, T rb, T u) {
  const T A = a / ra, B = b / rb;
  const T Ac = Clamp(A, T(0), T(1)), Bc = Clamp(B, T(0), T(1));
  const T c1 = T(1) - u;
  const T P = Ac + Bc - T(1);
  const T gA = c1 * Bc - T(2) * u * P, gB = c1 * Ac - T(2) * u * P;
  const T value = c1 * Ac * Bc - u * (P * P) + Min(A, T(0)) + Min(B, T(0));
  const T da = (A < T(0) ? T(1) : A < T(1) ? gA : T(0)) / ra;
  const T db = (B < T(0) ? T(1) : B < T(1) ? gB : T(0)) / rb;
  return {value, da, db};
}

// max(a, b) + h³k/6, h = max(k − |a − b|, 0)/k.
template <class T> FM_CPU_GPU inline Blended<T> SmoothUnion(T a, T b, T k) {
  const bool aLarger = a >= b;
  const T d = aLarger ? a - b : b - a;
  if (!(d < k)) return aLarger ? First(a) : Second(b);  // h = 0: the max itself, bit for bit
  const T h = (k - d) / k, h2 = h * h;
  const T value = (aLarger ? a : b) + h2 * h * k / T(6);
  const T wSmall = h2 / T(2), wBig = T(1) - wSmall;
  return aLarger ? Blended<T>{value, wBig, wSmall} : Blended<T>{value, wSmall, wBig};
}

}  // namespace blend_detail

template <class T> FM_CPU_GPU Blended<T> ApplyBlend(const BlendOp<T>& op, T a, T b) {
  using namespace blend_detail;
  const T* p = op.p;
  switch (op.op) {
    case NodeOp::Negate: return {-a, T(-1), T(0)};
    case NodeOp::Union: return a >= b ? First(a) : Second(b);
    case NodeOp::Intersection: return a <= b ? First(a) : Second(b);
    case NodeOp::Subtraction: return a <= -b ? First(a) : Blended<T>{-b, T(0), T(-1)};
    case NodeOp::Morph: return Morph(a, b, p[0]);
    case NodeOp::RUnion: return RvachevUnion(a, b, p[0]);
    case NodeOp::RIntersection: return Mirrored(RvachevUnion(-a, -b, p[0]));
    case NodeOp::R0mUnion: return R0mUnion(a, b, p[0]);
    case NodeOp::R0mIntersection: return Mirrored(R0mUnion(-a, -b, p[0]));
    case NodeOp::RicciUnion: return RicciUnion(a, b, p[0]);
    case NodeOp::RicciIntersection: return Mirrored(RicciUnion(-a, -b, p[0]));
    case NodeOp::PaskoUnion: return PaskoUnion(a, b, p[0], p[1], p[2]);
    case NodeOp::PaskoIntersection: return Mirrored(PaskoUnion(-a, -b, -p[0], p[1], p[2]));
    case NodeOp::SuperellipticUnion: return SuperellipticUnion(a, b, p[0], p[1], p[2]);
    case NodeOp::SuperellipticIntersection:
      return Mirrored(SuperellipticUnion(-a, -b, p[0], p[1], p[2]));
    case NodeOp::LimingUnion: return Mirrored(LimingIntersection(-a, -b, p[0], p[1], p[2]));
    case NodeOp::LimingIntersection: return LimingIntersection(a, b, p[0], p[1], p[2]);
    case NodeOp::SmoothUnion: return SmoothUnion(a, b, p[0]);
    case NodeOp::SmoothIntersection: return Mirrored(SmoothUnion(-a, -b, p[0]));
    case NodeOp::Leaf: break;
  }
  return First(a);  // Leaf is not an operator: the operand passes through
}

namespace blend_detail {

// Error allowance, in units of epsilon, per corner of a monotone bound. Each operator's
// evaluation above is within ρ(|h| + scale) of the exact h with ρ <= 11 half-ulps: every
// cancelling sum was rewritten as a sum of same-signed terms, so the error is relative to |h|
// plus a constant bounding the one term that can still cancel against the rest (Ricci's
// correction <= ln2/p, Pasko's bump <= |a0|, the superelliptic's 1, the smooth max's <= k/6),
// given as `scale` at each use. A computed sample is within that of its exact h, the exact h
// lies between the exact corners (h increases in both operands, and t − ρ|t| increases in t),
// and the computed corner is within that of the exact corner: 2ρ <= 11 epsilon, rounded up to
// 16. The absolute term covers results in the subnormal range, where errors are not relative.
inline constexpr int kBlendUlps = 16;

template <class T> FM_CPU_GPU inline T CornerSlack(T t, T scale, T ulps) {
  return ulps * Epsilon<T>() * (Abs(t) + scale) +
         T(kBlendUlps) * std::numeric_limits<T>::min();
}

// An end that came out NaN (inf − inf at an unbounded input) becomes infinite: conservative.
template <class T> FM_CPU_GPU inline Interval<T> NoNaNEnds(Interval<T> r) {
  if (!(r.lo == r.lo)) r.lo = -Infinity<T>();
  if (!(r.hi == r.hi)) r.hi = Infinity<T>();
  return r;
}

template <class T> FM_CPU_GPU inline Interval<T> Hull(Interval<T> a, Interval<T> b) {
  return {Min(a.lo, b.lo), Max(a.hi, b.hi), a.maybeNaN || b.maybeNaN};
}

// x/s for s > 0 and s/x for x > 0, outward. Rounded division is monotone, so these bound the
// computed quotients as well as the exact ones.
template <class T> FM_CPU_GPU inline Interval<T> DividedBy(Interval<T> x, T s) {
  return {Down(x.lo / s), Up(x.hi / s), x.maybeNaN};
}
template <class T> FM_CPU_GPU inline Interval<T> Over(T s, Interval<T> x) {
  const T q0 = s / x.lo, q1 = s / x.hi;
  return {Down(Min(q0, q1)), Up(Max(q0, q1)), x.maybeNaN};
}

// The bound of an operator increasing in both operands: its corners, widened by the rounding
// allowance above.
template <class T>
FM_CPU_GPU inline Interval<T> CornerRange(const BlendOp<T>& op, Interval<T> a, Interval<T> b,
                                          T scale, T ulps) {
  const T lo = ApplyBlend(op, a.lo, b.lo).value, hi = ApplyBlend(op, a.hi, b.hi).value;
  return NoNaNEnds(Interval<T>{Down(lo - CornerSlack(lo, scale, ulps)),
                               Up(hi + CornerSlack(hi, scale, ulps)), a.maybeNaN || b.maybeNaN});
}

template <class T> FM_CPU_GPU inline Interval<T> R0Range(Interval<T> a, Interval<T> b) {
  const BlendOp<T> r0{NodeOp::RUnion, {T(0), T(0), T(0)}};
  return CornerRange(r0, a, b, T(0), T(kBlendUlps));
}

// R0 · h^m is not monotone: R0's bound times the bound of h^m, h = hypot(a, b), which grows with
// |a| and |b|. The computed h is within 2 ulps of the exact one and pow within 2 ulps more.
template <class T> FM_CPU_GPU inline Interval<T> R0mUnionRange(Interval<T> a, Interval<T> b, T m) {
  const Interval<T> r0 = R0Range(a, b);
  if (m == T(0)) return r0;
  const T eps = Epsilon<T>();
  const T aMin = a.lo > T(0) ? a.lo : a.hi < T(0) ? -a.hi : T(0);
  const T bMin = b.lo > T(0) ? b.lo : b.hi < T(0) ? -b.hi : T(0);
  const T hLo = std::hypot(aMin, bMin) * (T(1) - T(8) * eps);
  const T aMax = Max(Abs(a.lo), Abs(a.hi)), bMax = Max(Abs(b.lo), Abs(b.hi));
  const T hHi = std::hypot(aMax, bMax) * (T(1) + T(8) * eps);
  const Interval<T> hm{Max(Down(Pow(hLo, m) * (T(1) - T(4) * eps)), T(0)),
                       Up(Pow(hHi, m) * (T(1) + T(4) * eps)), false};
  // 0·inf has no meaning as a bound: an unbounded factor gives the whole line.
  if (!IsFinite(r0.lo) || !IsFinite(r0.hi) || !IsFinite(hm.hi))
    return {-Infinity<T>(), Infinity<T>(), r0.maybeNaN};
  return NoNaNEnds(r0 * hm);
}

// The bump a0/(1 + ta² + tb²) has ∂/∂a = −2 a0 ta/(a1 den²), of size at most
// a0·3√3/(8 a1) = 0.6495 a0/a1. It opposes R0's slope only on the side where that slope is >= 1
// (a >= 0 for a union with a0 >= 0), so the union increases when 0 <= a0 <= 8/(3√3)·min(a1, a2),
// 8/(3√3) = 1.53960...; a0 < 0 is not monotone (at b = 0, a < 0 R0 is flat and the bump is not).
template <class T> FM_CPU_GPU inline bool PaskoUnionIncreases(T a0, T a1, T a2) {
  return a0 >= T(0) && a0 <= T(1.5396) * Min(a1, a2);
}

template <class T>
FM_CPU_GPU inline Interval<T> PaskoUnionRange(Interval<T> a, Interval<T> b, T a0, T a1, T a2) {
  if (PaskoUnionIncreases(a0, a1, a2)) {
    const BlendOp<T> op{NodeOp::PaskoUnion, {a0, a1, a2}};
    return CornerRange(op, a, b, T(2) * Abs(a0), T(kBlendUlps));
  }
  // Otherwise R0's bound plus the bump's natural extension, evaluated in the order ApplyBlend
  // evaluates it, so the bound holds for the computed value too.
  const Interval<T> ta = DividedBy(a, a1), tb = DividedBy(b, a2);
  const Interval<T> den = Interval<T>::Point(T(1)) + Square(ta) + Square(tb);
  return NoNaNEnds(R0Range(a, b) + Over(a0, den));
}

// The natural extension, in ApplyBlend's order: clamping and min(·, 0) are monotone.
template <class T>
FM_CPU_GPU inline Interval<T> LimingIntersectionRange(Interval<T> a, Interval<T> b, T ra, T rb,
                                                      T u) {
  const Interval<T> A = DividedBy(a, ra), B = DividedBy(b, rb);
  auto clamp = [](Interval<T> x) {
    return Interval<T>{Clamp(x.lo, T(0), T(1)), Clamp(x.hi, T(0), T(1)), x.maybeNaN};
  };
  auto negativePart = [](Interval<T> x) {
    return Interval<T>{Min(x.lo, T(0)), Min(x.hi, T(0)), x.maybeNaN};
  };
  const Interval<T> Ac = clamp(A), Bc = clamp(B);
  const Interval<T> one = Interval<T>::Point(T(1));
  const Interval<T> P = Ac + Bc - one;
  const Interval<T> g = (one - Interval<T>::Point(u)) * Ac * Bc - u * Square(P);
  return NoNaNEnds(g + negativePart(A) + negativePart(B));
}

// exp(−x) is 0 in T once x passes −ln(smallest subnormal) = (digits − min_exponent)·ln 2
// (744.4 in double, 103.3 in float); 5% more leaves any exp within a few ulps no room to
// return a subnormal instead.
template <class T> FM_CPU_GPU inline T RicciSaturation() {
  constexpr int bits = std::numeric_limits<T>::digits - std::numeric_limits<T>::min_exponent;
  return T(1.05) * T(bits) * T(0.6931471805599453) + T(2);
}

template <class T> FM_CPU_GPU inline Side RicciUnionDecided(Interval<T> a, Interval<T> b, T p) {
  // p·(a − b) >= p·(a.lo − b.hi) for the rounded products too (rounding is monotone), so exp
  // underflows to 0 at every sample and RicciUnion returns the larger operand itself.
  if (!(p > T(0))) return Side::Both;
  if (p * (a.lo - b.hi) >= RicciSaturation<T>()) return Side::First;
  if (p * (b.lo - a.hi) >= RicciSaturation<T>()) return Side::Second;
  return Side::Both;
}

template <class T> FM_CPU_GPU inline Side SmoothUnionDecided(Interval<T> a, Interval<T> b, T k) {
  // The rounded a − b is at least the rounded a.lo − b.hi, so SmoothUnion's d >= k test holds.
  if (!(k > T(0))) return Side::Both;
  if (a.lo - b.hi >= k) return Side::First;
  if (b.lo - a.hi >= k) return Side::Second;
  return Side::Both;
}

}  // namespace blend_detail

template <class T>
FM_CPU_GPU Interval<T> BlendRange(const BlendOp<T>& op, Interval<T> a, Interval<T> b) {
  using namespace blend_detail;
  const T* p = op.p;
  const T ulps = T(kBlendUlps);
  switch (op.op) {
    case NodeOp::Negate: return -a;
    case NodeOp::Union: return Max(a, b);  // min and max return an operand: exact
    case NodeOp::Intersection: return Min(a, b);
    case NodeOp::Subtraction: return Min(a, -b);
    case NodeOp::Morph: {
      if (p[0] == T(0)) return a;
      if (p[0] == T(1)) return b;
      // The natural extension in ApplyBlend's order; valid for any s, not only s in [0, 1].
      const Interval<T> oneMinusS = Interval<T>::Point(T(1)) - Interval<T>::Point(p[0]);
      return NoNaNEnds(oneMinusS * a + p[0] * b);
    }
    case NodeOp::RUnion:
    case NodeOp::RIntersection: return CornerRange(op, a, b, T(0), ulps);
    case NodeOp::R0mUnion: return R0mUnionRange(a, b, p[0]);
    case NodeOp::R0mIntersection: return -R0mUnionRange(-a, -b, p[0]);
    case NodeOp::RicciUnion:
    case NodeOp::RicciIntersection:
      return CornerRange(op, a, b, T(2) * T(0.6931471805599453) / p[0], ulps);
    case NodeOp::PaskoUnion: return PaskoUnionRange(a, b, p[0], p[1], p[2]);
    case NodeOp::PaskoIntersection: return -PaskoUnionRange(-a, -b, -p[0], p[1], p[2]);
    case NodeOp::SuperellipticUnion:
    case NodeOp::SuperellipticIntersection:
      // pow turns a relative error δ of its base into wδ: the allowance grows with w.
      return CornerRange(op, a, b, T(3), ulps * (p[2] + T(2)) / T(2));
    case NodeOp::LimingUnion: return -LimingIntersectionRange(-a, -b, p[0], p[1], p[2]);
    case NodeOp::LimingIntersection: return LimingIntersectionRange(a, b, p[0], p[1], p[2]);
    case NodeOp::SmoothUnion:
    case NodeOp::SmoothIntersection: return CornerRange(op, a, b, p[0], ulps);
    case NodeOp::Leaf: break;
  }
  return a;
}

template <class T>
FM_CPU_GPU Side BlendDecided(const BlendOp<T>& op, Interval<T> a, Interval<T> b) {
  using namespace blend_detail;
  if (a.maybeNaN || b.maybeNaN) return Side::Both;  // a NaN operand makes no comparison hold
  const T* p = op.p;
  switch (op.op) {
    case NodeOp::Union:
      if (a.lo >= b.hi) return Side::First;  // ties go to a, so >= here and > below
      if (b.lo > a.hi) return Side::Second;
      break;
    case NodeOp::Intersection:
      if (a.hi <= b.lo) return Side::First;
      if (b.hi < a.lo) return Side::Second;
      break;
    case NodeOp::Subtraction:
      if (a.hi <= -b.hi) return Side::First;
      if (-b.lo < a.lo) return Side::NegatedSecond;
      break;
    case NodeOp::Morph:
      if (p[0] == T(0)) return Side::First;
      if (p[0] == T(1)) return Side::Second;
      break;
    case NodeOp::RicciUnion: return RicciUnionDecided(a, b, p[0]);
    case NodeOp::RicciIntersection: return RicciUnionDecided(-a, -b, p[0]);
    case NodeOp::SmoothUnion: return SmoothUnionDecided(a, b, p[0]);
    case NodeOp::SmoothIntersection: return SmoothUnionDecided(-a, -b, p[0]);
    default: break;  // the others add or take material everywhere, if only a little
  }
  return Side::Both;
}

}  // namespace fm
