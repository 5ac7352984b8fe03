// Tree objects (docs/SCENE_FORMAT.md, "Trees"): what the loader reads, the postfix list and the
// world-space leaves BuildScene makes of them, and their bounds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "tree_example.h"

namespace fm {
namespace {

using V = Vec3<double>;

using test::Loaded;
using test::Problems;

void ExpectCoefficients(const Quadric<double>& q, std::vector<double> expected,
                        const std::string& what) {
  for (int i = 0; i < kQuadricCoeffs; ++i)
    EXPECT_EQ(q.c[i], expected[std::size_t(i)]) << what << ".c[" << i << "]";
}

// ---- Loading

TEST(SceneTree, LoadsEveryKindOfNode) {
  const SceneDesc d = Loaded();
  ASSERT_EQ(d.objects.size(), 2u);
  EXPECT_FALSE(d.objects[0].tree);
  ASSERT_TRUE(d.objects[1].tree);
  const TreeNodeDesc& root = *d.objects[1].tree;
  EXPECT_EQ(root.kind, TreeKind::Blend);
  EXPECT_EQ(root.blend, NodeOp::SmoothUnion);
  EXPECT_EQ(root.params[0], 0.5);
  ASSERT_EQ(root.operands.size(), 3u);
  EXPECT_EQ(root.operands[0].kind, TreeKind::Object);
  EXPECT_EQ(root.operands[0].object, "ball");
  const TreeNodeDesc& moved = root.operands[1];
  EXPECT_EQ(moved.kind, TreeKind::Transform);
  EXPECT_EQ(moved.transform.translate, V(0, 2, 0));
  EXPECT_EQ(moved.transform.scale, V(2));
  ASSERT_EQ(moved.operands.size(), 1u);
  EXPECT_EQ(moved.operands[0].kind, TreeKind::FreeForm);
  EXPECT_EQ(moved.operands[0].freeform.perturbations[0].name, "bump");
  const TreeNodeDesc& morph = root.operands[2];
  EXPECT_EQ(morph.kind, TreeKind::Morph);
  EXPECT_EQ(morph.s, 0.25);
  ASSERT_EQ(morph.operands.size(), 2u);
  EXPECT_EQ(morph.operands[1].kind, TreeKind::Subtraction);
  EXPECT_EQ(morph.operands[1].operands[0].freeform.degree, 4);
  // Every value has its place in the file, by the YAML's own key path.
  EXPECT_EQ(d.LocationOf("objects[1].tree.of[1].of.freeform.base.radius").line, 21);
  EXPECT_EQ(d.LocationOf("objects[1].tree.of[2].morph.to.subtraction[1]").line, 29);
}

TEST(SceneTree, BlendParametersTakeTheirDocumentedDefaults) {
  struct Case {
    const char* blend;
    NodeOp op;
    std::array<double, 3> p;
  };
  const Case cases[] = {
      {"r_union", NodeOp::RUnion, {0, 0, 0}},
      {"r_intersection", NodeOp::RIntersection, {0, 0, 0}},
      {"r0m_union", NodeOp::R0mUnion, {1, 0, 0}},
      {"r0m_intersection", NodeOp::R0mIntersection, {1, 0, 0}},
      {"ricci_union", NodeOp::RicciUnion, {2, 0, 0}},
      {"ricci_intersection", NodeOp::RicciIntersection, {2, 0, 0}},
      {"superelliptic_union", NodeOp::SuperellipticUnion, {1, 1, 2}},
      {"superelliptic_intersection", NodeOp::SuperellipticIntersection, {1, 1, 2}},
      {"liming_union", NodeOp::LimingUnion, {1, 1, 0.25}},
      {"liming_intersection", NodeOp::LimingIntersection, {1, 1, 0.25}},
  };
  for (const Case& c : cases) {
    const std::string text = std::string(R"(format: 1
objects:
  - tree:
      blend: )") + c.blend + R"(
      of: [{freeform: {base: {shape: sphere, radius: 1}}}, {freeform: {base: {shape: sphere, radius: 1}}}]
)";
    const SceneDesc d = LoadSceneText(text, "blend.yaml");
    EXPECT_EQ(d.objects[0].tree->blend, c.op) << c.blend;
    EXPECT_EQ(d.objects[0].tree->params, c.p) << c.blend;
  }
  // Pasko's a0 and the smooth blends' k are required; the rest keep their defaults.
  const SceneDesc d = LoadSceneText(R"(format: 1
objects:
  - tree:
      blend: pasko_intersection
      a0: -0.5
      of: [{freeform: {base: {shape: sphere, radius: 1}}}, {freeform: {base: {shape: sphere, radius: 1}}}]
)",
                                    "pasko.yaml");
  EXPECT_EQ(d.objects[0].tree->params, (std::array<double, 3>{-0.5, 1, 1}));
}

// ---- Building

TEST(SceneTree, BuildsThePostfixListAndWorldSpaceLeaves) {
  const SceneData s = BuildScene(Loaded());
  EXPECT_TRUE(s.objects.empty());  // the ball is hidden
  ASSERT_EQ(s.trees.size(), 1u);
  const TreeData& t = s.trees[0];
  EXPECT_EQ(t.name, "t");
  EXPECT_EQ(t.material, 0);  // the named material
  // ((ball ∪k moved) ∪k morph(from, to₀ − to₁)), folded left.
  const std::vector<std::pair<NodeOp, int>> expected = {
      {NodeOp::Leaf, 0},         {NodeOp::Leaf, 1},   {NodeOp::SmoothUnion, -1},
      {NodeOp::Leaf, 2},         {NodeOp::Leaf, 3},   {NodeOp::Leaf, 4},
      {NodeOp::Subtraction, -1}, {NodeOp::Morph, -1}, {NodeOp::SmoothUnion, -1}};
  ASSERT_EQ(t.nodes.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(t.nodes[i].op.op, expected[i].first) << i;
    EXPECT_EQ(t.nodes[i].leaf, expected[i].second) << i;
  }
  EXPECT_EQ(t.nodes[2].op.p[0], 0.5);
  EXPECT_EQ(t.nodes[8].op.p[0], 0.5);
  EXPECT_EQ(t.nodes[7].op.p[0], 0.25);

  ASSERT_EQ(t.leaves.size(), 5u);
  for (const FreeFormData& leaf : t.leaves) EXPECT_EQ(leaf.material, 0);
  EXPECT_EQ(t.leaves[0].name, "ball");
  EXPECT_EQ(t.leaves[1].name, "t.tree.of[1].of");
  EXPECT_EQ(t.leaves[4].name, "t.tree.of[2].morph.to.subtraction[1]");
  // 1 - |p - (1, 0, 1)|²: the ball's own transform, then the tree's.
  ExpectCoefficients(t.leaves[0].base, {-1, -1, -1, 0, 0, 0, 2, 0, 2, -1}, "ball");
  // 1 - 4|p|² scaled by 2 about the origin, then moved to (1, 2, 0): 1 - |p - (1, 2, 0)|².
  ExpectCoefficients(t.leaves[1].base, {-1, -1, -1, 0, 0, 0, 2, 4, 0, -4}, "moved");
  // Its perturbation, 1 - 16|p - (0.5, 0, 0)|², likewise: 1 - 4|p - (2, 2, 0)|².
  ASSERT_EQ(t.leaves[1].perturbations.size(), 1u);
  ExpectCoefficients(t.leaves[1].perturbations[0].quadric, {-4, -4, -4, 0, 0, 0, 16, 16, 0, -31},
                     "bump");
  EXPECT_EQ(t.leaves[1].perturbations[0].factor, 2.0);
  ExpectCoefficients(t.leaves[2].base, {-1, -1, -1, 0, 0, 0, 2, 0, 0, 0}, "from");
  ExpectCoefficients(t.leaves[3].base, {-1, -1, -1, 0, 0, 0, 2, 0, 0, 0}, "to[0]");
  EXPECT_EQ(t.leaves[3].degree, 4);
  // 1 - 4|p - (1, 0, 1)|².
  ExpectCoefficients(t.leaves[4].base, {-4, -4, -4, 0, 0, 0, 8, 0, 8, -7}, "to[1]");
  // Each leaf's own box.
  const V lo[] = {{0, -1, 0}, {0, 1, -1}}, hi[] = {{2, 1, 2}, {2.5, 3, 1}};
  for (int l = 0; l < 2; ++l) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(t.leaves[std::size_t(l)].bounds.lo[i], lo[l][i], 1e-9) << l << " " << i;
      EXPECT_NEAR(t.leaves[std::size_t(l)].bounds.hi[i], hi[l][i], 1e-9) << l << " " << i;
    }
  }
  // A smooth union holds both its operands' solids: the tree's box holds both leaves' boxes.
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(t.bounds.lo[i], std::min(lo[0][i], lo[1][i]) + 1e-9);
    EXPECT_GE(t.bounds.hi[i], std::max(hi[0][i], hi[1][i]) - 1e-9);
    EXPECT_TRUE(IsFinite(t.bounds.lo[i]) && IsFinite(t.bounds.hi[i]));
  }
}

