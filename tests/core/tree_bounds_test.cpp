// TreeBounds: boxes of hand-checked trees, the cases that have no box, and a sampling property:
// every sampled point where the tree is >= 0 lies in the box, for random trees of every operator.
#include "core/tree_bounds.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/shapes.h"

namespace fm {
namespace {

using V = Vec3<double>;

FreeFormData Leaf(const Quadric<double>& base, std::vector<Perturbation<double>> perturbations = {},
                  int degree = 3) {
  FreeFormData ff;
  ff.base = base;
  ff.perturbations = std::move(perturbations);
  ff.degree = degree;
  return ff;
}

TreeNode<double> LeafNode(int leaf) { return {{NodeOp::Leaf, {0.0, 0.0, 0.0}}, leaf}; }
TreeNode<double> OpNode(NodeOp op, double p0 = 0.0, double p1 = 0.0, double p2 = 0.0) {
  return {{op, {p0, p1, p2}}, -1};
}

// 1 - x² (or y², z²): the slab |x| <= 1, unbounded by itself.
Quadric<double> Slab(int axis) {
  Quadric<double> q;
  q.c[kXX + axis] = -1.0;
  q.c[k0] = 1.0;
  return q;
}

void ExpectBox(const std::optional<Box<double>>& box, V lo, V hi) {
  ASSERT_TRUE(box.has_value());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box->lo[i], lo[i], 1e-9) << "lo[" << i << "]";
    EXPECT_NEAR(box->hi[i], hi[i], 1e-9) << "hi[" << i << "]";
  }
}

TEST(TreeBounds, ALeafIsItsFreeFormsAutomaticBox) {
  const std::vector<FreeFormData> leaves = {
      Leaf(SphereQuadric({2, 0, 0}, 1.0), {{SphereQuadric({3, 0, 0}, 0.5), 2.0}})};
  ExpectBox(TreeBounds({LeafNode(0)}, leaves), {1, -1, -1}, {3.5, 1, 1});
}

TEST(TreeBounds, UnionIsTheHullIntersectionTheOverlapSubtractionTheFirst) {
  const std::vector<FreeFormData> leaves = {Leaf(SphereQuadric({-1, 0, 0}, 1.5)),
                                            Leaf(SphereQuadric({1, 0, 0}, 1.5))};
  ExpectBox(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Union)}, leaves),
            {-2.5, -1.5, -1.5}, {2.5, 1.5, 1.5});
  ExpectBox(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Intersection)}, leaves),
            {-0.5, -1.5, -1.5}, {0.5, 1.5, 1.5});
  ExpectBox(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Subtraction)}, leaves),
            {-2.5, -1.5, -1.5}, {0.5, 1.5, 1.5});
}

TEST(TreeBounds, DisjointIntersectionIsEmpty) {
  const std::vector<FreeFormData> leaves = {Leaf(SphereQuadric({-3, 0, 0}, 1.0)),
                                            Leaf(SphereQuadric({3, 0, 0}, 1.0))};
  const std::optional<Box<double>> box =
      TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Intersection)}, leaves);
  ASSERT_TRUE(box.has_value());
  EXPECT_TRUE(box->Empty());
}

TEST(TreeBounds, AnUnboundedLeafIsConfinedOnlyByAnIntersection) {
  const std::vector<FreeFormData> leaves = {Leaf(PlaneQuadric({0, 1, 0}, 0.0)),
                                            Leaf(SphereQuadric({0, 0, 0}, 2.0))};
  EXPECT_FALSE(TreeBounds({LeafNode(0)}, leaves));
  EXPECT_FALSE(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Union)}, leaves));
  EXPECT_FALSE(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Subtraction)}, leaves));
  // The sphere cut by the plane y <= 0: the sphere's box, as the plane has none to give.
  ExpectBox(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Intersection)}, leaves),
            {-2, -2, -2}, {2, 2, 2});
  // The sphere minus the half-space: the first operand alone.
  ExpectBox(TreeBounds({LeafNode(1), LeafNode(0), OpNode(NodeOp::Subtraction)}, leaves),
            {-2, -2, -2}, {2, 2, 2});
}

