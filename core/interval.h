#pragma once
// Interval arithmetic with outward rounding: every result contains every value the operation can
// take on its inputs, one ulp wider than the rounded ends. `maybeNaN` records an
// operation outside its domain (the square root of a possibly negative number).
#include "box.h"
#include "free_form.h"
#include "quadratic.h"

namespace fm {

template <class T> struct Interval {
  T lo, hi;
  bool maybeNaN = false;

  FM_CPU_GPU static Interval Point(T x) { return {x, x, false}; }
  FM_CPU_GPU bool Contains(T x) const { return lo <= x && x <= hi; }
};

// One ulp outward: results computed in rounding-to-nearest are within half an ulp.
template <class T> FM_CPU_GPU inline T Down(T x) { return std::nextafter(x, -Infinity<T>()); }
template <class T> FM_CPU_GPU inline T Up(T x) { return std::nextafter(x, Infinity<T>()); }

template <class T> FM_CPU_GPU inline Interval<T> operator+(Interval<T> a, Interval<T> b) {
  return {Down(a.lo + b.lo), Up(a.hi + b.hi), a.maybeNaN || b.maybeNaN};
}

template <class T> FM_CPU_GPU inline Interval<T> operator-(Interval<T> a) {
  return {-a.hi, -a.lo, a.maybeNaN};  // exact
}

template <class T> FM_CPU_GPU inline Interval<T> operator-(Interval<T> a, Interval<T> b) {
  return a + (-b);
}

template <class T> FM_CPU_GPU inline Interval<T> operator*(Interval<T> a, Interval<T> b) {
  const T p0 = a.lo * b.lo, p1 = a.lo * b.hi, p2 = a.hi * b.lo, p3 = a.hi * b.hi;
  T lo = Down(Min(Min(p0, p1), Min(p2, p3)));
  if (a.lo >= T(0) && b.lo >= T(0)) lo = Max(lo, T(0));  // a product of non-negatives
  return {lo, Up(Max(Max(p0, p1), Max(p2, p3))), a.maybeNaN || b.maybeNaN};
}

template <class T> FM_CPU_GPU inline Interval<T> operator*(T s, Interval<T> a) {
  const T p0 = s * a.lo, p1 = s * a.hi;
  return {Down(Min(p0, p1)), Up(Max(p0, p1)), a.maybeNaN};
}

// x², which unlike x·x knows both factors are the same: [-1, 2]² = [0, 4], not [-2, 4].
template <class T> FM_CPU_GPU inline Interval<T> Square(Interval<T> a) {
  const T l2 = a.lo * a.lo, h2 = a.hi * a.hi;
  if (a.lo >= T(0)) return {Max(Down(l2), T(0)), Up(h2), a.maybeNaN};
  if (a.hi <= T(0)) return {Max(Down(h2), T(0)), Up(l2), a.maybeNaN};
  return {T(0), Up(Max(l2, h2)), a.maybeNaN};
}

template <class T> FM_CPU_GPU inline Interval<T> Sqrt(Interval<T> a) {
  const bool negative = a.lo < T(0);
  const T lo = negative ? T(0) : Down(Sqrt(a.lo));
  return {Max(lo, T(0)), Up(Sqrt(Max(a.hi, T(0)))), a.maybeNaN || negative};
}

template <class T> FM_CPU_GPU inline Interval<T> Min(Interval<T> a, Interval<T> b) {
  return {Min(a.lo, b.lo), Min(a.hi, b.hi), a.maybeNaN || b.maybeNaN};
}

template <class T> FM_CPU_GPU inline Interval<T> Max(Interval<T> a, Interval<T> b) {
  return {Max(a.lo, b.lo), Max(a.hi, b.hi), a.maybeNaN || b.maybeNaN};
}

// x^k for k >= 1 (k = 0 gives the point 1): even powers are non-negative.
template <class T> FM_CPU_GPU inline Interval<T> PowInt(Interval<T> a, int k) {
  if (k == 0) return Interval<T>::Point(T(1));
  if (k % 2 == 0) {  // (x²)^(k/2): every factor non-negative
    const Interval<T> sq = Square(a);
    Interval<T> r = sq;
    for (int i = 1; i < k / 2; ++i) r = r * sq;
    return r;
  }
  Interval<T> r = a;
  for (int i = 1; i < k; ++i) r = r * a;
  return r;
}

template <class T> FM_CPU_GPU inline Interval<T> AxisRange(const Box<T>& b, int axis) {
  return {b.lo[axis], b.hi[axis], false};
}

// The range of a quadric over a box, squares taken as squares.
template <class T> FM_CPU_GPU inline Interval<T> QuadricRange(const Quadric<T>& q, const Box<T>& b) {
  const Interval<T> x = AxisRange(b, 0), y = AxisRange(b, 1), z = AxisRange(b, 2);
  const T* c = q.c;
  return c[kXX] * Square(x) + c[kYY] * Square(y) + c[kZZ] * Square(z) + c[kXY] * (x * y) +
         c[kXZ] * (x * z) + c[kYZ] * (y * z) + c[kX] * x + c[kY] * y + c[kZ] * z +
         Interval<T>::Point(c[k0]);
}

// The range of a t² + b t + c over [ta, tb]: its values at the ends and at the vertex when the
// vertex lies inside, widened by a bound on the rounding of evaluating it (Horner, three
// operations: under 4 ulps of |a|t² + |b||t| + |c|).
template <class T>
FM_CPU_GPU inline Interval<T> QuadraticRange(const Quadratic<T>& q, T ta, T tb) {
  const T va = q(ta), vb = q(tb);
  T lo = Min(va, vb), hi = Max(va, vb);
  if (q.a != T(0)) {
    const T tv = -q.b / (T(2) * q.a);
    if (tv > ta && tv < tb) {
      const T vv = q(tv);
      lo = Min(lo, vv);
      hi = Max(hi, vv);
    }
  }
  const T m = Max(Abs(ta), Abs(tb));
  const T err = T(4) * Epsilon<T>() * ((Abs(q.a) * m + Abs(q.b)) * m + Abs(q.c));
  return {Down(lo - err), Up(hi + err), !(IsFinite(lo) && IsFinite(hi))};
}

// max(q, 0)^k over a range of q, for k >= 0; k = 0 is the step 0 / 1 (the one-sided slopes of
// max(q, 0)).
template <class T> FM_CPU_GPU inline Interval<T> PositivePartPower(Interval<T> q, int k) {
  if (k == 0) return {q.lo > T(0) ? T(1) : T(0), q.hi > T(0) ? T(1) : T(0), q.maybeNaN};
  return PowInt(Interval<T>{Max(q.lo, T(0)), Max(q.hi, T(0)), q.maybeNaN}, k);
}

// The intersection of two bounds of the same quantity.
template <class T> FM_CPU_GPU inline Interval<T> Meet(Interval<T> a, Interval<T> b) {
  return {Max(a.lo, b.lo), Min(a.hi, b.hi), a.maybeNaN || b.maybeNaN};
}

// Bounds of a function of t over a segment: its values and, where known, its slope.
template <class T> struct SegmentBound {
  Interval<T> value;
  Interval<T> slope;
  bool hasSlope;
};

// F(t) = B(t) + Σ f_i max(Q_i(t), 0)^k over [ta, tb], with B and the Q_i quadratics in t
// (`term(i, q, f)` gives the i-th, false to skip it). Two bounds, intersected: the natural one,
// each term's exact range summed, and the mean-value form F(m) + F'([ta, tb])·[ta − m, tb − m].
// The first is tight on long segments; the second shrinks quadratically with the segment, so
// near a simple crossing only the segments that hold it straddle zero.
template <class T, class Term>
FM_CPU_GPU inline SegmentBound<T> FreeFormSegment(const Quadratic<T>& base, int count,
                                                  const Term& term, int degree, T ta, T tb) {
  const T m = T(0.5) * (ta + tb);
  auto slope = [&](const Quadratic<T>& q) {  // 2at + b over [ta, tb]
    return QuadraticRange(Quadratic<T>{T(0), T(2) * q.a, q.b}, ta, tb);
  };
  Interval<T> natural = QuadraticRange(base, ta, tb);
  Interval<T> atMid = QuadraticRange(base, m, m);
  Interval<T> derivative = slope(base);
  for (int i = 0; i < count; ++i) {
    Quadratic<T> q;
    T f;
    if (!term(i, q, f)) continue;
    const Interval<T> range = QuadraticRange(q, ta, tb);
    if (!(range.hi > T(0))) continue;  // inactive on the whole segment
    natural = natural + f * PositivePartPower(range, degree);
    atMid = atMid + f * PositivePartPower(QuadraticRange(q, m, m), degree);
    const Interval<T> powerSlope = PositivePartPower(range, degree - 1) * slope(q);
    derivative = derivative + (f * T(degree)) * powerSlope;
  }
  const Interval<T> offset{Down(ta - m), Up(tb - m), false};
  return {Meet(natural, atMid + derivative * offset), derivative, true};
}

// The box b − origin, rounded outward.
template <class T> FM_CPU_GPU inline Box<T> LocalBox(const Box<T>& b, Vec3<T> origin) {
  Box<T> r;
  for (int k = 0; k < 3; ++k) {
    r.lo[k] = Down(b.lo[k] - origin[k]);
    r.hi[k] = Up(b.hi[k] - origin[k]);
  }
  return r;
}

// The range of a free form over a (world) box: max(Q_i, 0)^k is monotone in Q_i.
template <class T>
FM_CPU_GPU inline Interval<T> FreeFormRange(const FreeFormView<T>& ff, const Box<T>& world) {
  const Box<T> b = LocalBox(world, ff.origin);
  Interval<T> r = QuadricRange(ff.base, b);
  for (int i = 0; i < ff.perturbationCount; ++i) {
    const Interval<T> q = QuadricRange(ff.perturbations[i].quadric, b);
    if (!(q.hi > T(0))) continue;  // not active anywhere in the box
    r = r + ff.perturbations[i].factor * PositivePartPower(q, ff.degree);
  }
  return r;
}

}  // namespace fm
