// Textured objects of a clip: the texture block loads to its documented values, its fields are
// track targets, shapes' placements carry their canonical frames onto the shapes, and the clip's
// samples follow the object's own motion exactly and replay the same whatever frames are asked.
#include "anim/texturing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "anim/clip.h"
#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "anim/target.h"
#include "anim/timeline.h"

namespace fm {
namespace {

const char* kScene = R"(format: 1
image: {width: 64, height: 48}
objects:
  - name: ball
    rotate: [0, 30, 0]
    freeform:
      base: {shape: ellipsoid, radii: [1, 0.8, 0.6]}
      perturbations:
        - {name: bump, shape: sphere, center: [0.8, 0, 0], radius: 0.4, factor: 2}
    texture:
      chart: cylindrical
      axis: [0, 1, 0]
      repeat: [3, 2]
      checker: {checks: 4, colors: [[1, 0, 0], [0, 0, 1]]}
      spacing: 0.1
      fields:
        - {type: stick}
        - {type: twist, axis: [0, 1, 0], rate: 2, weight: 0.5}
        - {type: jitter, amplitude: 0.01, seed: 9}
  - name: plain
    visible: false
    freeform: {base: {shape: sphere, radius: 1}}
    texture: {}
)";

TEST(TextureDesc, LoadsEveryKeyAndTheDefaults) {
  const SceneDesc s = LoadSceneText(kScene, "scene.yaml");
  ASSERT_TRUE(s.objects[0].texture);
  const TextureDesc& t = *s.objects[0].texture;
  EXPECT_EQ(t.chart, ChartChoice::Cylindrical);
  EXPECT_EQ(t.axis, Vec3<double>(0, 1, 0));
  EXPECT_FALSE(t.center);
  EXPECT_EQ(t.repeat, Vec2<double>(3, 2));
  EXPECT_EQ(t.source.kind, TextureSource::Kind::Checker);
  EXPECT_EQ(t.source.checks, 4.0);
  EXPECT_EQ(t.source.colorB, Vec3<double>(0, 0, 1));
  ASSERT_TRUE(t.spacing);
  EXPECT_EQ(*t.spacing, 0.1);
  ASSERT_EQ(t.fields.size(), 3u);
  EXPECT_EQ(t.fields[1].kind, FieldKind::Twist);
  EXPECT_EQ(t.fields[1].rate, 2.0);
  EXPECT_EQ(t.fields[1].weight, 0.5);
  EXPECT_EQ(t.fields[2].kind, FieldKind::Jitter);
  EXPECT_EQ(t.fields[2].seed, 9u);
  EXPECT_EQ(t.fields[2].scale, 0.5);  // the documented default

  const TextureDesc& d = *s.objects[1].texture;  // `texture: {}`: every default
  EXPECT_EQ(d.chart, ChartChoice::Spherical);
  EXPECT_EQ(d.source.kind, TextureSource::Kind::Checker);
  EXPECT_EQ(d.source.checks, 8.0);
  EXPECT_FALSE(d.spacing);
  ASSERT_EQ(d.fields.size(), 1u);
  EXPECT_EQ(d.fields[0].kind, FieldKind::Stick);
  // 1/40 of the longest side of the unit sphere's box (which the bounds pad by a few roundings).
  EXPECT_NEAR(SpacingOf(s.objects[1], AdvectionFrameOf(s.objects[1]).bounds), 2.0 / 40.0, 1e-9);
}

TEST(TextureTargets, FieldNumbersResolveAndFixedValuesDoNot) {
  SceneDesc s = LoadSceneText(kScene, "scene.yaml");
  TargetResult r = ResolveTarget(s, "objects.ball.texture.fields[1].rate");
  ASSERT_TRUE(r.slot) << r.message;
  EXPECT_EQ(r.slot->numbers[0], &s.objects[0].texture->fields[1].rate);
  EXPECT_EQ(r.slot->canonical, "objects[0].texture.fields[1].rate");
  r = ResolveTarget(s, "objects.ball.texture.fields[2].amplitude");
  ASSERT_TRUE(r.slot) << r.message;
  EXPECT_EQ(r.slot->rule.message, "amplitude must be >= 0");
  r = ResolveTarget(s, "objects.ball.texture.fields[1].axis[1]");
  ASSERT_TRUE(r.slot) << r.message;
  EXPECT_EQ(r.slot->numbers[0], &s.objects[0].texture->fields[1].axis.y);

  r = ResolveTarget(s, "objects.ball.texture.chart");
  EXPECT_FALSE(r.slot);
  EXPECT_NE(r.message.find("cannot be animated"), std::string::npos) << r.message;
  r = ResolveTarget(s, "objects.ball.texture.fields[0].rate");  // a stick field has no rate
  EXPECT_FALSE(r.slot);
  EXPECT_NE(r.message.find("stick field"), std::string::npos) << r.message;
  r = ResolveTarget(s, "objects.ball.texture.fields[3].weight");
  EXPECT_FALSE(r.slot);
  EXPECT_NE(r.message.find("does not exist"), std::string::npos) << r.message;
}

TEST(TextureTargets, ATrackAnimatesAFieldParameter) {
  const Clip clip = LoadClipText(std::string(kScene) + R"(timeline:
  frames: [0, 10]
  tracks:
    - target: objects.ball.texture.fields[1].rate
      interpolation: linear
      keys: [{frame: 0, value: 2}, {frame: 10, value: 7}]
)",
                                 "clip.yaml");
  EXPECT_DOUBLE_EQ(clip.DescriptionAt(4.0).objects[0].texture->fields[1].rate, 4.0);
  EXPECT_DOUBLE_EQ(AdvectionFrameOf(clip.DescriptionAt(10.0).objects[0]).fields[1].rate, 7.0);
}

