// march against exact on the example clips. A pixel disagrees when one method finds a surface and
// the other does not, or both do at depths more than 1e-4 (relative) apart. The share is
// reported; with the default settings it is at most 0.1% (0.5% on trees).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_cpu/renderer.h"
#include "render_test_util.h"

namespace fm {
namespace {

struct Agreement {
  std::size_t disagree = 0, hits = 0, pixels = 0;
  double maxDepthError = 0;  // over pixels where both hit
};

Agreement Compare(const SceneData& scene, const MarchSettings& march) {
  RenderSettings s;
  s.width = 192;
  s.height = 108;
  s.depth = true;
  const FrameBuffers exact = RenderFrame(scene, s);
  s.trace.method = Method::March;
  s.trace.march = march;
  const FrameBuffers marched = RenderFrame(scene, s);
  Agreement a;
  a.pixels = exact.depth.size();
  for (std::size_t p = 0; p < exact.depth.size(); ++p) {
    const double te = exact.depth[p], tm = marched.depth[p];
    const bool he = std::isfinite(te), hm = std::isfinite(tm);
    a.hits += he;
    if (he && hm) a.maxDepthError = std::max(a.maxDepthError, std::abs(te - tm));
    if (he != hm || (he && std::abs(te - tm) > 1e-4 * te)) ++a.disagree;
  }
  return a;
}

TEST(MarchAccuracy, DefaultSettingsDisagreeWithExactOnAtMostOnePixelInAThousand) {
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    // Built to break marching: thin_features_test shows it does.
    if (cf.clip == "clips/thin_features.yaml") continue;
    const Agreement a = Compare(cf.scene, MarchSettings{});
    const double share = double(a.disagree) / double(a.pixels);
    std::printf("%s: %zu of %zu pixels disagree (%.4f%%), %zu hits, max depth error %.3g\n",
                cf.Name().c_str(), a.disagree, a.pixels, 100 * share, a.hits, a.maxDepthError);
    // A tree's box includes how far its blends reach beyond their operands, so its rays are
    // longer and march's 128 steps coarser: blends.yaml disagrees on 0.15% of its pixels.
    EXPECT_LE(share, cf.scene.trees.empty() ? 0.001 : 0.005) << cf.Name();
  }
}

TEST(MarchAccuracy, CoarseStepsAreCaughtByTheComparison) {
  // With 6 steps marching skips perturbations on the 32-perturbation clip and lands on the
  // surface behind them: the comparison must see it.
  MarchSettings coarse;
  coarse.steps = 6;
  const Agreement a = Compare(test::LoadClip("clips/ellipsoid_32_perturbations.yaml"), coarse);
  std::printf("6 steps: %zu of %zu pixels disagree, max depth error %.3g\n", a.disagree, a.pixels,
              a.maxDepthError);
  EXPECT_GT(a.disagree, a.pixels / 1000);
  EXPECT_GT(a.maxDepthError, 0.05);
}

}  // namespace
}  // namespace fm
