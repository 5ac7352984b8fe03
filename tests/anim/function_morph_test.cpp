// Function morphs (MATH.md §4): objects that blend two others, hidden objects, the blend's s
// animated, and what BuildScene makes of them.
#include <gtest/gtest.h>

#include <algorithm>

#include "anim/clip.h"
#include "anim/freeform_state.h"
#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "scene_data_bits.h"

namespace fm {
namespace {

using V = Vec3<double>;

const char* kMorph = R"(format: 1
materials:
  gold: {color: [0.9, 0.7, 0.2]}
objects:
  - name: ball
    visible: false
    translate: [0.5, 0, 0]
    material: {color: [1, 0, 0]}
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: sphere, center: [1, 0, 0], radius: 0.4, factor: 2}
  - name: egg
    material: gold
    freeform:
      base: {shape: ellipsoid, radii: [0.6, 1.2, 0.6]}
      degree: 4
  - name: mix
    morph: {from: ball, to: egg, s: 0.25}
  - name: ghost
    visible: false
    morph: {from: egg, to: ball}
timeline:
  frames: [0, 10]
  tracks:
    - target: objects.mix.morph.s
      interpolation: elastic_out
      keys: [{frame: 0, value: 0}, {frame: 10, value: 1}]
)";

TEST(FunctionMorph, LoadsWithDefaultsAndHiddenObjects) {
  const SceneDesc d = LoadSceneText(kMorph, "morph.yaml");
  ASSERT_EQ(d.objects.size(), 4u);
  EXPECT_FALSE(d.objects[0].visible);
  EXPECT_TRUE(d.objects[1].visible);
  EXPECT_FALSE(d.objects[1].morph);
  ASSERT_TRUE(d.objects[2].morph);
  EXPECT_EQ(d.objects[2].morph->from, "ball");
  EXPECT_EQ(d.objects[2].morph->to, "egg");
  EXPECT_EQ(d.objects[2].morph->s, 0.25);
  EXPECT_EQ(d.objects[3].morph->s, 0.0);  // the default
  EXPECT_FALSE(d.objects[3].visible);
}

TEST(FunctionMorph, BuildSceneBlendsTheWorldSpaceFreeFormsOfBothObjects) {
  const SceneData s = BuildScene(LoadSceneText(kMorph, "morph.yaml"));
  // Hidden objects are not drawn; hidden morphs neither.
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "egg");
  ASSERT_EQ(s.morphs.size(), 1u);
  const MorphData& m = s.morphs[0];
  EXPECT_EQ(m.name, "mix");
  EXPECT_EQ(m.s, 0.25);
  // Each side is exactly what the object would build to on its own, material included.
  SceneDesc alone = LoadSceneText(kMorph, "morph.yaml");
  alone.objects[0].visible = true;
  const SceneData withBall = BuildScene(alone);
  ASSERT_EQ(withBall.objects.size(), 2u);
  test::ExpectSameBits(m.from, withBall.objects[0], "from");
  test::ExpectSameBits(m.to, s.objects[0], "to");
  EXPECT_EQ(m.from.degree, 3);
  EXPECT_EQ(m.to.degree, 4);
  EXPECT_EQ(m.from.perturbations.size(), 1u);
  EXPECT_TRUE(m.to.perturbations.empty());
  // The ball's translate reached world space: its centre is at x = 0.5.
  EXPECT_NEAR(m.from.base.Value(V(0.5, 0, 0)), 1.0, 1e-12);
  // Materials: gold first (named), then the ball's own; the hidden ball keeps its material.
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(m.to.material, 0);
  EXPECT_EQ(m.from.material, 1);
  EXPECT_EQ(s.materials[1].color, V(1, 0, 0));
}

TEST(FunctionMorph, AnimatedSIsClampedToTheUnitInterval) {
  const Clip clip = LoadClipText(kMorph, "morph.yaml");
  EXPECT_EQ(clip.SceneAt(0).morphs[0].s, 0.0);
  EXPECT_EQ(clip.SceneAt(10).morphs[0].s, 1.0);
  // elastic_out overshoots 1 early on; s stays within [0, 1].
  double highest = 0.0;
  for (double f = 0.0; f <= 10.0; f += 0.05) {
    const double s = clip.SceneAt(f).morphs[0].s;
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    highest = std::max(highest, s);
  }
  EXPECT_EQ(highest, 1.0);
  EXPECT_EQ(clip.DescriptionAt(1.5).objects[2].morph->s, 1.0);
}

TEST(FunctionMorph, BuildSceneRefusesWhatTheLoaderWould) {
  SceneDesc d = LoadSceneText(kMorph, "morph.yaml");
  d.objects[2].morph->s = 1.5;
  EXPECT_THROW(BuildScene(d), ValueError);
  d = LoadSceneText(kMorph, "morph.yaml");
  d.objects[2].morph->to = "mix";
  EXPECT_THROW(BuildScene(d), ValueError);
  d.objects[2].morph->to = "nothing";
  EXPECT_THROW(BuildScene(d), ValueError);
}

}  // namespace
}  // namespace fm
