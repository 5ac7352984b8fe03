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
};

// Operands an operator pops: 0 for a leaf, 1 for Negate, 2 otherwise.
FM_CPU_GPU inline int Arity(NodeOp op) {
  return op == NodeOp::Leaf ? 0 : op == NodeOp::Negate ? 1 : 2;
}

}  // namespace fm
