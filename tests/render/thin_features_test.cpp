// The scene built to break marching (clips/thin_features.yaml): a shell 0.0024 thick and a droplet
// 0.015 across, both far thinner than march's steps. exact and interval find them on every
// pixel; march steps over most of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_cpu/renderer.h"
#include "render_test_util.h"

namespace fm {
namespace {

FrameBuffers Depth(const SceneData& scene, Method method) {
  RenderSettings s;
  s.trace.method = method;
  s.width = 160;
  s.height = 90;
  s.depth = true;
  return RenderFrame(scene, s);
}

TEST(ThinFeatures, MarchStepsOverWhatExactAndIntervalFind) {
  const SceneData scene = test::LoadClip("clips/thin_features.yaml");
  const FrameBuffers exact = Depth(scene, Method::Exact);
  const FrameBuffers interval = Depth(scene, Method::Interval);
  const FrameBuffers march = Depth(scene, Method::March);
  std::size_t hits = 0, intervalHits = 0, marchHits = 0;
  for (std::size_t p = 0; p < exact.depth.size(); ++p) {
    if (!std::isfinite(exact.depth[p])) continue;
    ++hits;
    intervalHits += std::isfinite(interval.depth[p]);
    // A march hit on the back of the shell, after stepping over the front, is a miss too.
    marchHits += std::abs(march.depth[p] - exact.depth[p]) <= 1e-3 * exact.depth[p];
  }
  std::printf("%zu pixels hit by exact, %zu by interval, %zu by march at the right depth\n", hits,
              intervalHits, marchHits);
  // The unit sphere 4 away, 2·4·tan 19° = 2.75 units of the 90-pixel height, is a disc about 65
  // pixels across: some 3400 of the 14400 pixels.
  EXPECT_GT(hits, 3000u);
  EXPECT_EQ(intervalHits, hits);
  EXPECT_LT(marchHits, hits / 2);
}

}  // namespace
}  // namespace fm
