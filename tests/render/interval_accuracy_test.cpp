// interval against exact on the example clips: interval never misses a surface exact finds, and
// its depth is within its tolerance of exact's. The reference for trees, which exact traces by
// bisection too, is the tighter tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_cpu/renderer.h"
#include "render_test_util.h"

namespace fm {
namespace {

// The largest ratio of a ray's span inside an object's box to the depth of its hit: at most the
// box's diagonal over the camera's distance to the box.
double SpanOverDepth(const SceneData& scene) {
  double worst = 0;
  auto include = [&](const Box<double>& b) {
    const Vec3<double> c = scene.camera.position;
    const Vec3<double> nearest = glm::clamp(c, b.lo, b.hi);
    worst = std::max(worst, glm::length(b.hi - b.lo) / glm::length(nearest - c));
  };
  for (const FreeFormData& o : scene.objects) include(o.bounds);
  for (const MorphData& m : scene.morphs) {
    include(m.from.bounds);
    include(m.to.bounds);
  }
  for (const TreeData& t : scene.trees) include(t.bounds);
  return worst;
}

TEST(IntervalAccuracy, NeverMissesAnExactHitAndStaysWithinItsTolerance) {
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    RenderSettings s;
    s.width = 192;
    s.height = 108;
    s.depth = true;
    const FrameBuffers exact = RenderFrame(cf.scene, s);
    s.trace.method = Method::Interval;
    s.trace.interval.tolerance = 1e-5;
    const FrameBuffers interval = RenderFrame(cf.scene, s);
    std::size_t hits = 0, extra = 0;
    double maxError = 0;
    for (std::size_t p = 0; p < exact.depth.size(); ++p) {
      const double te = exact.depth[p], ti = interval.depth[p];
      if (!std::isfinite(te)) {
        extra += std::isfinite(ti);  // a near miss within the tolerance may count as a hit
        continue;
      }
      ++hits;
      ASSERT_TRUE(std::isfinite(ti)) << cf.Name() << " pixel " << p;
      maxError = std::max(maxError, std::abs(te - ti) / te);
    }
    std::printf("%s: %zu hits, %zu extra, max relative depth error %.3g\n", cf.Name().c_str(),
                hits, extra, maxError);
    // The reported midpoint is within half the tolerance times the span of the crossing, plus
    // the float depth buffer's rounding. A blend combines its operands' bounds without their
    // correlation, so on a tree the first segment that may hold a crossing can lie a few segments
    // before it (METHODS.md, `interval`).
    const double looseness = cf.scene.trees.empty() ? 1 : 4;
    EXPECT_LE(maxError, looseness * 0.5e-5 * SpanOverDepth(cf.scene) + 1e-6) << cf.Name();
    EXPECT_LE(extra, exact.depth.size() / 1000) << cf.Name();
  }
}

}  // namespace
}  // namespace fm
