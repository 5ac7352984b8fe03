#include "tools/freemorph/tradeoff_plot.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "tools/freemorph/bitmap_font.h"
#include "tools/freemorph/setting_names.h"

namespace fm::cli {
namespace {

using Colour = std::array<std::uint8_t, 3>;

constexpr Colour kWhite = {255, 255, 255};
constexpr Colour kInk = {20, 20, 20};
constexpr Colour kGrid = {225, 225, 225};
constexpr Colour kFrontLine = {60, 60, 60};
constexpr Colour kLegendGrey = {120, 120, 120};
// One colour per method, as Method's order: exact, march, interval.
constexpr std::array<Colour, 3> kMethodColours = {{{31, 119, 180}, {255, 127, 14}, {44, 160, 44}}};

constexpr int kTextScale = 2;
constexpr int kLineHeight = kGlyphHeight * kTextScale;
constexpr int kPlotLeft = 100, kPlotRight = kTradeoffPlotWidth - 200;  // the legend beside it
constexpr int kPlotTop = 64, kPlotBottom = kTradeoffPlotHeight - 64;
constexpr int kPointRadius = 5;

void Put(Rgb8Image& image, int x, int y, Colour c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = image.Pixel(x, y);
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

void FillRect(Rgb8Image& image, int x0, int y0, int x1, int y1, Colour c) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) Put(image, x, y, c);
}

void StrokeRect(Rgb8Image& image, int x0, int y0, int x1, int y1, Colour c) {
  FillRect(image, x0, y0, x1, y0, c);
  FillRect(image, x0, y1, x1, y1, c);
  FillRect(image, x0, y0, x0, y1, c);
  FillRect(image, x1, y0, x1, y1, c);
}

// A line `width` pixels thick: a width x width square at each step of the longer axis.
void Line(Rgb8Image& image, double x0, double y0, double x1, double y1, int width, Colour c) {
  const int steps = std::max(1, int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
  for (int i = 0; i <= steps; ++i) {
    const double u = double(i) / steps;
    const int x = int(std::lround(x0 + u * (x1 - x0))) - width / 2;
    const int y = int(std::lround(y0 + u * (y1 - y0))) - width / 2;
    FillRect(image, x, y, x + width - 1, y + width - 1, c);
  }
}

// A disc of radius `outer` with a hole of radius `inner` (0: none).
void Disc(Rgb8Image& image, int cx, int cy, int outer, int inner, Colour c) {
  for (int dy = -outer; dy <= outer; ++dy)
    for (int dx = -outer; dx <= outer; ++dx) {
      const int r2 = dx * dx + dy * dy;
      if (r2 <= outer * outer && (inner == 0 || r2 > inner * inner))
        Put(image, cx + dx, cy + dy, c);
    }
}

void Marker(Rgb8Image& image, int x, int y, Precision precision, Colour c) {
  Disc(image, x, y, kPointRadius, precision == Precision::Float ? kPointRadius - 2 : 0, c);
}

std::string Upper(std::string text) {
  for (char& ch : text) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return text;
}

void Text(Rgb8Image& image, int x, int y, const std::string& text) {
  DrawText(image, x, y, Upper(text), kTextScale, kInk);
}

// Where a value falls on a log axis whose ends lo and hi (powers of ten) map to pixels a and b.
struct LogAxis {
  double lo = 1, hi = 10;
  int a = 0, b = 1;

  // [minValue, maxValue] widened to the next powers of ten or, with `fine`, to the next 1, 2 or
  // 5 times a power of ten.
  static LogAxis Around(double minValue, double maxValue, bool fine, int a, int b) {
    LogAxis axis;
    const std::vector<double> steps = fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1};
    const double lowDecade = std::pow(10.0, std::floor(std::log10(minValue)));
    for (double m : steps)
      if (m * lowDecade <= minValue) axis.lo = m * lowDecade;
    const double highDecade = std::pow(10.0, std::floor(std::log10(maxValue)));
    axis.hi = 10.0 * highDecade;
    for (auto m = steps.rbegin(); m != steps.rend(); ++m)
      if (*m * highDecade >= maxValue) axis.hi = *m * highDecade;
    if (!(axis.hi > axis.lo)) axis.hi = axis.lo * 10.0;
    axis.a = a;
    axis.b = b;
    return axis;
  }

  double Pixel(double v) const {
    const double u = (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return a + u * (b - a);
  }
};

}  // namespace

std::vector<double> LogTicks(double lo, double hi) {
  std::vector<double> ticks;
  const int first = int(std::floor(std::log10(lo))), last = int(std::ceil(std::log10(hi)));
  const bool fine = last - first <= 2;
  for (int e = first; e <= last; ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !fine) continue;
      const double v = m * std::pow(10.0, e);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
    }
  return ticks;
}

std::string TickLabel(double value, bool scientific) {
  char buf[32];
  if (!scientific || value >= 1.0) {
    std::snprintf(buf, sizeof buf, "%g", value);
  } else {
    const int exponent = int(std::floor(std::log10(value) + 1e-9));
    std::snprintf(buf, sizeof buf, "%gE%d", std::round(value / std::pow(10.0, exponent)), exponent);
  }
  return buf;
}

