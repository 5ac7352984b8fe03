#pragma once
#include "fm_base.h"

namespace fm {

// a t² + b t + c.
template <class T> struct Quadratic {
  T a, b, c;

  FM_CPU_GPU T operator()(T t) const { return (a * t + b) * t + c; }
};

// Real roots of a t² + b t + c in ascending order; returns how many (0, 1 or 2; a double root is
// reported twice). Uses q = -(b + sign(b)·sqrt(b² - 4ac))/2, roots q/a and c/q, so neither root
// suffers the cancellation of the textbook (-b ± sqrt(disc))/2a.
template <class T> FM_CPU_GPU inline int SolveQuadratic(T a, T b, T c, T& r0, T& r1) {
  if (a == T(0)) {
    if (b == T(0)) return 0;
    r0 = r1 = -c / b;
    return 1;
  }
  const T disc = b * b - T(4) * a * c;
  if (disc < T(0)) return 0;
  const T s = Sqrt(disc);
  const T q = T(-0.5) * (b < T(0) ? b - s : b + s);
  if (q == T(0)) {  // b = 0 and c = 0: double root at 0
    r0 = r1 = T(0);
    return 2;
  }
  r0 = q / a;
  r1 = c / q;
  if (r1 < r0) Swap(r0, r1);
  return 2;
}

}  // namespace fm
