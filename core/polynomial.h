#pragma once
// Polynomials in the power basis on a local parameter u, their Bernstein form on [0, 1], and root
// isolation by Bernstein subdivision with Descartes' rule of signs: the number of sign changes
// of the Bernstein coefficients bounds the number of roots in the interval and has the same
// parity, so 0 changes proves there is no root and 1 change proves there is exactly one.
#include "free_form.h"

namespace fm {

inline constexpr int kMaxPolyDegree = 2 * kMaxDegree;

template <class T> struct Poly {
  T c[kMaxPolyDegree + 1];  // c[i] multiplies u^i
  int degree;

  FM_CPU_GPU T operator()(T u) const {
    T r = c[degree];
    for (int i = degree - 1; i >= 0; --i) r = r * u + c[i];
    return r;
  }

  FM_CPU_GPU void Evaluate(T u, T& value, T& derivative) const {
    value = c[degree];
    derivative = T(0);
    for (int i = degree - 1; i >= 0; --i) {
      derivative = derivative * u + value;
      value = value * u + c[i];
    }
  }
};

template <class T> FM_CPU_GPU inline Poly<T> MakePoly(T c0, T c1, T c2) {
  Poly<T> p;
  p.c[0] = c0;
  p.c[1] = c1;
  p.c[2] = c2;
  p.degree = 2;
  return p;
}

// acc += factor · (c0 + c1 u + c2 u²)^k.
template <class T>
FM_CPU_GPU inline void AddScaledQuadraticPower(Poly<T>& acc, T c0, T c1, T c2, int k, T factor) {
  T pw[kMaxPolyDegree + 1];
  pw[0] = factor;
  int n = 0;
  for (int step = 0; step < k; ++step) {  // pw *= (c0 + c1 u + c2 u²), highest power first
    pw[n + 2] = pw[n] * c2;
    pw[n + 1] = n >= 1 ? pw[n] * c1 + pw[n - 1] * c2 : pw[n] * c1;
    for (int i = n; i >= 0; --i) {
      T v = pw[i] * c0;
      if (i >= 1) v += pw[i - 1] * c1;
      if (i >= 2) v += pw[i - 2] * c2;
      pw[i] = v;
    }
    n += 2;
  }
  for (int i = acc.degree + 1; i <= n; ++i) acc.c[i] = T(0);
  if (n > acc.degree) acc.degree = n;
  for (int i = 0; i <= n; ++i) acc.c[i] += pw[i];
}

// Bernstein coefficients on [0, 1] of a power-basis polynomial of degree n:
// b_j = Σ_{i<=j} C(j,i)/C(n,i) a_i, computed as a scaling by 1/C(n,i) followed by the binomial
// (Pascal) summation, O(n²) additions.
template <class T> FM_CPU_GPU inline void PowerToBernstein(const Poly<T>& p, T* b) {
  const int n = p.degree;
  T binom = T(1);
  for (int i = 0; i <= n; ++i) {
    b[i] = p.c[i] / binom;
    binom = binom * T(n - i) / T(i + 1);
  }
  for (int r = 1; r <= n; ++r)
    for (int j = n; j >= r; --j) b[j] += b[j - 1];
  // The end coefficients are the end values; take them directly, free of the scaling's rounding.
  T sum = p.c[0];
  for (int i = 1; i <= n; ++i) sum += p.c[i];
  b[n] = sum;
}

// de Casteljau at 1/2: left and right halves, each reparametrised to [0, 1].
template <class T> FM_CPU_GPU inline void SplitBernstein(const T* b, int n, T* left, T* right) {
  T w[kMaxPolyDegree + 1];
  for (int i = 0; i <= n; ++i) w[i] = b[i];
  for (int r = 0; r <= n; ++r) {
    left[r] = w[0];
    right[n - r] = w[n - r];
    for (int i = 0; i < n - r; ++i) w[i] = T(0.5) * (w[i] + w[i + 1]);
  }
}

// Sign changes counting a zero coefficient as non-negative. That never undercounts the sign
// changes of the sequence with zeros dropped, so "0" and "1" keep their meaning.
template <class T> FM_CPU_GPU inline int SignChanges(const T* b, int n) {
  int changes = 0;
  bool prev = b[0] >= T(0);
  for (int i = 1; i <= n; ++i) {
    const bool cur = b[i] >= T(0);
    changes += cur != prev;
    prev = cur;
  }
  return changes;
}

// Narrows a bracket with p(lo) < 0 <= p(hi) and exactly one root inside to adjacent-ulp width:
// Newton steps from the current point, replaced by bisection whenever a step leaves the bracket
// or fails to halve it. Returns the end where p >= 0.
template <class T> FM_CPU_GPU inline T RefineRoot(const Poly<T>& p, T lo, T hi) {
  T x = T(0.5) * (lo + hi);
  for (int iter = 0; iter < 200; ++iter) {
    const T width = hi - lo;
    if (!(width > T(4) * Epsilon<T>() * Max(Abs(lo), Abs(hi)))) break;
    T v, dv;
    p.Evaluate(x, v, dv);
    if (v >= T(0)) hi = x;
    else lo = x;
    if (v == T(0)) break;
    T next = x - v / dv;
    if (!(next > lo && next < hi) || !(hi - lo < T(0.5) * width)) next = T(0.5) * (lo + hi);
    if (next == x) break;
    x = next;
  }
  // A last sweep of bisection so the returned end is exactly where the sign was observed.
  for (int iter = 0; iter < 8; ++iter) {
    const T mid = T(0.5) * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    if (p(mid) >= T(0)) hi = mid;
    else lo = mid;
  }
  return hi;
}

// Depth-first Bernstein subdivision: a stack of intervals of [0, 1] with the coefficients of the
// polynomial on each. Popping returns the leftmost pending interval, so roots come in order.
template <class T> struct BernsteinStack {
  struct Node {
    T lo, hi;
    int depth;
    T b[kMaxPolyDegree + 1];
  };
  Node nodes[std::numeric_limits<T>::digits + 2];
  int top = 0;
  int degree;

  FM_CPU_GPU explicit BernsteinStack(const Poly<T>& p) : degree(p.degree) {
    nodes[0].lo = T(0);
    nodes[0].hi = T(1);
    nodes[0].depth = 0;
    PowerToBernstein(p, nodes[0].b);
    top = 1;
  }
  FM_CPU_GPU bool Empty() const { return top == 0; }
  FM_CPU_GPU Node Pop() { return nodes[--top]; }
  // Pushes the halves of `node`, the left one on top.
  FM_CPU_GPU void PushHalves(const Node& node) {
    const T mid = T(0.5) * (node.lo + node.hi);
    Node& r = nodes[top++];
    Node& l = nodes[top++];
    SplitBernstein(node.b, degree, l.b, r.b);
    r.lo = mid;
    r.hi = node.hi;
    l.lo = node.lo;
    l.hi = mid;
    l.depth = r.depth = node.depth + 1;
  }
};

template <class T> FM_CPU_GPU inline int SubdivisionDepthLimit() {
  return std::numeric_limits<T>::digits - 3;
}

// The first u in [0, 1] where p becomes >= 0: 0 when p(0) >= 0, else the first root where p
// reaches 0 from below (a tangent touch counts, down to the subdivision limit). Never skips a
// root: an interval is dropped only when all its Bernstein coefficients are negative, which
// proves p < 0 there.
template <class T> FM_CPU_GPU inline bool FirstNonNegative(const Poly<T>& p, T& uHit) {
  const int n = p.degree;
  if (p.c[0] >= T(0)) {
    uHit = T(0);
    return true;
  }
  if (n <= 2) {  // the common piece with no perturbation active: solve it directly
    T r0, r1;
    const int count = SolveQuadratic(p.c[2], p.c[1], p.c[0], r0, r1);
    for (int i = 0; i < count; ++i) {
      const T r = i == 0 ? r0 : r1;
      if (r >= T(0) && r <= T(1)) {
        uHit = r;
        return true;
      }
    }
    return false;
  }
  const int maxDepth = SubdivisionDepthLimit<T>();
  BernsteinStack<T> stack(p);
  while (!stack.Empty()) {
    const typename BernsteinStack<T>::Node node = stack.Pop();
    T maxCoeff = node.b[0];
    for (int i = 1; i <= n; ++i) maxCoeff = Max(maxCoeff, node.b[i]);
    if (maxCoeff < T(0)) continue;
    if (node.b[0] >= T(0)) {
      uHit = node.lo;
      return true;
    }
    if (SignChanges(node.b, n) == 1) {
      uHit = RefineRoot(p, node.lo, node.hi);
      return true;
    }
    if (node.depth >= maxDepth) {  // a touch or a root pair closer than the precision resolves
      uHit = T(0.5) * (node.lo + node.hi);
      return true;
    }
    stack.PushHalves(node);
  }
  return false;
}

template <class T> struct RootInterval {
  T lo, hi;
  bool isolated;  // true: exactly one root inside; false: unresolved cluster at the depth limit
};

// All roots of p in [0, 1], each in its own interval (ascending). Returns how many intervals were
// written; stops at maxOut.
template <class T>
FM_CPU_GPU inline int IsolateRoots(const Poly<T>& p, RootInterval<T>* out, int maxOut) {
  const int n = p.degree;
  const int maxDepth = SubdivisionDepthLimit<T>();
  BernsteinStack<T> stack(p);
  int found = 0;
  // Appends a root interval. A root exactly on a split point is seen by both halves: as an exact
  // zero at one's end and inside the other's unresolved interval; those merge into one.
  auto append = [&](T lo, T hi, bool isolated) {
    if (found > 0) {
      RootInterval<T>& prev = out[found - 1];
      const bool pointInPrev = lo == hi && !prev.isolated && prev.lo <= lo && lo <= prev.hi;
      const bool prevInNew = prev.lo == prev.hi && !isolated && lo <= prev.lo && prev.lo <= hi;
      if (pointInPrev) return;
      if (prevInNew) {
        prev = {lo, hi, isolated};
        return;
      }
    }
    out[found++] = {lo, hi, isolated};
  };
  while (!stack.Empty() && found < maxOut) {
    const typename BernsteinStack<T>::Node node = stack.Pop();
    // Zeros at the ends are roots; keep them out of the sign count by ignoring exact zeros.
    T nz[kMaxPolyDegree + 1];
    int m = 0;
    for (int i = 0; i <= n; ++i)
      if (node.b[i] != T(0)) nz[m++] = node.b[i];
    int changes = 0;
    for (int i = 1; i < m; ++i) changes += (nz[i] < T(0)) != (nz[i - 1] < T(0));
    const bool rootAtLo = node.b[0] == T(0) && node.depth == 0;
    const bool rootAtHi = node.b[n] == T(0);
    if (rootAtLo) append(node.lo, node.lo, true);
    if (found >= maxOut) break;
    if (changes == 1) {
      append(node.lo, node.hi, true);
    } else if (changes > 1) {
      if (node.depth >= maxDepth) {
        append(node.lo, node.hi, false);
      } else {
        stack.PushHalves(node);
        continue;
      }
    }
    if (rootAtHi && found < maxOut) append(node.hi, node.hi, true);
  }
  return found;
}

}  // namespace fm
