#pragma once
// Ray–free-form intersection: the first entry into the solid {F' >= 0} along o + t d, t in
// [tMin, tMax]. `exact` isolates roots on the polynomial pieces; `march` is the seed's uniform
// stepping with bisection; `interval` bisects t, dropping only segments proven outside.
#include "morph.h"
#include "polynomial.h"
#include "tree.h"

namespace fm {

enum class Method : int { Exact, March, Interval };

struct MarchSettings {
  int steps = 128;      // uniform samples over the ray's span inside the bounds
  int bisections = 24;  // bisections of the first bracket that changes sign
};

// Interval bisection along t: a segment is dropped only when its interval bound proves the
// function negative on it, so no crossing is ever skipped; the search stops at the first
// segment shorter than `tolerance` times the ray's span inside the object's box.
struct IntervalSettings {
  double tolerance = 1e-5;
};

struct TraceSettings {
  Method method = Method::Exact;
  MarchSettings march;
  IntervalSettings interval;
};

// Sorts a short array in place (insertion sort: no allocation, same order on every device).
template <class T> FM_CPU_GPU inline void SortAscending(T* v, int n) {
  for (int i = 1; i < n; ++i) {
    const T x = v[i];
    int j = i - 1;
    while (j >= 0 && v[j] > x) {
      v[j + 1] = v[j];
      --j;
    }
    v[j + 1] = x;
  }
}

// Along the ray every quadric is a quadratic in t; the free form is F(t) + Σ f_i max(Q_i(t),0)^k.
template <class T> struct RayRestriction {
  Quadratic<T> base;
  Quadratic<T> perturbation[kMaxPerturbations];
  T factor[kMaxPerturbations];
  bool positive[kMaxPerturbations];  // positive all along the ray: no roots to break at
  int count;
  int degree;

  FM_CPU_GPU void Set(const FreeFormView<T>& ff, Vec3<T> world, Vec3<T> d) {
    const Vec3<T> o = world - ff.origin;
    base = ff.base.OnRay(o, d);
    count = ff.perturbationCount;
    degree = ff.degree;
    for (int i = 0; i < count; ++i) {
      perturbation[i] = ff.perturbations[i].quadric.OnRay(o, d);
      factor[i] = ff.perturbations[i].factor;
      positive[i] = ff.perturbations[i].positive;
    }
  }

  FM_CPU_GPU T operator()(T t) const {
    T value = base(t);
    for (int i = 0; i < count; ++i) {
      const T q = perturbation[i](t);
      if (q > T(0)) value += factor[i] * PowInt(q, degree);
    }
    return value;
  }

  // Breaks: roots of the base (its sign is then constant on a piece) and of every Q_i (the set
  // of active perturbations is then constant on a piece), strictly inside (tMin, tMax).
  FM_CPU_GPU int AddBreaks(T* breaks, int n, T tMin, T tMax) const {
    auto add = [&](const Quadratic<T>& q) {
      T r0, r1;
      const int roots = SolveQuadratic(q.a, q.b, q.c, r0, r1);
      if (roots >= 1 && r0 > tMin && r0 < tMax) breaks[n++] = r0;
      if (roots >= 2 && r1 > tMin && r1 < tMax && r1 != r0) breaks[n++] = r1;
    };
    add(base);
    for (int i = 0; i < count; ++i)
      if (!positive[i]) add(perturbation[i]);
    return n;
  }

  // Which perturbations are active on a piece (no break inside) around `mid`, and whether the
  // piece may hold solid at all: outside {F >= 0} and every active positive perturbation,
  // F' <= F < 0.
  FM_CPU_GPU bool Candidate(T mid, bool* active) const {
    bool candidate = base(mid) >= T(0);
    for (int i = 0; i < count; ++i) {
      active[i] = positive[i] || perturbation[i](mid) > T(0);
      candidate |= active[i] && factor[i] > T(0);
    }
    return candidate;
  }

  // p += weight · (the piece on [ta, tb] as a polynomial in u = (t - ta)/(tb - ta)).
  FM_CPU_GPU void AddPiece(T ta, T tb, const bool* active, T weight, Poly<T>& p) const {
    const T h = tb - ta;
    auto local = [&](const Quadratic<T>& q, T& c0, T& c1, T& c2) {
      c0 = q(ta);
      c1 = (T(2) * q.a * ta + q.b) * h;
      c2 = q.a * h * h;
    };
    T c0, c1, c2;
    local(base, c0, c1, c2);
    AddScaledQuadraticPower(p, c0, c1, c2, 1, weight);
    for (int i = 0; i < count; ++i) {
      if (!active[i]) continue;
      local(perturbation[i], c0, c1, c2);
      AddScaledQuadraticPower(p, c0, c1, c2, degree, weight * factor[i]);
    }
  }

  // The piece on [ta, tb], or false when it provably holds no solid.
  FM_CPU_GPU bool Piece(T ta, T tb, Poly<T>& p) const {
    bool active[kMaxPerturbations];
    if (!Candidate(T(0.5) * (ta + tb), active)) return false;
    p.degree = 0;
    p.c[0] = T(0);
    AddPiece(ta, tb, active, T(1), p);
    return true;
  }

  // Whether F' may be >= 0 at t: false is a proof that it is not.
  FM_CPU_GPU bool MayBeInside(T t) const { return base(t) >= T(0) && (*this)(t) >= T(0); }

  // Contains F'(t) and its slope for every t in [ta, tb].
  FM_CPU_GPU SegmentBound<T> Range(T ta, T tb) const {
    auto term = [&](int i, Quadratic<T>& q, T& f) {
      q = perturbation[i];
      f = factor[i];
      return true;
    };
    return FreeFormSegment(base, count, term, degree, ta, tb);
  }
};

// A function morph along the ray: (1 − s)·F_from(t) + s·F_to(t) with s in (0, 1), again
// piecewise polynomial. It can be >= 0 only where one of the two can.
template <class T> struct MorphRestriction {
  RayRestriction<T> from, to;
  T s;

  FM_CPU_GPU T operator()(T t) const { return (T(1) - s) * from(t) + s * to(t); }

  FM_CPU_GPU int AddBreaks(T* breaks, int n, T tMin, T tMax) const {
    return to.AddBreaks(breaks, from.AddBreaks(breaks, n, tMin, tMax), tMin, tMax);
  }

  FM_CPU_GPU bool Piece(T ta, T tb, Poly<T>& p) const {
    const T mid = T(0.5) * (ta + tb);
    bool activeFrom[kMaxPerturbations], activeTo[kMaxPerturbations];
    const bool a = from.Candidate(mid, activeFrom);
    const bool b = to.Candidate(mid, activeTo);
    if (!a && !b) return false;
    p.degree = 0;
    p.c[0] = T(0);
    from.AddPiece(ta, tb, activeFrom, T(1) - s, p);
    to.AddPiece(ta, tb, activeTo, s, p);
    return true;
  }

  FM_CPU_GPU bool MayBeInside(T t) const { return (*this)(t) >= T(0); }

  FM_CPU_GPU SegmentBound<T> Range(T ta, T tb) const {
    const SegmentBound<T> a = from.Range(ta, tb), b = to.Range(ta, tb);
    const T u = T(1) - s;
    return {u * a.value + s * b.value, u * a.slope + s * b.slope, true};
  }
};

// Most breaks any restriction can produce: both sides of a morph, base and perturbations, two
// roots each, plus the span's end.
inline constexpr int kMaxBreaks = 2 * (2 * (kMaxPerturbations + 1)) + 1;

// The first entry into {R >= 0} on [tMin, tMax], piece by piece: skip pieces that provably hold
// no solid, isolate the first root on the others.
template <class T, class Restriction>
FM_CPU_GPU inline bool FirstEntryExact(const Restriction& r, T tMin, T tMax, T& tHit) {
  T breaks[kMaxBreaks];
  int breakCount = r.AddBreaks(breaks, 0, tMin, tMax);
  SortAscending(breaks, breakCount);
  breaks[breakCount++] = tMax;
  T ta = tMin;
  for (int b = 0; b < breakCount; ++b) {
    const T tb = breaks[b];
    if (!(tb > ta)) continue;
    Poly<T> p;
    if (r.Piece(ta, tb, p)) {
      T u;
      if (FirstNonNegative(p, u)) {
        tHit = ta + u * (tb - ta);
        return true;
      }
    } else if (r.MayBeInside(ta)) {  // a touch at a break, e.g. a tangent ray
      tHit = ta;
      return true;
    }
    ta = tb;
  }
  return false;
}

// The seed's search: uniform samples over [tMin, tMax], then bisection of the first bracket
// whose upper end is >= 0.
template <class T, class Restriction>
FM_CPU_GPU inline bool FirstEntryMarch(const Restriction& r, T tMin, T tMax,
                                       const MarchSettings& s, T& tHit) {
  T prev = tMin;
  if (r(prev) >= T(0)) {
    tHit = prev;
    return true;
  }
  const T span = tMax - tMin;
  for (int step = 1; step <= s.steps; ++step) {
    const T t = tMin + span * (T(step) / T(s.steps));
    if (r(t) >= T(0)) {
      T lo = prev, hi = t;
      for (int k = 0; k < s.bisections; ++k) {
        const T mid = T(0.5) * (lo + hi);
        if (r(mid) >= T(0)) hi = mid;
        else lo = mid;
      }
      tHit = hi;
      return true;
    }
    prev = t;
  }
  return false;
}

// Deepest bisection of the interval search: 2^-64 of the span is below double resolution.
inline constexpr int kMaxBisectionDepth = 64;

// The tolerance `exact` uses on trees, whose blends are not piecewise polynomial: bisection to
// within a few ulps of the span.
template <class T> FM_CPU_GPU inline T ExactTreeTolerance() { return T(256) * Epsilon<T>(); }

// Interval bisection along t, front to back: a segment whose range is negative is dropped (it
// provably holds no solid), one whose range is non-negative is entered at its start, any other
// is halved until shorter than tolerance · (tMax − tMin), and then reported by its midpoint. No
// segment that may hold a crossing is ever skipped; a reported hit may be a near miss within the
// tolerance. Where the bound knows the slope and it is positive throughout a segment, F rises
// across it, so the segment holds a crossing exactly when F(b) >= 0, and only one: it is dropped
// when F(b) < 0 and otherwise narrowed by point bisection, the same segments at a fraction of the
// cost of bounding each.
template <class T, class RangeOn, class ValueAt>
FM_CPU_GPU inline bool FirstEntryInterval(const RangeOn& range, const ValueAt& value, T tMin,
                                          T tMax, T tolerance, T& tHit) {
  const T minWidth = tolerance * (tMax - tMin);
  T los[kMaxBisectionDepth + 2], his[kMaxBisectionDepth + 2];
  int depth[kMaxBisectionDepth + 2];
  los[0] = tMin;
  his[0] = tMax;
  depth[0] = 0;
  int top = 1;
  while (top > 0) {
    --top;
    T a = los[top], b = his[top];
    int level = depth[top];
    const SegmentBound<T> f = range(a, b);
    const Interval<T>& v = f.value;
    if (!v.maybeNaN && v.hi < T(0)) continue;
    if (!v.maybeNaN && v.lo >= T(0)) {
      tHit = a;
      return true;
    }
    if (f.hasSlope && !f.slope.maybeNaN && f.slope.lo > T(0) && value(a) < T(0)) {
      if (!(value(b) >= T(0))) continue;  // rising and still negative at b: no crossing
      // The one crossing, by halving the segment as the bisection would have.
      for (;;) {
        const T m = T(0.5) * (a + b);
        if (b - a <= minWidth || level >= kMaxBisectionDepth || !(m > a && m < b)) {
          tHit = m;
          return true;
        }
        (value(m) >= T(0) ? b : a) = m;
        ++level;
      }
    }
    const T m = T(0.5) * (a + b);
    if (b - a <= minWidth || level >= kMaxBisectionDepth || !(m > a && m < b)) {
      tHit = m;
      return true;
    }
    los[top] = m, his[top] = b, depth[top] = level + 1, ++top;
    los[top] = a, his[top] = m, depth[top] = level + 1, ++top;
  }
  return false;
}

// The first entry into {R >= 0} by the method the settings name.
template <class T, class Restriction>
FM_CPU_GPU inline bool FirstEntry(const Restriction& r, const TraceSettings& s, T tMin, T tMax,
                                  T& tHit) {
  switch (s.method) {
    case Method::March: return FirstEntryMarch(r, tMin, tMax, s.march, tHit);
    case Method::Interval:
      return FirstEntryInterval([&](T a, T b) { return r.Range(a, b); }, r, tMin, tMax,
                                T(s.interval.tolerance), tHit);
    case Method::Exact: break;
  }
  return FirstEntryExact(r, tMin, tMax, tHit);
}

template <class T>
FM_CPU_GPU inline bool Intersect(const FreeFormView<T>& ff, const TraceSettings& s, Vec3<T> o,
                                 Vec3<T> d, T tMin, T tMax, T& tHit) {
  if (!ClipRayToBox(ff.bounds, o, d, tMin, tMax)) return false;
  RayRestriction<T> r;
  r.Set(ff, o, d);
  return FirstEntry(r, s, tMin, tMax, tHit);
}

// A morph at s = 0 or s = 1 is exactly one of its ends, bit for bit: it is traced as that end.
template <class T>
FM_CPU_GPU inline bool Intersect(const MorphView<T>& m, const TraceSettings& s, Vec3<T> o,
                                 Vec3<T> d, T tMin, T tMax, T& tHit) {
  if (m.s == T(0)) return Intersect(m.from, s, o, d, tMin, tMax, tHit);
  if (m.s == T(1)) return Intersect(m.to, s, o, d, tMin, tMax, tHit);
  if (!ClipRayToBox(m.bounds, o, d, tMin, tMax)) return false;
  MorphRestriction<T> r;
  r.from.Set(m.from, o, d);
  r.to.Set(m.to, o, d);
  r.s = m.s;
  return FirstEntry(r, s, tMin, tMax, tHit);
}

// A tree along the ray: `march` samples its value; `interval` bisects its range; `exact`, as a
// tree of blends is not piecewise polynomial, bisects its range to ExactTreeTolerance.
template <class T>
FM_CPU_GPU inline bool Intersect(const TreeView<T>& tree, const TraceSettings& s, Vec3<T> o,
                                 Vec3<T> d, T tMin, T tMax, T& tHit) {
  if (!ClipRayToBox(tree.bounds, o, d, tMin, tMax)) return false;
  const auto value = [&](T t) { return TreeValue(tree, o + t * d); };
  if (s.method == Method::March) return FirstEntryMarch(value, tMin, tMax, s.march, tHit);
  const T tolerance =
      s.method == Method::Interval ? T(s.interval.tolerance) : ExactTreeTolerance<T>();
  auto range = [&](T a, T b) {
    return SegmentBound<T>{TreeSegmentRange(tree, o, d, a, b), Interval<T>{}, false};
  };
  return FirstEntryInterval(range, value, tMin, tMax, tolerance, tHit);
}

}  // namespace fm
