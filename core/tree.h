#pragma once
// Density-function trees (MATH.md §5): free forms at the leaves, set operations, morphs and blends
// above them, nested to any depth. A tree crosses to a kernel as a flat postfix list of nodes: a
// leaf pushes its free form's value, an operator pops its operands and pushes its result.
#include "blend.h"
#include "free_form.h"

namespace fm {

inline constexpr int kMaxTreeNodes = 256;
inline constexpr int kMaxTreeStack = 32;  // operands pending at once: the tree's depth bound
inline constexpr int kMaxTreeLeaves = 128;

template <class T> struct TreeNode {
  BlendOp<T> op;
  int leaf = -1;  // Leaf: index into the tree's leaves

  template <class U> FM_CPU_GPU TreeNode<U> Cast() const { return {op.template Cast<U>(), leaf}; }
};

template <class T> struct TreeView {
  const TreeNode<T>* nodes;  // postfix order; the last node is the root
  int nodeCount;
  const FreeFormView<T>* leaves;
  int leafCount;
  Box<T> bounds;  // world box containing the whole solid
  int material;
  int id = -1;  // as FreeFormView::id
};

// Operands an operator pops: 0 for a leaf, 1 for Negate, 2 otherwise.
FM_CPU_GPU inline int Arity(NodeOp op) {
  return op == NodeOp::Leaf ? 0 : op == NodeOp::Negate ? 1 : 2;
}

// The one walk over the postfix list that every evaluation shares: V is a value, a value with its
// gradient, or an interval; `leaf(index)` gives a leaf's V, `combine(op, a, b)` an operator's.
template <class V, class T, class Leaf, class Combine>
FM_CPU_GPU inline V EvaluateTree(const TreeView<T>& tree, const Leaf& leaf,
                                 const Combine& combine) {
  V stack[kMaxTreeStack];
  int top = 0;
  for (int n = 0; n < tree.nodeCount; ++n) {
    const TreeNode<T>& node = tree.nodes[n];
    const int arity = Arity(node.op.op);
    if (arity == 0) {
      stack[top++] = leaf(node.leaf);
    } else if (arity == 1) {
      stack[top - 1] = combine(node.op, stack[top - 1], stack[top - 1]);
    } else {
      --top;
      stack[top - 1] = combine(node.op, stack[top - 1], stack[top]);
    }
  }
  return stack[0];
}

template <class T> FM_CPU_GPU inline T TreeValue(const TreeView<T>& tree, Vec3<T> p) {
  return EvaluateTree<T>(
      tree, [&](int i) { return FreeFormValue(tree.leaves[i], p); },
      [](const BlendOp<T>& op, T a, T b) { return ApplyBlend(op, a, b).value; });
}

template <class T> struct ValueGradient {
  T value;
  Vec3<T> gradient;
};

// The gradient by the chain rule through every operator: ∇h = h_a ∇a + h_b ∇b.
template <class T>
FM_CPU_GPU inline ValueGradient<T> TreeValueGradient(const TreeView<T>& tree, Vec3<T> p) {
  using VG = ValueGradient<T>;
  return EvaluateTree<VG>(
      tree,
      [&](int i) {
        const FreeFormView<T>& ff = tree.leaves[i];
        return VG{FreeFormValue(ff, p), FreeFormGradient(ff, p)};
      },
      [](const BlendOp<T>& op, const VG& a, const VG& b) {
        const Blended<T> h = ApplyBlend(op, a.value, b.value);
        return VG{h.value, h.da * a.gradient + h.db * b.gradient};
      });
}

// -∇F/|∇F|; zero where the gradient vanishes (a flat region, e.g. where both clamps of a
// superelliptic blend are active, has no normal).
template <class T> FM_CPU_GPU inline Vec3<T> OutwardNormal(const TreeView<T>& tree, Vec3<T> p) {
  const Vec3<T> g = TreeValueGradient(tree, p).gradient;
  const T len = glm::length(g);
  if (!(len > T(0)) || !IsFinite(len)) return Vec3<T>(T(0));
  return -g / len;
}

// Contains every value of the tree over the box.
template <class T> FM_CPU_GPU inline Interval<T> TreeRange(const TreeView<T>& tree, const Box<T>& b) {
  return EvaluateTree<Interval<T>>(
      tree, [&](int i) { return FreeFormRange(tree.leaves[i], b); },
      [](const BlendOp<T>& op, Interval<T> x, Interval<T> y) { return BlendRange(op, x, y); });
}

// A free form's range along o + t d for t in [ta, tb]: every quadric is a quadratic in t there.
template <class T>
FM_CPU_GPU inline Interval<T> FreeFormSegmentRange(const FreeFormView<T>& ff, Vec3<T> world,
                                                   Vec3<T> d, T ta, T tb) {
  const Vec3<T> o = world - ff.origin;
  auto term = [&](int i, Quadratic<T>& q, T& f) {
    q = ff.perturbations[i].quadric.OnRay(o, d);
    f = ff.perturbations[i].factor;
    return true;
  };
  return FreeFormSegment(ff.base.OnRay(o, d), ff.perturbationCount, term, ff.degree, ta, tb)
      .value;
}

template <class T>
FM_CPU_GPU inline Interval<T> TreeSegmentRange(const TreeView<T>& tree, Vec3<T> o, Vec3<T> d,
                                               T ta, T tb) {
  return EvaluateTree<Interval<T>>(
      tree, [&](int i) { return FreeFormSegmentRange(tree.leaves[i], o, d, ta, tb); },
      [](const BlendOp<T>& op, Interval<T> x, Interval<T> y) { return BlendRange(op, x, y); });
}

}  // namespace fm