TEST(TreeBounds, ThreeSlabsGiveNoBoxAlthoughTheirIntersectionIsACube) {
  // Each slab is unbounded, and the scheme intersects boxes, not sets: the cube needs `bounds`.
  const std::vector<FreeFormData> leaves = {Leaf(Slab(0)), Leaf(Slab(1)), Leaf(Slab(2))};
  EXPECT_FALSE(TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Intersection), LeafNode(2),
                           OpNode(NodeOp::Intersection)},
                          leaves));
}

TEST(TreeBounds, AMorphStaysWithinBothSolids) {
  const std::vector<FreeFormData> leaves = {Leaf(SphereQuadric({-1, 0, 0}, 1.0)),
                                            Leaf(SphereQuadric({1, 0, 0}, 1.0))};
  const std::optional<Box<double>> box =
      TreeBounds({LeafNode(0), LeafNode(1), OpNode(NodeOp::Morph, 0.5)}, leaves);
  ASSERT_TRUE(box.has_value());
  // (1 - s)·a + s·b >= 0 needs a >= 0 or b >= 0: within the hull of the two spheres.
  EXPECT_LE(box->lo.x, -2.0 + 1e-12);
  EXPECT_GE(box->hi.x, 2.0 - 1e-12);
  EXPECT_GE(box->lo.y, -1.0 - 1e-12);
  EXPECT_LE(box->hi.y, 1.0 + 1e-12);
}

TEST(TreeBounds, MalformedPostfixListsAreRefused) {
  const std::vector<FreeFormData> leaves = {Leaf(SphereQuadric({0, 0, 0}, 1.0))};
  EXPECT_THROW(TreeBounds({LeafNode(0), OpNode(NodeOp::Union)}, leaves), ValueError);
  EXPECT_THROW(TreeBounds({LeafNode(0), LeafNode(0)}, leaves), ValueError);
  EXPECT_THROW(TreeBounds({LeafNode(1)}, leaves), ValueError);
}

// ---- Sampling

// The tree's value at p, by recursion over the postfix list from its root.
double Evaluate(const std::vector<TreeNode<double>>& postfix,
                const std::vector<FreeFormData>& leaves, int& at, V p) {
  const TreeNode<double>& n = postfix[std::size_t(at--)];
  if (n.op.op == NodeOp::Leaf) {
    const FreeFormData& ff = leaves[std::size_t(n.leaf)];
    const FreeFormView<double> view{
        ff.base, ff.perturbations.data(), int(ff.perturbations.size()), ff.degree, ff.bounds, 0};
    return FreeFormValue(view, p);
  }
  const double b = Evaluate(postfix, leaves, at, p);
  const double a = Evaluate(postfix, leaves, at, p);
  return ApplyBlend(n.op, a, b).value;
}

double Evaluate(const std::vector<TreeNode<double>>& postfix,
                const std::vector<FreeFormData>& leaves, V p) {
  int at = int(postfix.size()) - 1;
  return Evaluate(postfix, leaves, at, p);
}

