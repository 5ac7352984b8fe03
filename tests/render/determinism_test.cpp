// The same scene gives the same bits whatever the thread count or tile size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "render_cpu/renderer.h"
#include "render_test_util.h"

namespace fm {
namespace {

void ExpectSameBits(const FrameBuffers& a, const FrameBuffers& b, const std::string& what) {
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(0, std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float))) << what;
  EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float))) << what;
  EXPECT_EQ(0, std::memcmp(a.normal.data(), b.normal.data(), a.normal.size() * sizeof(float)))
      << what;
}

TEST(Determinism, SameBitsForAnyThreadCountAndTileSize) {
  for (const char* clip : {"clips/ellipsoid_8_perturbations.yaml", "clips/three_objects.yaml",
                           "clips/blends.yaml"}) {
    const SceneData scene = test::LoadClip(clip);
    for (Method method : {Method::Exact, Method::March, Method::Interval}) {
      for (Precision precision : {Precision::Double, Precision::Float}) {
        RenderSettings base;
        base.trace.method = method;
        base.precision = precision;
        base.width = 97;  // odd sizes leave partial tiles
        base.height = 61;
        base.depth = base.normal = true;
        base.threads = 1;
        base.tileSize = 61;
        const FrameBuffers reference = RenderFrame(scene, base);
        for (int threads : {2, 3, 8}) {
          for (int tile : {1, 7, 16, 200}) {
            RenderSettings s = base;
            s.threads = threads;
            s.tileSize = tile;
            ExpectSameBits(reference, RenderFrame(scene, s),
                           std::string(clip) + " threads " + std::to_string(threads) + " tile " +
                               std::to_string(tile));
          }
        }
      }
    }
  }
}

// Depths of two renders agree within `tolerance` (relative to the depth) and hit the same pixels.
void ExpectSameHits(const FrameBuffers& a, const FrameBuffers& b, double tolerance,
                    const std::string& what) {
  ASSERT_EQ(a.depth.size(), b.depth.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    const float da = a.depth[i], db = b.depth[i];
    if (std::isinf(da) != std::isinf(db)) {
      ++differ;
      continue;
    }
    if (!std::isinf(da)) EXPECT_NEAR(da, db, tolerance * da) << what << " pixel " << i;
  }
  // A pixel whose ray grazes a surface closer than the tolerance may go either way.
  EXPECT_LE(differ, 2) << what;
}

TEST(Determinism, PerCellPruningChangesNoBits) {
  // Pruning removes only terms that are exactly zero along the cell's rays, roots that do not
  // exist there, operator sides that are not taken and objects that are not met: exact and march
  // frames must be the same to the bit. Trees are traced by interval bisection under both exact
  // and interval, on bounds that pruning tightens: their hits may move within the tolerance.
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    for (Method method : {Method::Exact, Method::March, Method::Interval}) {
      for (Precision precision : {Precision::Double, Precision::Float}) {
        RenderSettings s;
        s.trace.method = method;
        s.precision = precision;
        s.width = 160;
        s.height = 90;
        s.tileSize = 8;
        s.depth = s.normal = true;
        s.prune = false;
        const FrameBuffers whole = RenderFrame(cf.scene, s);
        s.prune = true;
        const FrameBuffers pruned = RenderFrame(cf.scene, s);
        const bool bisected = method == Method::Interval || (method == Method::Exact &&
                                                             !cf.scene.trees.empty());
        const std::string what = cf.Name() + (precision == Precision::Float ? " float" : " double");
        if (bisected) {
          ExpectSameHits(whole, pruned, precision == Precision::Float ? 1e-4 : 1e-5, what);
        } else {
          ExpectSameBits(whole, pruned, what);
        }
      }
    }
  }
}

}  // namespace
}  // namespace fm
