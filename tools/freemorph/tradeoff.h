#pragma once
// `freemorph tradeoff`: the sweep of methods and settings, how a render is compared with the
// reference, the Pareto front, and the tables of the results. The command that renders and
// times is tradeoff_command.cpp; the plot is tradeoff_plot.h.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "render_cpu/renderer.h"

namespace fm::cli {

struct TradeoffSetting {
  Method method = Method::Exact;
  Precision precision = Precision::Double;
  MarchSettings march;        // March only
  IntervalSettings interval;  // Interval only

  // Same method and precision, and the same settings of that method: the others do not count.
  bool operator==(const TradeoffSetting& other) const;
};

inline constexpr std::array<int, 6> kTradeoffSteps = {16, 32, 64, 128, 256, 512};
inline constexpr std::array<int, 2> kTradeoffBisections = {8, 24};
inline constexpr std::array<double, 5> kTradeoffTolerances = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
// A scene with trees is not piecewise polynomial along a ray, so exact is no reference for it.
inline constexpr double kTreeReferenceTolerance = 1e-8;

// Double exact, or double interval at kTreeReferenceTolerance when the scene has trees.
TradeoffSetting TradeoffReference(bool hasTrees);

// Every setting the command runs, the reference among them: exact, interval at each tolerance,
// march at each step and bisection count, each in double and then float.
std::vector<TradeoffSetting> TradeoffSweep(bool hasTrees);

// How far a render is from the reference, pixel by pixel. A pixel is hit where its depth is
// finite.
struct FrameAccuracy {
  double wrongPixelShare = 0;  // pixels hit in one render and missed in the other, of all pixels
  double depthErrMax = 0;      // max |depth − reference depth| over the pixels both hit
  double depthErrP99 = 0;      // its 99th percentile, NearestRankPercentile
  double depthErrMean = 0;     // its mean: the few large errors p99 passes over still count
  double normalErrMaxDeg = 0;  // the largest angle between the two normals, both hit
  std::size_t bothHit = 0;     // pixels hit in both
};

// Throws ValueError when the sizes differ or either frame lacks its depth or normal buffer.
FrameAccuracy CompareWithReference(const FrameBuffers& frame, const FrameBuffers& reference);

// The smallest value with at least `percent` % of the values at or below it: the value of
// 1-based rank ceil(percent / 100 · n) in ascending order. 0 for no values.
double NearestRankPercentile(std::vector<double> values, double percent);

// The angle between two vectors in degrees, from atan2(|a × b|, a · b): accurate for the tiny
// angles where acos of the dot product loses every digit. 0 when either is zero.
double AngleDegrees(const double* a, const double* b);

// The mean depth over the pixels hit; 1 when none is, so that it can always divide.
double MeanHitDepth(const FrameBuffers& frame);

// The one number the plot and the Pareto front rank accuracy by: the wrong-pixel share plus the
// mean depth error as a fraction of the reference's mean hit depth. The mean, not the 99th
// percentile: a march that steps over a thin feature on fewer than 1% of the pixels lands on a
// farther surface there, an error the percentile would not see.
double CombinedError(const FrameAccuracy& accuracy, double referenceMeanDepth);

// The middle of the values (the mean of the two middle ones for an even count); 0 for none.
double Median(std::vector<double> values);

struct TradeoffPoint {
  double msPerFrame = 0;
  double error = 0;
};

// For each point, whether it is on the Pareto front: no other point is as fast and as accurate
// and strictly better in one of the two.
std::vector<bool> ParetoFront(const std::vector<TradeoffPoint>& points);

struct TradeoffRow {
  TradeoffSetting setting;
  double msPerFrame = 0;
  FrameAccuracy accuracy;
  double error = 0;  // CombinedError
  bool pareto = false;
};

// One header line, then a line per row: method, precision, steps, bisections, tolerance,
// ms_per_frame, wrong_pixel_share, depth_err_max, depth_err_p99, depth_err_mean,
// normal_err_max_deg, error, pareto (1 or 0). Steps and bisections are empty except for march,
// tolerance except for interval.
std::string TradeoffCsv(const std::vector<TradeoffRow>& rows);

// `caption` (markdown), then a table of the same columns with the Pareto front's rows marked.
std::string TradeoffMarkdown(const std::vector<TradeoffRow>& rows, const std::string& caption);

// `x` in a printf format of one double ("%.3g"), as the tables write numbers.
std::string FormatNumber(const char* format, double x);

// "march float 64 steps 8 bisections", "interval double tolerance 1e-05", "exact double".
std::string SettingText(const TradeoffSetting& setting);

}  // namespace fm::cli