// A blend of every kind with parameters in its documented ranges.
BlendOp<double> RandomOperator(std::mt19937_64& rng) {
  static const NodeOp ops[] = {NodeOp::Union,
                               NodeOp::Intersection,
                               NodeOp::Subtraction,
                               NodeOp::Morph,
                               NodeOp::RUnion,
                               NodeOp::RIntersection,
                               NodeOp::R0mUnion,
                               NodeOp::R0mIntersection,
                               NodeOp::RicciUnion,
                               NodeOp::RicciIntersection,
                               NodeOp::PaskoUnion,
                               NodeOp::PaskoIntersection,
                               NodeOp::SuperellipticUnion,
                               NodeOp::SuperellipticIntersection,
                               NodeOp::LimingUnion,
                               NodeOp::LimingIntersection,
                               NodeOp::SmoothUnion,
                               NodeOp::SmoothIntersection};
  std::uniform_int_distribution<int> pick(0, int(std::size(ops)) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const NodeOp op = ops[pick(rng)];
  switch (op) {
    case NodeOp::Morph:
      return {op, {u(rng), 0.0, 0.0}};
    case NodeOp::RUnion:
    case NodeOp::RIntersection:
      return {op, {-0.9 + 1.9 * u(rng), 0.0, 0.0}};
    case NodeOp::R0mUnion:
    case NodeOp::R0mIntersection:
      return {op, {2.0 * u(rng), 0.0, 0.0}};
    case NodeOp::RicciUnion:
    case NodeOp::RicciIntersection:
      return {op, {0.5 + 4.0 * u(rng), 0.0, 0.0}};
    case NodeOp::PaskoUnion:
    case NodeOp::PaskoIntersection:
      return {op, {-1.0 + 2.0 * u(rng), 0.5 + u(rng), 0.5 + u(rng)}};
    case NodeOp::SuperellipticUnion:
    case NodeOp::SuperellipticIntersection:
      return {op, {0.2 + u(rng), 0.2 + u(rng), 1.0 + 3.0 * u(rng)}};
    case NodeOp::LimingUnion:
    case NodeOp::LimingIntersection:
      return {op, {0.2 + u(rng), 0.2 + u(rng), 0.05 + 0.4 * u(rng)}};
    case NodeOp::SmoothUnion:
    case NodeOp::SmoothIntersection:
      return {op, {0.05 + u(rng), 0.0, 0.0}};
    default:
      return {op, {0.0, 0.0, 0.0}};
  }
}

// A random tree of `leafCount` perturbed spheres and ellipsoids, in postfix order.
void RandomTree(std::mt19937_64& rng, int leafCount, std::vector<TreeNode<double>>& postfix,
                std::vector<FreeFormData>& leaves) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> r(0.3, 1.0);
  int pending = 0;
  for (int i = 0; i < leafCount; ++i) {
    const V centre(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
    FreeFormData ff = Leaf(EllipsoidQuadric(centre, {r(rng), r(rng), r(rng)}));
    if (u(rng) > 0.0) ff.perturbations.push_back({SphereQuadric(centre + V(0.5, 0, 0), 0.3), 2.0});
    postfix.push_back(LeafNode(int(leaves.size())));
    leaves.push_back(ff);
    ++pending;
    // Fold now and then, so that the trees are not all left combs.
    while (pending >= 2 && (i + 1 == leafCount || u(rng) > 0.0)) {
      postfix.push_back({RandomOperator(rng), -1});
      --pending;
    }
  }
}

TEST(TreeBounds, EverySampledPointInsideTheSolidLiesInTheBox) {
  std::mt19937_64 rng(20261216);
  int bounded = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<TreeNode<double>> postfix;
    std::vector<FreeFormData> leaves;
    RandomTree(rng, 2 + trial % 4, postfix, leaves);
    const std::optional<Box<double>> box = TreeBounds(postfix, leaves);
    if (!box) continue;
    ++bounded;
    // Points all over the region the leaves occupy and well beyond it, and near the box's faces.
    std::uniform_real_distribution<double> wide(-6.0, 6.0);
    int inside = 0;
    for (int i = 0; i < 30000; ++i) {
      V p(wide(rng), wide(rng), wide(rng));
      if (i % 2 == 1 && !box->Empty()) {
        std::uniform_real_distribution<double> t(-0.2, 1.2);
        p = box->lo + V(t(rng), t(rng), t(rng)) * (box->hi - box->lo);
      }
      if (!(Evaluate(postfix, leaves, p) >= 0.0)) continue;
      ++inside;
      ASSERT_TRUE(p.x >= box->lo.x && p.x <= box->hi.x && p.y >= box->lo.y && p.y <= box->hi.y &&
                  p.z >= box->lo.z && p.z <= box->hi.z)
          << "trial " << trial << ": (" << p.x << ", " << p.y << ", " << p.z << ") is inside "
          << "the solid but outside the box";
    }
    if (box->Empty()) {
      EXPECT_EQ(inside, 0) << "trial " << trial;
    }
  }
  // Most operators reach a bounded distance: the property was exercised.
  EXPECT_GE(bounded, 30);
}

}  // namespace
}  // namespace fm