TEST(SceneTree, HardOperatorsGiveExactBoxes) {
  const SceneData s = BuildScene(Loaded(R"(format: 1
objects:
  - name: lens
    tree:
      intersection:
        - freeform: {base: {shape: sphere, center: [-1, 0, 0], radius: 1.5}}
        - freeform: {base: {shape: sphere, center: [1, 0, 0], radius: 1.5}}
  - name: pair
    visible: false
    tree:
      union:
        - freeform: {base: {shape: sphere, center: [-1, 0, 0], radius: 1.5}}
        - freeform: {base: {shape: sphere, center: [1, 0, 0], radius: 1.5}}
        - freeform: {base: {shape: sphere, center: [0, 3, 0], radius: 0.5}}
)"));
  ASSERT_EQ(s.trees.size(), 1u);  // `pair` is hidden
  EXPECT_NEAR(s.trees[0].bounds.lo.x, -0.5, 1e-9);
  EXPECT_NEAR(s.trees[0].bounds.hi.x, 0.5, 1e-9);
  EXPECT_NEAR(s.trees[0].bounds.hi.y, 1.5, 1e-9);
  const std::vector<NodeOp> ops = {NodeOp::Leaf, NodeOp::Leaf, NodeOp::Intersection};
  ASSERT_EQ(s.trees[0].nodes.size(), 3u);
  for (std::size_t i = 0; i < ops.size(); ++i) EXPECT_EQ(s.trees[0].nodes[i].op.op, ops[i]);

  const SceneDesc d = Loaded(R"(format: 1
objects:
  - name: pair
    tree:
      union:
        - freeform: {base: {shape: sphere, center: [-1, 0, 0], radius: 1.5}}
        - freeform: {base: {shape: sphere, center: [1, 0, 0], radius: 1.5}}
        - freeform: {base: {shape: sphere, center: [0, 3, 0], radius: 0.5}}
)");
  const WorldTree w = TreeInWorld(d, d.objects[0]);
  EXPECT_EQ(w.problem, ObjectProblem::None);
  ASSERT_EQ(w.nodes.size(), 5u);
  EXPECT_EQ(w.nodes[2].op.op, NodeOp::Union);
  EXPECT_EQ(w.nodes[3].leaf, 2);
  EXPECT_EQ(w.nodes[4].op.op, NodeOp::Union);
  EXPECT_NEAR(w.bounds.lo.x, -2.5, 1e-9);
  EXPECT_NEAR(w.bounds.hi.x, 2.5, 1e-9);
  EXPECT_NEAR(w.bounds.hi.y, 3.5, 1e-9);
  EXPECT_NEAR(w.bounds.lo.y, -1.5, 1e-9);
}

const char* kCube = R"(format: 1
objects:
  - name: cube
    rotate: [0, 0, 90]
    BOUNDS
    tree:
      intersection:
        - freeform: {base: [-1, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
        - freeform: {base: [0, -1, 0, 0, 0, 0, 0, 0, 0, 1]}
        - freeform: {base: [0, 0, -1, 0, 0, 0, 0, 0, 0, 1]}
)";

std::string Cube(const std::string& bounds) {
  std::string text = kCube;
  text.replace(text.find("BOUNDS"), 6, bounds);
  return text;
}

TEST(SceneTree, SlabsNeedBoundsWhichAreKeptAsGiven) {
  EXPECT_EQ(Problems(Cube("visible: true")),
            std::vector<std::string>{
                "bad.yaml:3:5: objects[0].bounds: object is unbounded: give bounds (no box follows "
                "from its tree's quadrics and operators)"});
  const SceneData s =
      BuildScene(Loaded(Cube("bounds: {min: [-1, -1, -1], max: [1, 1, 1]}").c_str()));
  ASSERT_EQ(s.trees.size(), 1u);
  EXPECT_EQ(s.trees[0].bounds.lo, V(-1));
  EXPECT_EQ(s.trees[0].bounds.hi, V(1));
  // A slab's own box is all of space.
  EXPECT_EQ(s.trees[0].leaves[0].bounds.lo.x, -Infinity<double>());
  EXPECT_EQ(s.trees[0].leaves[2].bounds.hi.z, Infinity<double>());
  // Rotated 90° about z, 1 - x² becomes 1 - y².
  EXPECT_NEAR(s.trees[0].leaves[0].base.c[kXX], 0.0, 1e-15);
  EXPECT_NEAR(s.trees[0].leaves[0].base.c[kYY], -1.0, 1e-15);
}

TEST(SceneTree, FileBoundsAreIntersectedWithTheTreesBox) {
  const SceneData s = BuildScene(Loaded(R"(format: 1
objects:
  - bounds: {min: [0, -5, -5], max: [5, 5, 5]}
    tree:
      union:
        - freeform: {base: {shape: sphere, center: [-1, 0, 0], radius: 1.5}}
        - freeform: {base: {shape: sphere, center: [1, 0, 0], radius: 1.5}}
)"));
  ASSERT_EQ(s.trees.size(), 1u);
  EXPECT_NEAR(s.trees[0].bounds.lo.x, 0.0, 1e-9);
  EXPECT_NEAR(s.trees[0].bounds.hi.x, 2.5, 1e-9);
  EXPECT_NEAR(s.trees[0].bounds.lo.y, -1.5, 1e-9);
}

TEST(SceneTree, BuildSceneRefusesWhatTheLoaderWould) {
  SceneDesc d = Loaded();
  {
    SceneDesc bad = d;
    bad.objects[1].tree->operands[0].object = "bal";
    EXPECT_THROW(BuildScene(bad), ValueError);
  }
  {
    SceneDesc bad = d;
    bad.objects[1].tree->params[0] = 0.0;  // k must be > 0
    EXPECT_THROW(BuildScene(bad), ValueError);
  }
  {
    SceneDesc bad = d;
    bad.objects[1].tree->operands[2].s = 1.5;
    EXPECT_THROW(BuildScene(bad), ValueError);
  }
  {
    SceneDesc bad = d;
    bad.objects[1].tree->operands.resize(1);
    EXPECT_THROW(BuildScene(bad), ValueError);
  }
  {
    SceneDesc bad = d;
    bad.objects[1].tree->operands[2].operands[1].operands.resize(3);
    EXPECT_THROW(BuildScene(bad), ValueError);
  }
  {
    // A tree is not a leaf of another tree.
    SceneDesc bad = d;
    bad.objects[0].tree = TreeNodeDesc{};
    bad.objects[0].tree->freeform.base.kind = ShapeKind::Sphere;
    EXPECT_THROW(BuildScene(bad), ValueError);
  }
}

TEST(SceneTree, ComingUnboundedIsAProblemNotAnException) {
  SceneDesc d = Loaded();
  d.objects[1].tree->operands[2].operands[0].freeform.base.kind = ShapeKind::Plane;
  EXPECT_EQ(TreeInWorld(d, d.objects[1]).problem, ObjectProblem::Unbounded);
  EXPECT_THROW(BuildScene(d), ValueError);
}

TEST(SceneTree, LimitsThemselvesAreAccepted) {
  // 128 leaves, and a tree 31 levels deep.
  std::string wide = "format: 1\nobjects:\n  - tree:\n      union:\n";
  for (int i = 0; i < kMaxTreeLeaves; ++i)
    wide += "        - {freeform: {base: {shape: sphere, center: [" + std::to_string(i) +
            ", 0, 0], radius: 1}}}\n";
  const SceneData s = BuildScene(LoadSceneText(wide, "wide.yaml"));
  ASSERT_EQ(s.trees.size(), 1u);
  EXPECT_EQ(s.trees[0].leaves.size(), std::size_t(kMaxTreeLeaves));
  EXPECT_EQ(s.trees[0].nodes.size(), std::size_t(2 * kMaxTreeLeaves - 1));

  std::string deep = "{freeform: {base: {shape: sphere, radius: 1}}}";
  for (int level = 0; level < kMaxTreeStack - 1; ++level)
    deep = "{transform: {translate: [0.01, 0, 0]}, of: " + deep + "}";
  const SceneData t =
      BuildScene(LoadSceneText("format: 1\nobjects:\n  - tree: " + deep + "\n", "deep.yaml"));
  ASSERT_EQ(t.trees.size(), 1u);
  EXPECT_EQ(
      SizeOfTree(
          *LoadSceneText("format: 1\nobjects:\n  - tree: " + deep + "\n", "d.yaml").objects[0].tree)
          .depth,
      kMaxTreeStack - 1);
  EXPECT_NEAR(t.trees[0].leaves[0].bounds.hi.x, 1.0 + 0.01 * (kMaxTreeStack - 1), 1e-9);
  const std::vector<std::string> tooDeep =
      Problems("format: 1\nobjects:\n  - tree: {transform: {scale: 2}, of: " + deep + "}\n");
  ASSERT_EQ(tooDeep.size(), 1u);
  EXPECT_NE(tooDeep[0].find("the tree is nested more than 31 levels deep"), std::string::npos)
      << tooDeep[0];
}

}  // namespace
}  // namespace fm
