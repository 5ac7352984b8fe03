// Coefficient morphs (MATH.md §4): whole free-form states keyed and matched perturbation by
// perturbation, by name or by position, interpolated number by number, perturbations appearing and
// vanishing with their factor.
#include "anim/freeform_state.h"

#include <gtest/gtest.h>

#include "anim/clip.h"
#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "scene_data_bits.h"

namespace fm {
namespace {

using V = Vec3<double>;

const char* kStates = R"(format: 1
objects:
  - name: blob
    freeform:
      base: {shape: ellipsoid, radii: [1, 0.8, 0.7]}
      perturbations:
        - {shape: sphere, radius: 0.1, factor: 1}
timeline:
  frames: [0, 20]
  tracks:
    - target: objects.blob.freeform
      keys:
        - frame: 0
          value:
            base: {shape: ellipsoid, radii: [1, 0.8, 0.7]}
            degree: 3
            perturbations:
              - {name: tip, shape: sphere, center: [1, 0, 0], radius: 0.4, factor: 2}
              - {shape: sphere, center: [0, 1, 0], radius: 0.3, factor: 0, rotate: [0, 0, 0]}
              - {name: dent, quadric: [-4, -4, -4, 0, 0, 0, 0, 0, 0, 1], factor: -1}
        - frame: 10
          value:
            base: {shape: ellipsoid, radii: [2, 0.8, 0.7], translate: [0, 1, 0]}
            degree: 5
            perturbations:
              - {name: dent, quadric: [-2, -4, -4, 0, 0, 0, 1, 0, 0, 1], factor: -3}
              - {shape: sphere, center: [0, 2, 0], radius: 0.5, factor: 4, rotate: [0, 0, 90]}
              - {name: tip, shape: sphere, center: [3, 0, 0], radius: 0.6, factor: 0}
)";

TEST(StateMorph, StatesInterpolateNumberByNumberMatchedByNameAndPosition) {
  const Clip clip = LoadClipText(kStates, "states.yaml");
  const FreeFormDesc half = clip.DescriptionAt(5).objects[0].freeform;
  EXPECT_EQ(half.base.kind, ShapeKind::Ellipsoid);
  EXPECT_EQ(half.base.radii, V(1.5, 0.8, 0.7));
  EXPECT_EQ(half.base.transform.translate, V(0, 0.5, 0));
  EXPECT_EQ(half.degree, 3);  // held until the next key
  // The first key's order: tip, the unnamed one, dent; the second key's listed in another order.
  ASSERT_EQ(half.perturbations.size(), 3u);
  const PerturbationDesc& tip = half.perturbations[0];
  EXPECT_EQ(tip.name, "tip");
  EXPECT_EQ(tip.shape.center, V(2, 0, 0));
  EXPECT_DOUBLE_EQ(tip.shape.radius, 0.5);
  EXPECT_DOUBLE_EQ(tip.factor, 1.0);  // fading out through 0 at frame 10
  const PerturbationDesc& unnamed = half.perturbations[1];
  EXPECT_EQ(unnamed.shape.center, V(0, 1.5, 0));
  EXPECT_DOUBLE_EQ(unnamed.factor, 2.0);  // appearing from 0
  // Its rotation turns as a rotation: half of 90° about z.
  EXPECT_NEAR(unnamed.shape.transform.rotateDegrees.z, 45.0, 1e-12);
  const PerturbationDesc& dent = half.perturbations[2];
  EXPECT_EQ(dent.name, "dent");
  EXPECT_EQ(dent.shape.coefficients[0], -3.0);
  EXPECT_EQ(dent.shape.coefficients[6], 0.5);
  EXPECT_EQ(dent.factor, -2.0);
  // At and after the last key, the last state, in the first key's order.
  const FreeFormDesc end = clip.DescriptionAt(10).objects[0].freeform;
  EXPECT_EQ(end.degree, 5);
  EXPECT_EQ(end.perturbations[0].name, "tip");
  EXPECT_EQ(end.perturbations[0].factor, 0.0);
  EXPECT_EQ(end.perturbations[2].shape.coefficients[0], -2.0);
  EXPECT_EQ(clip.DescriptionAt(20).objects[0].freeform.perturbations[1].factor, 4.0);
  // Before the first key, the first state; the scene's own free form never shows.
  EXPECT_EQ(clip.DescriptionAt(-3).objects[0].freeform.perturbations.size(), 3u);
}

TEST(StateMorph, KeyStatesBuildExactlyAsTheSameFreeFormInAScene) {
  const Clip clip = LoadClipText(kStates, "states.yaml");
  const SceneDesc scene = LoadSceneText(R"(format: 1
objects:
  - name: blob
    freeform:
      base: {shape: ellipsoid, radii: [1, 0.8, 0.7]}
      degree: 3
      perturbations:
        - {name: tip, shape: sphere, center: [1, 0, 0], radius: 0.4, factor: 2}
        - {shape: sphere, center: [0, 1, 0], radius: 0.3, factor: 0, rotate: [0, 0, 0]}
        - {name: dent, quadric: [-4, -4, -4, 0, 0, 0, 0, 0, 0, 1], factor: -1}
)",
                                        "scene.yaml");
  test::ExpectSameBits(clip.SceneAt(0), BuildScene(scene));
}

TEST(StateMorph, FlattenAndWriteAreInverse) {
  const Clip clip = LoadClipText(kStates, "states.yaml");
  FreeFormDesc ff = clip.DescriptionAt(3).objects[0].freeform;
  const std::vector<double> values = FlattenFreeForm(ff);
  const std::vector<Channel> channels = FreeFormChannels(ff);
  ASSERT_EQ(values.size(), channels.size());
  // Ellipsoid 6 + transform 9, degree 1, two spheres 4 + 9 + factor, a quadric 10 + 9 + factor.
  EXPECT_EQ(values.size(), 15u + 1u + 2 * 14u + 20u);
  EXPECT_EQ(channels[15], Channel::Held);
  EXPECT_EQ(channels[9], Channel::Rotation);
  FreeFormDesc copy = ff;
  for (PerturbationDesc& p : copy.perturbations) p.factor = 99;
  WriteFreeForm(copy, values);
  EXPECT_EQ(FlattenFreeForm(copy), values);
}

TEST(StateMorph, MatchingReordersByNameAndKeepsUnnamedInPlace) {
  FreeFormDesc reference, state;
  for (const char* n : {"a", "", "b"}) {
    PerturbationDesc p;
    p.name = n;
    reference.perturbations.push_back(p);
  }
  for (const char* n : {"b", "", "a"}) {
    PerturbationDesc p;
    p.name = n;
    p.factor = n[0] ? n[0] : 1.0;
    state.perturbations.push_back(p);
  }
  EXPECT_TRUE(MatchState(reference, state).empty());
  EXPECT_EQ(state.perturbations[0].name, "a");
  EXPECT_EQ(state.perturbations[1].factor, 1.0);
  EXPECT_EQ(state.perturbations[2].name, "b");
  // An unnamed perturbation that moved: no match at its position.
  FreeFormDesc moved;
  for (const char* n : {"", "a", "b"}) {
    PerturbationDesc p;
    p.name = n;
    moved.perturbations.push_back(p);
  }
  const std::vector<StateProblem> problems = MatchState(reference, moved);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].where, StateProblem::Where::State);
  EXPECT_EQ(problems[1].where, StateProblem::Where::Perturbation);
  EXPECT_EQ(problems[1].perturbation, 0u);
  EXPECT_EQ(moved.perturbations[0].name, "");  // untouched
}

}  // namespace
}  // namespace fm
