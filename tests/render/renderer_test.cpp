#include "render_cpu/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "core/error.h"

namespace fm {
namespace {

SceneData FromText(const std::string& yaml) { return BuildScene(LoadSceneText(yaml, "test.yaml")); }

const char* kSphere = R"(format: 1
image: {width: 33, height: 21}
camera: {type: perspective, position: [0, 0, 4], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
objects:
  - freeform:
      base: {shape: sphere, center: [0, 0, 0], radius: 1}
)";

TEST(Renderer, DepthAndNormalMatchTheAnalyticSphere) {
  RenderSettings s;
  s.depth = s.normal = true;
  const SceneData scene = FromText(kSphere);
  const FrameBuffers f = RenderFrame(scene, s);
  ASSERT_EQ(f.width, 33);
  ASSERT_EQ(f.height, 21);
  int hits = 0;
  for (int j = 0; j < f.height; ++j) {
    for (int i = 0; i < f.width; ++i) {
      const Ray<double> r = CameraRay(scene.camera, i, j);
      const double b = glm::dot(r.origin, r.direction), c = glm::dot(r.origin, r.origin) - 1;
      const double disc = b * b - c;
      const std::size_t idx = std::size_t(j) * f.width + i;
      if (disc < 1e-9) {
        if (disc < -1e-9) {
          EXPECT_TRUE(std::isinf(f.depth[idx]));
          EXPECT_EQ(f.rgba[idx * 4 + 3], 0.0f);
          EXPECT_EQ(f.normal[idx * 3], 0.0f);
        }
        continue;
      }
      ++hits;
      const double t = c / (-b + std::sqrt(disc));
      EXPECT_NEAR(f.depth[idx], t, 1e-6 * t);
      const Vec3<double> n = glm::normalize(r.origin + t * r.direction);
      EXPECT_NEAR(f.normal[idx * 3 + 0], n.x, 1e-6);
      EXPECT_NEAR(f.normal[idx * 3 + 1], n.y, 1e-6);
      EXPECT_NEAR(f.normal[idx * 3 + 2], n.z, 1e-6);
      EXPECT_EQ(f.rgba[idx * 4 + 3], 1.0f);
    }
  }
  EXPECT_GT(hits, 50);
}

TEST(Renderer, OrthographicDepthIsDistanceFromTheImagePlane) {
  const SceneData scene = FromText(R"(format: 1
image: {width: 9, height: 9}
camera: {type: orthographic, position: [0, 0, 3], look_at: [0, 0, 0], up: [0, 1, 0], height: 4}
objects:
  - freeform:
      base: {shape: sphere, center: [0, 0, 0], radius: 1}
)");
  RenderSettings s;
  s.depth = true;
  const FrameBuffers f = RenderFrame(scene, s);
  // Centre pixel (4, 4): the ray starts at (0, 0, 3) and meets the sphere at z = 1.
  EXPECT_NEAR(f.depth[4 * 9 + 4], 2.0, 1e-12);
  // Pixel (5, 4): x = (2·5.5/9 − 1)·2 = 4/9; z = sqrt(1 − x²).
  const double x = 4.0 / 9.0;
  EXPECT_NEAR(f.depth[4 * 9 + 5], 3.0 - std::sqrt(1 - x * x), 1e-6);
}

TEST(Renderer, NearestObjectWinsInTheDepthBuffer) {
  const SceneData scene = FromText(R"(format: 1
image: {width: 5, height: 5}
materials:
  red: {color: [1, 0, 0], specular: 0}
  green: {color: [0, 1, 0], specular: 0}
objects:
  - {name: far, material: red, freeform: {base: {shape: sphere, center: [0, 0, -1], radius: 1}}}
  - {name: near, material: green, freeform: {base: {shape: sphere, center: [0, 0, 0.5], radius: 0.5}}}
)");
  RenderSettings s;
  s.depth = true;
  const FrameBuffers f = RenderFrame(scene, s);
  const std::size_t centre = 2 * 5 + 2;
  EXPECT_NEAR(f.depth[centre], 3.0, 1e-6);  // the near sphere's front at z = 1
  EXPECT_EQ(f.rgba[centre * 4 + 0], 0.0f);    // green, not red
  EXPECT_GT(f.rgba[centre * 4 + 1], 0.0f);
}

TEST(Renderer, OnlyRequestedBuffersAreAllocated) {
  const SceneData scene = FromText(kSphere);
  const FrameBuffers f = RenderFrame(scene, RenderSettings{});
  EXPECT_FALSE(f.HasDepth());
  EXPECT_FALSE(f.HasNormal());
  EXPECT_TRUE(f.object.empty());
  EXPECT_FALSE(f.HasUv());
  EXPECT_EQ(f.rgba.size(), std::size_t(33 * 21 * 4));
}

TEST(Renderer, SizeOverrideKeepsTheCamera) {
  RenderSettings s;
  s.width = 66;
  s.height = 42;
  s.depth = true;
  const FrameBuffers f = RenderFrame(FromText(kSphere), s);
  EXPECT_EQ(f.width, 66);
  EXPECT_EQ(f.height, 42);
  // Same aspect, so the middle of the image still looks at the sphere's centre: depth 3.
  EXPECT_NEAR(f.depth[21 * 66 + 33], 3.0, 1e-3);
}

TEST(Renderer, CancelStopsTheRender) {
  std::atomic<bool> cancel{true};
  RenderControl control;
  control.cancel = &cancel;
  EXPECT_THROW(RenderFrame(FromText(kSphere), RenderSettings{}, control), Cancelled);
}

TEST(Renderer, ProgressReachesEveryTile) {
  int last = 0, total = 0;
  RenderControl control;
  control.progress = [&](int done, int tiles) {
    last = std::max(last, done);
    total = tiles;
  };
  RenderSettings s;
  s.tileSize = 8;
  RenderFrame(FromText(kSphere), s, control);
  EXPECT_EQ(total, 5 * 3);  // ceil(33/8) × ceil(21/8)
  EXPECT_EQ(last, total);
}

TEST(Renderer, StatsCountThePerturbationsEachPixelConsiders) {
  // A perturbation of radius 0.2 on the sphere's right edge reaches only the tiles around it.
  const SceneData scene = FromText(R"(format: 1
image: {width: 64, height: 64}
camera: {type: orthographic, position: [0, 0, 4], look_at: [0, 0, 0], up: [0, 1, 0], height: 4}
objects:
  - freeform:
      base: {shape: sphere, center: [0, 0, 0], radius: 1}
      perturbations:
        - {shape: sphere, center: [1, 0, 0], radius: 0.2, factor: 1}
        - {shape: sphere, center: [0, 1, 0], radius: 0.2, factor: -1}
)");
  RenderSettings s;
  s.tileSize = 8;
  RenderStats stats;
  RenderControl control;
  control.stats = &stats;
  RenderFrame(scene, s, control);
  EXPECT_EQ(stats.perturbationsPerPixel, 2.0);
  // At 16 pixels per unit the first support's box covers pixel columns 44.8–51.2 and rows
  // 28.8–35.2 (the second's likewise): each touches two of the four 32×32 pruning cells,
  // whatever the tile size, so at most 2 · 2 · 1024 pixel-perturbations over 4096 pixels.
  EXPECT_GT(stats.activePerturbationsPerPixel, 0.0);
  EXPECT_LE(stats.activePerturbationsPerPixel, 2.0 * 2 * 1024 / 4096);
  RenderStats tiled;
  control.stats = &tiled;
  s.tileSize = 5;
  RenderFrame(scene, s, control);
  EXPECT_EQ(tiled.activePerturbationsPerPixel, stats.activePerturbationsPerPixel);
  control.stats = &stats;
  s.prune = false;
  RenderFrame(scene, s, control);
  EXPECT_EQ(stats.activePerturbationsPerPixel, 2.0);
}

TEST(Renderer, RejectsBadSettings) {
  const SceneData scene = FromText(kSphere);
  RenderSettings s;
  s.tileSize = 0;
  EXPECT_THROW(RenderFrame(scene, s), ValueError);
  s = RenderSettings{};
  s.trace.march.steps = 0;
  EXPECT_THROW(RenderFrame(scene, s), ValueError);
}

// Pruning leaves each cell only the objects its rays can meet, so a view's k-th object is not the
// scene's; the object ids a frame reports are the scene's, pruned or not.
TEST(Renderer, ObjectIdsAreTheScenesWhateverPruningKept) {
  SceneData scene = FromText(R"(format: 1
image: {width: 96, height: 32}
camera: {position: [0, 0, 6], fov_y: 30}
objects:
  - {freeform: {base: {shape: sphere, center: [-1.1, 0, 0], radius: 0.5}}}
  - {freeform: {base: {shape: sphere, center: [1.1, 0, 0], radius: 0.5}}}
)");
  for (const bool prune : {true, false}) {
    RenderSettings s;
    s.prune = prune;
    s.object = true;
    const FrameBuffers f = RenderFrame(scene, s);
    ASSERT_EQ(f.object.size(), std::size_t(96 * 32));
    auto at = [&](int i, int j) { return f.object[std::size_t(j) * 96 + std::size_t(i)]; };
    // The spheres' centres project to x = 48 ∓ 1.1 / (6 tan 15°) · 16 ≈ 48 ∓ 10.9.
    EXPECT_EQ(at(37, 16), 0) << "prune " << prune;
    EXPECT_EQ(at(59, 16), 1) << "prune " << prune;
    EXPECT_EQ(at(2, 2), -1) << "prune " << prune;
    EXPECT_FALSE(f.HasDepth());  // read by the texture pass, then dropped: not asked for
  }
}

}  // namespace
}  // namespace fm