// Points of each shape's canonical surface (the unit sphere, the unit cylinder about z, the cone
// of its half angle about z, ...) mapped by the placement lie on the shape's own quadric.
TEST(ShapePlacement, CarriesTheCanonicalSurfaceOntoTheShape) {
  enum Form { Sphere, Cylinder, Plane, Hyperboloid };
  struct Case {
    const char* yaml;
    Form form;
  };
  const Case cases[] = {
      {"{shape: sphere, center: [1, 2, 3], radius: 0.5}", Sphere},
      {"{shape: ellipsoid, center: [0, -1, 0], radii: [2, 1, 0.5], rotate: [10, 20, 30]}", Sphere},
      {"{shape: cylinder, center: [1, 0, 0], axis: [1, 1, 0], radius: 0.3}", Cylinder},
      {"{shape: cylinder, axis: [0, 0, -1], radius: 2}", Cylinder},
      {"{shape: plane, normal: [0, 1, 1], offset: 0.5}", Plane},
      {"{shape: hyperboloid, center: [0, 1, 0], axis: [0, 1, 0], radius: 0.5, height: 2}",
       Hyperboloid},
  };
  for (const Case& c : cases) {
    const SceneDesc s = LoadSceneText(
        std::string("format: 1\nobjects:\n  - bounds: {min: [-9, -9, -9], max: [9, 9, 9]}\n"
                    "    freeform: {base: ") +
            c.yaml + "}\n",
        "shape.yaml");
    const ShapeDesc& shape = s.objects[0].freeform.base;
    const Quadric<double> q = ShapeQuadric(shape);
    const Affine placement = ShapePlacement(shape);
    // The quadric's scale is arbitrary: compare with its gradient, a first-order distance.
    for (double a = 0.1; a < 6.2; a += 0.7) {
      for (double h = -0.8; h <= 0.8; h += 0.4) {
        // A point of the canonical surface, by its own equation.
        Vec3<double> local(0.0);
        switch (c.form) {
          case Sphere:  // x² + y² + z² = 1
            local = {std::cos(a) * std::sqrt(1 - h * h), std::sin(a) * std::sqrt(1 - h * h), h};
            break;
          case Cylinder:  // x² + y² = 1
            local = {std::cos(a), std::sin(a), 3 * h};
            break;
          case Plane:  // z = 0
            local = {std::cos(a) * 2, std::sin(a) * 2, 0};
            break;
          case Hyperboloid:  // x² + y² − z² = 1
            local = {std::cos(a) * std::sqrt(1 + h * h), std::sin(a) * std::sqrt(1 + h * h), h};
            break;
        }
        const Vec3<double> p = placement(local);
        EXPECT_LT(std::abs(q.Value(p)) / glm::length(q.Gradient(p)), 1e-9) << c.yaml;
      }
    }
  }
}

