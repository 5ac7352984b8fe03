#include "tree_bounds.h"

#include <array>

#include "bounds.h"
#include "error.h"

namespace fm {
namespace {

bool AllFinite(Vec3<double> v) { return IsFinite(v.x) && IsFinite(v.y) && IsFinite(v.z); }

class Reach {
 public:
  Reach(const std::vector<TreeNode<double>>& postfix, const std::vector<FreeFormData>& leaves)
      : postfix_(postfix), leaves_(leaves), operands_(postfix.size()) {
    // The operands of each node, from the same stack discipline a kernel evaluates with.
    std::vector<int> stack;
    for (std::size_t i = 0; i < postfix.size(); ++i) {
      const TreeNode<double>& n = postfix[i];
      const int arity = Arity(n.op.op);
      if (int(stack.size()) < arity)
        throw ValueError("TreeBounds: an operator has too few operands");
      if (arity == 0 && (n.leaf < 0 || std::size_t(n.leaf) >= leaves.size()))
        throw ValueError("TreeBounds: a leaf index is out of range");
      for (int k = arity - 1; k >= 0; --k) {
        operands_[i][k] = stack.back();
        stack.pop_back();
      }
      stack.push_back(int(i));
    }
    if (stack.size() != 1) throw ValueError("TreeBounds: not a single tree");
  }

  // The box of {node >= -c}; nothing when unbounded.
  std::optional<Box<double>> Of(int node, double c) const {
    const TreeNode<double>& n = postfix_[std::size_t(node)];
    if (n.op.op == NodeOp::Leaf) return LeafBox(leaves_[std::size_t(n.leaf)], c);
    // -a >= -c is a <= c: the outside of a solid, which no box holds.
    if (n.op.op == NodeOp::Negate) return std::nullopt;
    const BlendReach r = ReachOf(n.op, c);
    if (!r.bounded) return std::nullopt;
    const int a = operands_[std::size_t(node)][0], b = operands_[std::size_t(node)][1];
    const std::optional<Box<double>> boxA = Of(a, r.ca);
    if (r.combine == NodeOp::Leaf) return boxA;
    if (r.combine == NodeOp::Union) {
      if (!boxA) return std::nullopt;
      const std::optional<Box<double>> boxB = Of(b, r.cb);
      if (!boxB) return std::nullopt;
      // An empty box is lo = +inf, hi = -inf, so min and max give the hull either way.
      return Box<double>{glm::min(boxA->lo, boxB->lo), glm::max(boxA->hi, boxB->hi)};
    }
    const std::optional<Box<double>> boxB = Of(b, r.cb);
    if (!boxA) return boxB;
    if (!boxB) return boxA;
    return Box<double>{glm::max(boxA->lo, boxB->lo), glm::min(boxA->hi, boxB->hi)};
  }

 private:
  static std::optional<Box<double>> LeafBox(const FreeFormData& ff, double c) {
    Quadric<double> raised = ff.base;
    raised.c[k0] += c;
    std::optional<Box<double>> box = AutomaticBounds(raised, ff.perturbations);
    // A box too large for a double says nothing more than no box.
    if (box && !box->Empty() && !(AllFinite(box->lo) && AllFinite(box->hi))) box.reset();
    return box;
  }

  const std::vector<TreeNode<double>>& postfix_;
  const std::vector<FreeFormData>& leaves_;
  std::vector<std::array<int, 2>> operands_;
};

}  // namespace

std::optional<Box<double>> TreeBounds(const std::vector<TreeNode<double>>& postfix,
                                      const std::vector<FreeFormData>& leaves) {
  const Reach reach(postfix, leaves);
  std::optional<Box<double>> box = reach.Of(int(postfix.size()) - 1, 0.0);
  if (box && !box->Empty() && !(AllFinite(box->lo) && AllFinite(box->hi))) box.reset();
  return box;
}

}  // namespace fm
