// Targets inside tree objects (docs/CLIP_FORMAT.md, "Targets"): every animated value of a node,
// the paths that do not exist, and tracks that move a tree between and at its keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "anim/target.h"
#include "doc_examples.h"
#include "tree_example.h"

namespace fm {
namespace {

using V = Vec3<double>;

using test::Loaded;
using test::Problems;

// ---- Targets

TargetSlot Resolve(SceneDesc& scene, const std::string& path) {
  TargetResult r = ResolveTarget(scene, path);
  EXPECT_TRUE(r.slot) << path << ": " << r.message;
  return r.slot ? *r.slot : TargetSlot{};
}

std::string Problem(const std::string& path) {
  SceneDesc scene = Loaded();
  const TargetResult r = ResolveTarget(scene, path);
  EXPECT_FALSE(r.slot) << path;
  return r.message;
}

TEST(SceneTree, TargetsReachEveryAnimatedValueOfANode) {
  SceneDesc s = Loaded();
  TreeNodeDesc& root = *s.objects[1].tree;
  TargetSlot k = Resolve(s, "objects.t.tree.k");
  EXPECT_EQ(k.kind, ValueKind::Number);
  EXPECT_EQ(k.numbers[0], &root.params[0]);
  EXPECT_EQ(k.rule.message, "k must be > 0");
  EXPECT_FALSE(k.rule.ok(0.0));
  EXPECT_EQ(k.canonical, "objects[1].tree.k");
  EXPECT_EQ(k.object, &s.objects[1]);

  TargetSlot s0 = Resolve(s, "objects.t.tree.of[2].s");
  EXPECT_EQ(s0.numbers[0], &root.operands[2].s);
  EXPECT_TRUE(s0.clampToUnit);
  EXPECT_EQ(s0.canonical, "objects[1].tree.of[2].s");

  TargetSlot translate = Resolve(s, "objects[1].tree.of[1].translate");
  EXPECT_EQ(translate.kind, ValueKind::Vector);
  EXPECT_EQ(translate.numbers[1], &root.operands[1].transform.translate.y);
  EXPECT_EQ(Resolve(s, "objects.t.tree.of[1].rotate").kind, ValueKind::Rotation);
  EXPECT_TRUE(Resolve(s, "objects.t.tree.of[1].scale").rule.uniform);

  FreeFormDesc& moved = root.operands[1].operands[0].freeform;
  TargetSlot factor = Resolve(s, "objects.t.tree.of[1].of.freeform.perturbations.bump.factor");
  EXPECT_EQ(factor.numbers[0], &moved.perturbations[0].factor);
  EXPECT_EQ(factor.canonical, "objects[1].tree.of[1].of.freeform.perturbations[0].factor");
  EXPECT_EQ(Resolve(s, "objects.t.tree.of[1].of.freeform.base.radius").numbers[0],
            &moved.base.radius);
  EXPECT_EQ(Resolve(s, "objects.t.tree.of[1].of.freeform.degree").integer, &moved.degree);

  FreeFormDesc& to0 = root.operands[2].operands[1].operands[0].freeform;
  TargetSlot c = Resolve(s, "objects.t.tree.of[2].to.subtraction[0].freeform.base[9]");
  EXPECT_EQ(c.numbers[0], &to0.base.coefficients[9]);
  EXPECT_EQ(c.canonical, "objects[1].tree.of[2].to.subtraction[0].freeform.base.quadric[9]");
  TargetSlot state = Resolve(s, "objects.t.tree.of[2].from.freeform");
  EXPECT_EQ(state.kind, ValueKind::FreeForm);
  EXPECT_EQ(state.freeform, &root.operands[2].operands[0].freeform);

  // The object's own values, as for a free form.
  EXPECT_EQ(Resolve(s, "objects.t.translate").numbers[0], &s.objects[1].transform.translate.x);
  EXPECT_TRUE(TargetsOverlap("objects[1].tree.of[1]", "objects[1].tree.of[1].translate"));
  EXPECT_FALSE(TargetsOverlap("objects[1].tree.of[1]", "objects[1].tree.of[10].translate"));
}

TEST(SceneTree, TargetsThatDoNotExistSayWhere) {
  EXPECT_EQ(Problem("objects.t.tree.of[0].freeform"),
            "objects.t.tree.of[0] is the object leaf 'ball': animate objects.ball instead");
  EXPECT_EQ(Problem("objects.t.tree.alpha"),
            "objects.t.tree is a smooth_union blend: it has no 'alpha'");
  EXPECT_EQ(Problem("objects.t.tree.kk"),
            "objects.t.tree (a smooth_union blend) has no 'kk' (it has k or of)");
  EXPECT_EQ(Problem("objects.t.tree.blend"),
            "objects.t.tree.blend cannot be animated: a track animates numbers");
  EXPECT_EQ(Problem("objects.t.tree.of[3]"),
            "objects.t.tree.of[3] does not exist: objects.t.tree.of has 3 operands");
  EXPECT_EQ(Problem("objects.t.tree.of"),
            "objects.t.tree.of is a list: address an operand by index, objects.t.tree.of[0]");
  EXPECT_EQ(Problem("objects.t.tree.of[2].morph.s"),
            "objects.t.tree.of[2] is a morph node: its values are s, from and to, without "
            "'morph'");
  EXPECT_EQ(Problem("objects.t.tree.of[1].transform.translate"),
            "objects.t.tree.of[1] is a transform node: its values are translate, rotate, scale "
            "and of, without 'transform'");
  EXPECT_EQ(Problem("objects.t.tree.of[2].to.union[0]"),
            "objects.t.tree.of[2].to (a subtraction node) has no 'union' (it has subtraction)");
  EXPECT_EQ(Problem("objects.t.freeform"), "objects.t is a tree, not a free form");
  EXPECT_EQ(Problem("objects.ball.tree"), "objects.ball is a free form, not a tree");
  EXPECT_EQ(Problem("objects.t.tree"),
            "objects.t.tree is not a number: target one of its values, k or of");
}

TEST(SceneTree, TheDocumentedPathsNameTheDocumentedValues) {
  // docs/CLIP_FORMAT.md names values of the tree `bone` in docs/SCENE_FORMAT.md's example.
  std::ifstream in(std::filesystem::path(FM_SOURCE_DIR) / "docs/SCENE_FORMAT.md");
  std::string bone;
  for (const std::string& block : test::CompleteYamlExamples(in))
    if (block.find("name: bone") != std::string::npos) bone = block;
  ASSERT_FALSE(bone.empty());
  SceneDesc s = LoadSceneText(bone, "bone.yaml");
  TreeNodeDesc& root = *s.objects[1].tree;
  EXPECT_EQ(Resolve(s, "objects.bone.tree.k").numbers[0], &root.params[0]);
  EXPECT_EQ(Resolve(s, "objects.bone.tree.of[3].s").numbers[0], &root.operands[3].s);
  EXPECT_EQ(Resolve(s, "objects.bone.tree.of[0].translate").numbers[0],
            &root.operands[0].transform.translate.x);
  TargetSlot radius = Resolve(s, "objects.bone.tree.of[2].subtraction[1].freeform.base.radius");
  ASSERT_EQ(radius.numbers.size(), 1u);
  EXPECT_EQ(*radius.numbers[0], 0.12);
}

// ---- Tracks

const char* kTracks = R"(timeline:
  frames: [0, 10]
  tracks:
    - target: objects.t.tree.k
      keys: [{frame: 0, value: 0.5}, {frame: 10, value: 1}]
    - target: objects.t.tree.of[2].s
      interpolation: back_in_out
      keys: [{frame: 0, value: 0}, {frame: 10, value: 1}]
    - target: objects.t.tree.of[1].translate
      keys: [{frame: 0, value: [0, 2, 0]}, {frame: 10, value: [0, 4, 0]}]
    - target: objects.t.tree.of[1].of.freeform.perturbations.bump.factor
      keys: [{frame: 0, value: 2}, {frame: 10, value: 0}]
    - target: objects.ball.translate
      keys: [{frame: 0, value: [0, 0, 1]}, {frame: 10, value: [0, 0, 3]}]
)";

TEST(SceneTree, TracksMoveTheValuesInsideATree) {
  const Clip clip = LoadClipText(std::string(test::kTree) + kTracks, "tracks.yaml");
  const SceneData at5 = clip.SceneAt(5);
  ASSERT_EQ(at5.trees.size(), 1u);
  const TreeData& t = at5.trees[0];
  EXPECT_EQ(t.nodes[2].op.p[0], 0.75);
  EXPECT_EQ(t.nodes[8].op.p[0], 0.75);
  EXPECT_NEAR(t.nodes[7].op.p[0], 0.5, 1e-9);  // back_in_out is symmetric about its middle
  // The transform node at (0, 3, 0), so the moved sphere's centre is at (1, 3, 0).
  EXPECT_NEAR(t.leaves[1].base.Value(V(1, 3, 0)), 1.0, 1e-9);
  EXPECT_EQ(t.leaves[1].perturbations[0].factor, 1.0);
  // The ball's own translate moved it to (0, 0, 2), then the tree's to (1, 0, 2).
  EXPECT_NEAR(t.leaves[0].base.Value(V(1, 0, 2)), 1.0, 1e-9);
  // Between keys a morph's s overshoots and is clamped.
  for (double frame : {0.5, 1.0, 9.0, 9.5}) {
    const double s = clip.SceneAt(frame).trees[0].nodes[7].op.p[0];
    EXPECT_GE(s, 0.0) << frame;
    EXPECT_LE(s, 1.0) << frame;
  }
  EXPECT_EQ(clip.SceneAt(0.5).trees[0].nodes[7].op.p[0], 0.0);
}

// One scene, three timelines: each problem is reported alone, as the key checks run only on an
// otherwise good file.
const char* kKeyed = R"(format: 1
objects:
  - name: ball
    visible: false
    bounds: {min: [-2, -2, -2], max: [2, 2, 2]}
    freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]
  - name: t
    tree:
      union:
        - object: ball
        - freeform: {base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]}
