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
  LimingUnion,  // (1 − u)·A·B − u·(A + B − 1)² on its box, A = a/r_a, B = b/r_b; p = {r_a, r_b, u}
  LimingIntersection,
  SmoothUnion,  // max(a, b) + h³k/6, h = max(k − |a − b|, 0)/k; p[0] = k > 0
  SmoothIntersection,
};

template <class T> struct BlendOp {
  NodeOp op = NodeOp::Union;
  T p[3] = {T(0), T(0), T(0)};

  template <class U> FM_CPU_GPU BlendOp<U> Cast() const { return {op, {U(p[0]), U(p[1]), U(p[2])}}; }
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

}  // namespace fm
