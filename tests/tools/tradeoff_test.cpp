// The parts of `freemorph tradeoff` that need no render: the accuracy metrics, the Pareto front,
// the sweep, the tables and the plot's axes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/freemorph/bitmap_font.h"
#include "tools/freemorph/tradeoff.h"
#include "tools/freemorph/tradeoff_plot.h"

namespace fm::cli {
namespace {

constexpr float kMiss = std::numeric_limits<float>::infinity();

// A width x 1 frame with the given depths and normals (3 per pixel).
FrameBuffers Frame(const std::vector<float>& depth, const std::vector<float>& normal) {
  FrameBuffers f;
  f.width = int(depth.size());
  f.height = 1;
  f.rgba.assign(depth.size() * 4, 0.0f);
  f.depth = depth;
  f.normal = normal;
  return f;
}

TEST(TradeoffMetrics, HandComputedFourPixels) {
  const float h = float(std::numbers::sqrt2 / 2);
  // Pixel 0: both hit, 0.5 apart, normals 45 degrees apart. Pixel 1: both hit, equal. Pixel 2:
  // only the frame hits. Pixel 3: only the reference hits.
  const FrameBuffers reference = Frame({1, 2, kMiss, 4}, {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1});
  const FrameBuffers frame = Frame({1.5f, 2, 3, kMiss}, {0, h, h, 1, 0, 0, 0, 0, 1, 0, 0, 0});
  const FrameAccuracy a = CompareWithReference(frame, reference);
  EXPECT_EQ(a.wrongPixelShare, 0.5);  // 2 of 4
  EXPECT_EQ(a.bothHit, 2u);
  EXPECT_EQ(a.depthErrMax, 0.5);
  EXPECT_EQ(a.depthErrP99, 0.5);  // rank ceil(0.99 * 2) = 2 of {0, 0.5}
  EXPECT_EQ(a.depthErrMean, 0.25);
  EXPECT_NEAR(a.normalErrMaxDeg, 45.0, 1e-5);
}

TEST(TradeoffMetrics, AFrameAgainstItselfHasNoError) {
  const FrameBuffers f = Frame({3, kMiss, 0.25f}, {0, 1, 0, 0, 0, 0, 0.6f, 0.8f, 0});
  const FrameAccuracy a = CompareWithReference(f, f);
  EXPECT_EQ(a.wrongPixelShare, 0.0);
  EXPECT_EQ(a.depthErrMax, 0.0);
  EXPECT_EQ(a.depthErrP99, 0.0);
  EXPECT_EQ(a.depthErrMean, 0.0);
  EXPECT_EQ(a.normalErrMaxDeg, 0.0);
  EXPECT_EQ(a.bothHit, 2u);
}

TEST(TradeoffMetrics, NothingHitInBothHasNoDepthError) {
  const FrameAccuracy a = CompareWithReference(Frame({kMiss, 1}, {0, 0, 0, 0, 0, 1}),
                                               Frame({2, kMiss}, {0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(a.wrongPixelShare, 1.0);
  EXPECT_EQ(a.bothHit, 0u);
  EXPECT_EQ(a.depthErrMax, 0.0);
  EXPECT_EQ(a.depthErrP99, 0.0);
}

TEST(TradeoffMetrics, RefusesMismatchedOrMissingBuffers) {
  const FrameBuffers two = Frame({1, 1}, {0, 0, 1, 0, 0, 1});
  const FrameBuffers three = Frame({1, 1, 1}, {0, 0, 1, 0, 0, 1, 0, 0, 1});
  EXPECT_THROW(CompareWithReference(two, three), ValueError);
  FrameBuffers noNormal = two;
  noNormal.normal.clear();
  EXPECT_THROW(CompareWithReference(noNormal, two), ValueError);
  EXPECT_THROW(CompareWithReference(two, noNormal), ValueError);
}

TEST(TradeoffMetrics, NearestRankPercentile) {
  std::vector<double> hundred, twoHundred;
  for (int i = 100; i >= 1; --i) hundred.push_back(i);  // any order
  for (int i = 1; i <= 200; ++i) twoHundred.push_back(i);
  EXPECT_EQ(NearestRankPercentile(hundred, 99), 99.0);
  EXPECT_EQ(NearestRankPercentile(twoHundred, 99), 198.0);
  EXPECT_EQ(NearestRankPercentile({4, 1, 3, 2}, 50), 2.0);  // rank ceil(2) = 2
  EXPECT_EQ(NearestRankPercentile({4, 1, 3, 2}, 51), 3.0);  // rank ceil(2.04) = 3
  EXPECT_EQ(NearestRankPercentile({7}, 99), 7.0);
  EXPECT_EQ(NearestRankPercentile({7, 9}, 0), 7.0);  // rank 1 at least
  EXPECT_EQ(NearestRankPercentile({}, 99), 0.0);
}

TEST(TradeoffMetrics, AngleDegreesIsAccurateForTinyAngles) {
  const double x[3] = {1, 0, 0}, y[3] = {0, 3, 0}, minusX[3] = {-2, 0, 0}, zero[3] = {0, 0, 0};
  EXPECT_DOUBLE_EQ(AngleDegrees(x, y), 90.0);  // lengths do not matter
  EXPECT_DOUBLE_EQ(AngleDegrees(x, minusX), 180.0);
  EXPECT_EQ(AngleDegrees(x, x), 0.0);
  EXPECT_EQ(AngleDegrees(x, zero), 0.0);
  // 1e-8 rad: acos(cos θ) would round to 0 here.
  const double theta = 1e-8;
  const double tilted[3] = {std::cos(theta), std::sin(theta), 0};
  EXPECT_NEAR(AngleDegrees(x, tilted), theta * 180 / std::numbers::pi, 1e-20);
}

TEST(TradeoffMetrics, MeanDepthCombinedErrorAndMedian) {
  EXPECT_EQ(MeanHitDepth(Frame({2, kMiss, 4}, {0, 0, 1, 0, 0, 0, 0, 0, 1})), 3.0);
  EXPECT_EQ(MeanHitDepth(Frame({kMiss}, {0, 0, 0})), 1.0);
  FrameAccuracy a;
  a.wrongPixelShare = 0.01;
  a.depthErrMean = 0.5;
  a.depthErrP99 = 50;   // not part of it
  a.depthErrMax = 100;  // nor this
  EXPECT_DOUBLE_EQ(CombinedError(a, 4.0), 0.01 + 0.125);
  EXPECT_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(Median({}), 0.0);
}

TEST(TradeoffPareto, HandMadePoints) {
  const std::vector<TradeoffPoint> points = {
      {1.0, 0.5},  // A: front
      {2.0, 0.1},  // B: front
      {3.0, 0.1},  // C: B is faster and as accurate
      {0.5, 1.0},  // D: the fastest
      {4.0, 0.0},  // E: the most accurate
      {2.0, 0.3},  // F: B is as fast and more accurate
      {1.0, 0.5},  // G: the same as A, which is not better: both stay
      {5.0, 0.2},  // H: beaten by B and E
  };
  EXPECT_EQ(ParetoFront(points),
            (std::vector<bool>{true, true, false, true, true, false, true, false}));
  EXPECT_EQ(ParetoFront({}), std::vector<bool>{});
  EXPECT_EQ(ParetoFront({{3, 3}}), std::vector<bool>{true});
}

TEST(TradeoffSweep, EverySettingOnceReferenceFirst) {
  const std::vector<TradeoffSetting> sweep = TradeoffSweep(false);
  // exact, 5 tolerances, 6 x 2 march settings, each in two precisions.
  EXPECT_EQ(sweep.size(), (1u + 5u + 12u) * 2u);
  EXPECT_EQ(sweep.front(), TradeoffReference(false));
  EXPECT_EQ(sweep.front().method, Method::Exact);
  EXPECT_EQ(sweep.front().precision, Precision::Double);
  for (std::size_t i = 0; i < sweep.size(); ++i)
    for (std::size_t j = i + 1; j < sweep.size(); ++j) EXPECT_FALSE(sweep[i] == sweep[j]) << i;
  const std::vector<TradeoffSetting> trees = TradeoffSweep(true);
  EXPECT_EQ(trees.size(), sweep.size() + 2u);
  const TradeoffSetting ref = TradeoffReference(true);
  EXPECT_EQ(ref.method, Method::Interval);
  EXPECT_EQ(ref.precision, Precision::Double);
  EXPECT_EQ(ref.interval.tolerance, 1e-8);
  EXPECT_EQ(std::count(trees.begin(), trees.end(), ref), 1);
}

TEST(TradeoffSweep, EqualityLooksOnlyAtTheMethodsOwnSettings) {
  TradeoffSetting a, b;
  b.march.steps = 7;
  b.interval.tolerance = 0.5;
  EXPECT_TRUE(a == b);  // exact ignores both
  a.method = b.method = Method::March;
  EXPECT_FALSE(a == b);
  a.march.steps = 7;
  EXPECT_TRUE(a == b);
  b.precision = Precision::Float;
  EXPECT_FALSE(a == b);
}

TEST(TradeoffTables, CsvAndMarkdownRows) {
  TradeoffRow march;
  march.setting.method = Method::March;
  march.setting.precision = Precision::Float;
  march.setting.march = {64, 8};
  march.msPerFrame = 12.34567;
  march.accuracy = {0.25, 0.5, 0.125, 0.0625, 3.5, 10};
  march.error = 0.28125;
  march.pareto = true;
  TradeoffRow interval;
  interval.setting.method = Method::Interval;
  interval.setting.interval.tolerance = 1e-5;
  interval.msPerFrame = 2;
  EXPECT_EQ(TradeoffCsv({march, interval}),
            "method,precision,steps,bisections,tolerance,ms_per_frame,wrong_pixel_share,"
            "depth_err_max,depth_err_p99,depth_err_mean,normal_err_max_deg,error,pareto\n"
            "march,float,64,8,,12.3457,0.25,0.5,0.125,0.0625,3.5,0.28125,1\n"
            "interval,double,,,1e-05,2.0000,0,0,0,0,0,0,0\n");
  const std::string md = TradeoffMarkdown({march, interval}, "Caption.");
  EXPECT_EQ(md.rfind("Caption.\n\n| method | precision |", 0), 0u) << md;
  EXPECT_NE(md.find("| march | float | 64 | 8 |  | 12.35 | 0.25 | 0.5 | 0.125 | 0.0625 | 3.5 | "
                    "0.281 | **yes** |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| interval | double |  |  | 1e-05 | 2.00 | 0 | 0 | 0 | 0 | 0 | 0 | |\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(SettingText(march.setting), "march float 64 steps 8 bisections");
  EXPECT_EQ(SettingText(interval.setting), "interval double tolerance 1e-05");
  EXPECT_EQ(SettingText(TradeoffSetting{}), "exact double");
}

TEST(TradeoffPlot, LogTicksAndLabels) {
  EXPECT_EQ(LogTicks(1, 100), (std::vector<double>{1, 2, 5, 10, 20, 50, 100}));
  EXPECT_EQ(LogTicks(2, 20), (std::vector<double>{2, 5, 10, 20}));
  const std::vector<double> decades = LogTicks(1e-9, 1e-3);  // more than two decades
  ASSERT_EQ(decades.size(), 7u);
  EXPECT_DOUBLE_EQ(decades.front(), 1e-9);
  EXPECT_DOUBLE_EQ(decades.back(), 1e-3);
  EXPECT_EQ(TickLabel(0.5, false), "0.5");
  EXPECT_EQ(TickLabel(1000, false), "1000");
  EXPECT_EQ(TickLabel(1e-9, true), "1E-9");
  EXPECT_EQ(TickLabel(2e-5, true), "2E-5");
  EXPECT_EQ(TickLabel(1, true), "1");
}

int CountColour(const Rgb8Image& image, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  int n = 0;
  for (std::size_t p = 0; p < image.rgb.size(); p += 3)
    n += image.rgb[p] == r && image.rgb[p + 1] == g && image.rgb[p + 2] == b;
  return n;
}

TEST(TradeoffPlot, PointsInTheirMethodsColours) {
  TradeoffRow exact, march;
  exact.msPerFrame = 10;
  exact.pareto = true;
  march.setting.method = Method::March;
  march.msPerFrame = 3;
  march.error = 1e-3;
  march.pareto = true;
  const Rgb8Image plot = DrawTradeoffPlot({exact, march}, "test");
  EXPECT_EQ(plot.width, kTradeoffPlotWidth);
  EXPECT_EQ(plot.height, kTradeoffPlotHeight);
  // Each filled marker is a disc of radius 5 (81 pixels); the legend has one of each method too.
  EXPECT_EQ(CountColour(plot, 31, 119, 180), 2 * 81);  // exact
  EXPECT_EQ(CountColour(plot, 255, 127, 14), 2 * 81);  // march
  EXPECT_EQ(CountColour(plot, 44, 160, 44), 81);       // interval: the legend only
}

TEST(BitmapFont, CapitalsAndPunctuation) {
  EXPECT_EQ(GlyphRow('A', 0), 0b01110);
  EXPECT_EQ(GlyphRow('E', 3), 0b11110);
  EXPECT_EQ(GlyphRow('.', 6), 0b01100);
  EXPECT_EQ(GlyphRow('/', 3), 0b00100);
  EXPECT_EQ(GlyphRow('a', 0), 0);  // no small letters: callers write capitals
  for (char c = 'A'; c <= 'Z'; ++c) {
    int lit = 0;
    for (int row = 0; row < kGlyphHeight; ++row) lit += GlyphRow(c, row) != 0;
    EXPECT_GE(lit, 5) << c;
  }
}

}  // namespace
}  // namespace fm::cli