Rgb8Image DrawTradeoffPlot(const std::vector<TradeoffRow>& rows, const std::string& title) {
  Rgb8Image image(kTradeoffPlotWidth, kTradeoffPlotHeight);
  std::fill(image.rgb.begin(), image.rgb.end(), std::uint8_t(255));

  // A setting timed at 0 ms (a clock too coarse for a tiny frame) still needs a place.
  auto ms = [](const TradeoffRow& r) { return std::max(r.msPerFrame, 1e-3); };
  auto error = [](const TradeoffRow& r) { return std::max(r.error, kTradeoffErrorFloor); };
  double msLo = 1, msHi = 1, errLo = kTradeoffErrorFloor, errHi = kTradeoffErrorFloor;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    msLo = i == 0 ? ms(rows[i]) : std::min(msLo, ms(rows[i]));
    msHi = i == 0 ? ms(rows[i]) : std::max(msHi, ms(rows[i]));
    errLo = i == 0 ? error(rows[i]) : std::min(errLo, error(rows[i]));
    errHi = i == 0 ? error(rows[i]) : std::max(errHi, error(rows[i]));
  }
  const LogAxis x = LogAxis::Around(msLo, msHi, true, kPlotLeft, kPlotRight);
  const LogAxis y = LogAxis::Around(errLo, errHi, false, kPlotBottom, kPlotTop);

  for (double t : LogTicks(x.lo, x.hi)) {
    const int px = int(std::lround(x.Pixel(t)));
    FillRect(image, px, kPlotTop, px, kPlotBottom, kGrid);
    FillRect(image, px, kPlotBottom, px, kPlotBottom + 5, kInk);
    const std::string label = TickLabel(t, false);
    Text(image, px - TextWidth(label, kTextScale) / 2, kPlotBottom + 10, label);
  }
  for (double t : LogTicks(y.lo, y.hi)) {
    const int py = int(std::lround(y.Pixel(t)));
    FillRect(image, kPlotLeft, py, kPlotRight, py, kGrid);
    FillRect(image, kPlotLeft - 5, py, kPlotLeft, py, kInk);
    const std::string label = TickLabel(t, true);
    Text(image, kPlotLeft - 10 - TextWidth(label, kTextScale), py - kLineHeight / 2, label);
  }
  StrokeRect(image, kPlotLeft, kPlotTop, kPlotRight, kPlotBottom, kInk);

  std::vector<const TradeoffRow*> front;
  for (const TradeoffRow& r : rows)
    if (r.pareto) front.push_back(&r);
  std::sort(front.begin(), front.end(), [&](const TradeoffRow* a, const TradeoffRow* b) {
    return ms(*a) != ms(*b) ? ms(*a) < ms(*b) : error(*a) > error(*b);
  });
  for (std::size_t i = 1; i < front.size(); ++i)
    Line(image, x.Pixel(ms(*front[i - 1])), y.Pixel(error(*front[i - 1])), x.Pixel(ms(*front[i])),
         y.Pixel(error(*front[i])), 2, kFrontLine);
  for (const TradeoffRow& r : rows) {
    const int px = int(std::lround(x.Pixel(ms(r)))), py = int(std::lround(y.Pixel(error(r))));
    if (r.pareto) Disc(image, px, py, kPointRadius + 3, kPointRadius, kFrontLine);
    Marker(image, px, py, r.setting.precision, kMethodColours[std::size_t(r.setting.method)]);
  }

  // The legend, right of the plot, where no point can hide under it.
  const int entry = kLineHeight + 10;
  const int lx = kPlotRight + 12, ly = kPlotTop;
  StrokeRect(image, lx, ly, kTradeoffPlotWidth - 12, ly + 6 * entry + 8, kLegendGrey);
  const int mx = lx + 15, tx = lx + 30;
  int row = ly + 10;
  for (Method m : {Method::Exact, Method::March, Method::Interval}) {
    Marker(image, mx, row + kLineHeight / 2, Precision::Double, kMethodColours[std::size_t(m)]);
    Text(image, tx, row, MethodName(m));
    row += entry;
  }
  for (Precision p : {Precision::Double, Precision::Float}) {
    Marker(image, mx, row + kLineHeight / 2, p, kLegendGrey);
    Text(image, tx, row, PrecisionName(p));
    row += entry;
  }
  Line(image, mx - 12, row + kLineHeight / 2, mx + 12, row + kLineHeight / 2, 2, kFrontLine);
  Disc(image, mx, row + kLineHeight / 2, kPointRadius + 3, kPointRadius, kFrontLine);
  Text(image, tx, row, "Pareto front");

  Text(image, 16, 10, title);
  Text(image, 16, kPlotTop - kLineHeight - 12,
       "error = wrong-pixel share + mean depth error / mean hit depth (0 at " +
           TickLabel(kTradeoffErrorFloor, true) + ")");
  const std::string xLabel = "ms per frame (log scale)";
  Text(image, (kPlotLeft + kPlotRight - TextWidth(xLabel, kTextScale)) / 2,
       kPlotBottom + 14 + kLineHeight + 6, xLabel);
  return image;
}

}  // namespace fm::cli
