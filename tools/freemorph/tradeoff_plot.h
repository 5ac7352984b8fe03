#pragma once
// The picture of a tradeoff run: error against time per frame, both on log scales, a point per
// setting coloured by method (filled for double, a ring for float), the Pareto front's points
// ringed and joined by a line, the legend to the right of the plot.
#include <string>
#include <vector>

#include "tools/freemorph/tradeoff.h"
#include "tools/io/rgb8_image.h"

namespace fm::cli {

inline constexpr int kTradeoffPlotWidth = 960;
inline constexpr int kTradeoffPlotHeight = 600;
// Errors below this (the reference's own 0) are drawn at it, so the log scale can show them.
inline constexpr double kTradeoffErrorFloor = 1e-9;

// Tick positions of a log axis over [lo, hi]: the powers of ten, and 2 and 5 times them as well
// when the axis spans two decades or fewer.
std::vector<double> LogTicks(double lo, double hi);

// A tick's label: "0.5", "20", "1000"; `scientific` writes values below 1 as "1E-5", "2E-1".
std::string TickLabel(double value, bool scientific);

// The plot of `rows` under `title`, kTradeoffPlotWidth x kTradeoffPlotHeight.
Rgb8Image DrawTradeoffPlot(const std::vector<TradeoffRow>& rows, const std::string& title);

}  // namespace fm::cli