timeline:
  frames: [0, 10]
  tracks:
)";

TEST(SceneTree, EveryKeyOfATrackMovingATreeMustBuild) {
  // A leaf's base keyed to a cylinder, then the hidden object's base: it keeps its own bounds, but
  // the tree using it has none. Then a whole leaf state that is positive everywhere.
  EXPECT_EQ(
      Problems(std::string(kKeyed) + R"(    - target: objects.t.tree.union[1].freeform.base
      keys:
        - {frame: 0, value: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]}
        - {frame: 10, value: [-1, 0, -1, 0, 0, 0, 0, 0, 0, 1]}
)"),
      std::vector<std::string>{
          "bad.yaml:19:11: timeline.tracks[0].keys[1]: at this key (frame 10) 't' is "
          "unbounded: give it bounds (no box follows from its tree's quadrics and operators)"});
  EXPECT_EQ(Problems(std::string(kKeyed) + R"(    - target: objects.ball.freeform.base[1]
      keys: [{frame: 0, value: -1}, {frame: 4, value: 0}]
)"),
            std::vector<std::string>{
                "bad.yaml:17:37: timeline.tracks[0].keys[1]: at this key (frame 4) 't' (a tree "
                "using 'ball') is unbounded: give it bounds (no box follows from its tree's "
                "quadrics and operators)"});
  EXPECT_EQ(Problems(std::string(kKeyed) + R"(    - target: objects.t.tree.union[1].freeform
      keys:
        - {frame: 0, value: {base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]}}
        - {frame: 6, value: {base: [0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}}
)"),
            std::vector<std::string>{
                "bad.yaml:19:29: timeline.tracks[0].keys[1].value: in this state the tree is "
                "unbounded: give the object bounds (no box follows from its tree's quadrics and "
                "operators)"});
}

}  // namespace
}  // namespace fm
