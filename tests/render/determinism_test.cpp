// The same scene gives the same bits whatever the thread count or tile size.
#include <gtest/gtest.h>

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
  for (const char* clip : {"clips/ellipsoid_8_perturbations.yaml", "clips/three_objects.yaml"}) {
    const SceneData scene = test::LoadClip(clip);
    for (Method method : {Method::Exact, Method::March}) {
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

TEST(Determinism, PerTilePruningChangesNoBits) {
  // Dropping a perturbation from a tile whose rays never meet its support removes only terms
  // that are exactly zero and roots that do not exist: the frame must be the same to the bit.
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    for (Method method : {Method::Exact, Method::March}) {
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
        ExpectSameBits(whole, RenderFrame(cf.scene, s), cf.Name());
      }
    }
  }
}

}  // namespace
}  // namespace fm
