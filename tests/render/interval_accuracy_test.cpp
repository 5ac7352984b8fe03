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
    // The span inside a clip's boxes is under twice the depth, and the reported midpoint is
    // within half the tolerance of the segment that holds the crossing: 1e-5 of the depth.
    EXPECT_LE(maxError, 1e-5) << cf.Name();
    EXPECT_LE(extra, exact.depth.size() / 1000) << cf.Name();
  }
}

}  // namespace
}  // namespace fm