const char* kRigid = R"(format: 1
image: {width: 64, height: 48}
objects:
  - name: ball
    freeform:
      base: {shape: ellipsoid, radii: [1, 0.7, 0.5]}
      perturbations:
        - {shape: sphere, center: [0.7, 0, 0], radius: 0.4, factor: 3}
    texture: {spacing: 0.08}
timeline:
  frames: [0, 30]
  tracks:
    - target: objects.ball.rotate
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 30, value: [40, 170, -20]}]
    - target: objects.ball.translate
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 30, value: [2, -1, 3]}]
)";

TEST(ClipTextures, TheObjectsOwnMotionCarriesItsSamplesExactly) {
  const Clip clip = LoadClipText(kRigid, "rigid.yaml");
  ClipTextures textures(clip, 1);
  ASSERT_FALSE(textures.Empty());
  const SampleSet seeded = textures.Samples(0);
  ASSERT_GT(seeded.positions.size(), 100u);
  const SceneData scene = TexturedSceneAt(clip, textures, 30);
  ASSERT_EQ(scene.textured.size(), 1u);
  EXPECT_EQ(scene.textured[0].object, 0);
  const TextureMesh& mesh = scene.textured[0].mesh;
  // The free form does not change in its own frame, so the samples are where they were seeded,
  // bit for bit, and the world mesh is the object's transform at frame 30 applied to them.
  ASSERT_EQ(mesh.positions.size(), seeded.positions.size());
  const Affine world = AffineFromTransform(clip.DescriptionAt(30.0).objects[0].transform);
  for (std::size_t i = 0; i < seeded.positions.size(); ++i) {
    EXPECT_EQ(textures.Samples(0).positions[i], seeded.positions[i]);
    EXPECT_EQ(mesh.positions[i], world(seeded.positions[i]));
    EXPECT_EQ(mesh.uvs[i], seeded.uvs[i]);
  }
  // And on the world surface of frame 30.
  const FreeFormData& ff = scene.objects[0];
  for (std::size_t i = 0; i < mesh.positions.size(); i += 7) {
    double f = ff.base.Value(mesh.positions[i]);
    Vec3<double> g = ff.base.Gradient(mesh.positions[i]);
    for (const Perturbation<double>& p : ff.perturbations) {
      const double q = p.quadric.Value(mesh.positions[i]);
      if (q > 0) {
        f += p.factor * q * q * q;
        g += p.factor * 3 * q * q * p.quadric.Gradient(mesh.positions[i]);
      }
    }
    EXPECT_LT(std::abs(f) / glm::length(g), 1e-9);
  }
}

const char* kMoving = R"(format: 1
image: {width: 64, height: 48}
objects:
  - name: ball
    freeform:
      base: {shape: sphere, radius: 0.8}
      perturbations:
        - {name: bump, shape: sphere, center: [0.7, 0, 0], radius: 0.4, factor: 3}
    texture:
      spacing: 0.08
      fields: [{type: stick}, {type: jitter, amplitude: 0.004, seed: 3}]
timeline:
  frames: [0, 12]
  tracks:
    - target: objects.ball.freeform.perturbations.bump.center
      keys: [{frame: 0, value: [0.7, 0, 0]}, {frame: 12, value: [0, 0.7, 0]}]
)";

TEST(ClipTextures, AnyChoiceOfFramesReplaysTheSameAdvection) {
  const Clip clip = LoadClipText(kMoving, "moving.yaml");
  ClipTextures stepped(clip, 1);
  for (int f = 0; f <= 12; ++f) stepped.AdvanceTo(f);
  ClipTextures jumped(clip, 2);
  jumped.AdvanceTo(5);
  jumped.AdvanceTo(12);
  EXPECT_EQ(stepped.Frame(), 12);
  const SampleSet& a = stepped.Samples(0);
  const SampleSet& b = jumped.Samples(0);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.uvs, b.uvs);
  EXPECT_EQ(a.triangles, b.triangles);
  // The bump moved, so the samples did too.
  EXPECT_NE(a.positions, ClipTextures(clip, 1).Samples(0).positions);
  // Frames are computed in order.
  EXPECT_THROW(jumped.AdvanceTo(11), ValueError);
}

}  // namespace
}  // namespace fm
