#pragma once
// Ray–free-form intersection: the first entry into the solid {F' >= 0} along o + t d, t in
// [tMin, tMax]. `exact` isolates roots on the polynomial pieces; `march` is the seed's uniform
// stepping with bisection.
#include "polynomial.h"

namespace fm {

enum class Method : int { Exact, March };

struct MarchSettings {
  int steps = 128;      // uniform samples over the ray's span inside the bounds
  int bisections = 24;  // bisections of the first bracket that changes sign
};

struct TraceSettings {
  Method method = Method::Exact;
  MarchSettings march;
};

// Along the ray every quadric is a quadratic in t; the free form is F(t) + Σ f_i max(Q_i(t),0)^k.
template <class T> struct RayRestriction {
  Quadratic<T> base;
  Quadratic<T> perturbation[kMaxPerturbations];
  T factor[kMaxPerturbations];
  int count;
  int degree;

  FM_CPU_GPU void Set(const FreeFormView<T>& ff, Vec3<T> o, Vec3<T> d) {
    base = ff.base.OnRay(o, d);
    count = ff.perturbationCount;
    degree = ff.degree;
    for (int i = 0; i < count; ++i) {
      perturbation[i] = ff.perturbations[i].quadric.OnRay(o, d);
      factor[i] = ff.perturbations[i].factor;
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

// The piece of the restriction on [ta, tb] as a polynomial in u = (t - ta)/(tb - ta), with the
// perturbations active at the piece's midpoint.
template <class T>
FM_CPU_GPU inline Poly<T> PieceOnInterval(const RayRestriction<T>& r, const bool* active, T ta,
                                          T tb) {
  const T h = tb - ta;
  auto local = [&](const Quadratic<T>& q, T& c0, T& c1, T& c2) {
    c0 = q(ta);
    c1 = (T(2) * q.a * ta + q.b) * h;
    c2 = q.a * h * h;
  };
  T c0, c1, c2;
  local(r.base, c0, c1, c2);
  Poly<T> p = MakePoly(c0, c1, c2);
  for (int i = 0; i < r.count; ++i) {
    if (!active[i]) continue;
    local(r.perturbation[i], c0, c1, c2);
    AddScaledQuadraticPower(p, c0, c1, c2, r.degree, r.factor[i]);
  }
  return p;
}

template <class T>
FM_CPU_GPU inline bool IntersectExact(const FreeFormView<T>& ff, Vec3<T> o, Vec3<T> d, T tMin,
                                      T tMax, T& tHit) {
  if (!ClipRayToBox(ff.bounds, o, d, tMin, tMax)) return false;
  RayRestriction<T> r;
  r.Set(ff, o, d);
  // Breaks: roots of the base (its sign is then constant on a piece) and of every Q_i (the set
  // of active perturbations is then constant on a piece).
  T breaks[2 * kMaxPerturbations + 2];
  int breakCount = 0;
  auto addRoots = [&](const Quadratic<T>& q) {
    T r0, r1;
    const int n = SolveQuadratic(q.a, q.b, q.c, r0, r1);
    if (n >= 1 && r0 > tMin && r0 < tMax) breaks[breakCount++] = r0;
    if (n >= 2 && r1 > tMin && r1 < tMax && r1 != r0) breaks[breakCount++] = r1;
  };
  addRoots(r.base);
  for (int i = 0; i < r.count; ++i) addRoots(r.perturbation[i]);
  SortAscending(breaks, breakCount);
  breaks[breakCount++] = tMax;

  bool active[kMaxPerturbations];
  T ta = tMin;
  for (int b = 0; b < breakCount; ++b) {
    const T tb = breaks[b];
    if (!(tb > ta)) continue;
    const T mid = T(0.5) * (ta + tb);
    // Outside {F >= 0} and every active positive perturbation, F' <= F < 0: nothing to find.
    bool candidate = r.base(mid) >= T(0);
    for (int i = 0; i < r.count; ++i) {
      active[i] = r.perturbation[i](mid) > T(0);
      candidate |= active[i] && r.factor[i] > T(0);
    }
    if (candidate) {
      const Poly<T> p = PieceOnInterval(r, active, ta, tb);
      T u;
      if (FirstNonNegative(p, u)) {
        tHit = ta + u * (tb - ta);
        return true;
      }
    } else if (r.base(ta) >= T(0) && r(ta) >= T(0)) {  // a touch at a break, e.g. a tangent ray
      tHit = ta;
      return true;
    }
    ta = tb;
  }
  return false;
}

template <class T>
FM_CPU_GPU inline bool IntersectMarch(const FreeFormView<T>& ff, Vec3<T> o, Vec3<T> d, T tMin,
                                      T tMax, const MarchSettings& s, T& tHit) {
  if (!ClipRayToBox(ff.bounds, o, d, tMin, tMax)) return false;
  RayRestriction<T> r;
  r.Set(ff, o, d);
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

template <class T>
FM_CPU_GPU inline bool Intersect(const FreeFormView<T>& ff, const TraceSettings& s, Vec3<T> o,
                                 Vec3<T> d, T tMin, T tMax, T& tHit) {
  if (s.method == Method::March) return IntersectMarch(ff, o, d, tMin, tMax, s.march, tHit);
  return IntersectExact(ff, o, d, tMin, tMax, tHit);
}

}  // namespace fm
