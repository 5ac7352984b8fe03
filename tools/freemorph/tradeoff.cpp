#include "tools/freemorph/tradeoff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.h"
#include "tools/freemorph/setting_names.h"

namespace fm::cli {
namespace {

constexpr std::array<Precision, 2> kPrecisions = {Precision::Double, Precision::Float};

// The cells both tables share, in the CSV's column order, the pareto column left out.
std::vector<std::string> Cells(const TradeoffRow& row, const char* timeFormat,
                               const char* errorFormat) {
  const TradeoffSetting& s = row.setting;
  const bool march = s.method == Method::March, interval = s.method == Method::Interval;
  const FrameAccuracy& a = row.accuracy;
  return {MethodName(s.method),
          PrecisionName(s.precision),
          march ? std::to_string(s.march.steps) : "",
          march ? std::to_string(s.march.bisections) : "",
          interval ? FormatNumber("%g", s.interval.tolerance) : "",
          FormatNumber(timeFormat, row.msPerFrame),
          FormatNumber(errorFormat, a.wrongPixelShare),
          FormatNumber(errorFormat, a.depthErrMax),
          FormatNumber(errorFormat, a.depthErrP99),
          FormatNumber(errorFormat, a.depthErrMean),
          FormatNumber(errorFormat, a.normalErrMaxDeg),
          FormatNumber(errorFormat, row.error)};
}

const std::array<const char*, 13> kColumns = {"method",
                                              "precision",
                                              "steps",
                                              "bisections",
                                              "tolerance",
                                              "ms_per_frame",
                                              "wrong_pixel_share",
                                              "depth_err_max",
                                              "depth_err_p99",
                                              "depth_err_mean",
                                              "normal_err_max_deg",
                                              "error",
                                              "pareto"};

}  // namespace

std::string FormatNumber(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

bool TradeoffSetting::operator==(const TradeoffSetting& other) const {
  if (method != other.method || precision != other.precision) return false;
  if (method == Method::March)
    return march.steps == other.march.steps && march.bisections == other.march.bisections;
  if (method == Method::Interval) return interval.tolerance == other.interval.tolerance;
  return true;
}

TradeoffSetting TradeoffReference(bool hasTrees) {
  TradeoffSetting s;
  if (hasTrees) {
    s.method = Method::Interval;
    s.interval.tolerance = kTreeReferenceTolerance;
  }
  return s;
}

std::vector<TradeoffSetting> TradeoffSweep(bool hasTrees) {
  std::vector<TradeoffSetting> sweep;
  auto add = [&](TradeoffSetting s) {
    for (Precision p : kPrecisions) {
      s.precision = p;
      sweep.push_back(s);
    }
  };
  add({});
  if (hasTrees) add(TradeoffReference(true));
  for (double tolerance : kTradeoffTolerances) {
    TradeoffSetting s;
    s.method = Method::Interval;
    s.interval.tolerance = tolerance;
    add(s);
  }
  for (int steps : kTradeoffSteps)
    for (int bisections : kTradeoffBisections) {
      TradeoffSetting s;
      s.method = Method::March;
      s.march = {steps, bisections};
      add(s);
    }
  return sweep;
}

FrameAccuracy CompareWithReference(const FrameBuffers& frame, const FrameBuffers& reference) {
  if (frame.width != reference.width || frame.height != reference.height)
    throw ValueError("a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                     " frame against a " + std::to_string(reference.width) + "x" +
                     std::to_string(reference.height) + " reference");
  const std::size_t pixels = std::size_t(frame.width) * std::size_t(frame.height);
  for (const FrameBuffers* f : {&frame, &reference})
    if (f->depth.size() != pixels || f->normal.size() != 3 * pixels)
      throw ValueError("comparing frames needs their depth and normal buffers");
  FrameAccuracy a;
  std::size_t wrong = 0;
  std::vector<double> depthErrors;
  for (std::size_t i = 0; i < pixels; ++i) {
    const bool hit = std::isfinite(frame.depth[i]), refHit = std::isfinite(reference.depth[i]);
    if (hit != refHit) ++wrong;
    if (!hit || !refHit) continue;
    const double err = std::abs(double(frame.depth[i]) - double(reference.depth[i]));
    depthErrors.push_back(err);
    a.depthErrMax = std::max(a.depthErrMax, err);
    const double n[3] = {frame.normal[3 * i], frame.normal[3 * i + 1], frame.normal[3 * i + 2]};
    const double r[3] = {reference.normal[3 * i], reference.normal[3 * i + 1],
                         reference.normal[3 * i + 2]};
    a.normalErrMaxDeg = std::max(a.normalErrMaxDeg, AngleDegrees(n, r));
  }
  a.bothHit = depthErrors.size();
  a.wrongPixelShare = pixels == 0 ? 0.0 : double(wrong) / double(pixels);
  double sum = 0.0;
  for (double e : depthErrors) sum += e;
  a.depthErrMean = depthErrors.empty() ? 0.0 : sum / double(depthErrors.size());
  a.depthErrP99 = NearestRankPercentile(std::move(depthErrors), 99.0);
  return a;
}

double NearestRankPercentile(std::vector<double> values, double percent) {
  if (values.empty()) return 0.0;
  const double n = double(values.size());
  const std::size_t rank = std::size_t(std::clamp(std::ceil(percent / 100.0 * n), 1.0, n));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(rank - 1), values.end());
  return values[rank - 1];
}

double AngleDegrees(const double* a, const double* b) {
  const double cx = a[1] * b[2] - a[2] * b[1];
  const double cy = a[2] * b[0] - a[0] * b[2];
  const double cz = a[0] * b[1] - a[1] * b[0];
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double cross = std::hypot(cx, cy, cz);
  if (cross == 0.0 && dot == 0.0) return 0.0;
  return std::atan2(cross, dot) * (180.0 / std::numbers::pi);
}

double MeanHitDepth(const FrameBuffers& frame) {
  double sum = 0.0;
  std::size_t hits = 0;
  for (float d : frame.depth)
    if (std::isfinite(d)) {
      sum += d;
      ++hits;
    }
  return hits == 0 || sum <= 0.0 ? 1.0 : sum / double(hits);
}

double CombinedError(const FrameAccuracy& accuracy, double referenceMeanDepth) {
  return accuracy.wrongPixelShare + accuracy.depthErrMean / referenceMeanDepth;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<bool> ParetoFront(const std::vector<TradeoffPoint>& points) {
  std::vector<bool> front(points.size(), true);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const TradeoffPoint& q : points) {
      const TradeoffPoint& p = points[i];
      const bool asGood = q.msPerFrame <= p.msPerFrame && q.error <= p.error;
      const bool better = q.msPerFrame < p.msPerFrame || q.error < p.error;
      if (asGood && better) {
        front[i] = false;
        break;
      }
    }
  return front;
}

std::string TradeoffCsv(const std::vector<TradeoffRow>& rows) {
  std::string csv;
  for (const char* c : kColumns) {
    csv += csv.empty() ? "" : ",";
    csv += c;
  }
  csv += '\n';
  for (const TradeoffRow& row : rows) {
    for (const std::string& cell : Cells(row, "%.4f", "%.6g")) {
      csv += cell;
      csv += ',';
    }
    csv += row.pareto ? "1\n" : "0\n";
  }
  return csv;
}

std::string TradeoffMarkdown(const std::vector<TradeoffRow>& rows, const std::string& caption) {
  std::string md = caption + "\n\n|";
  std::string rule = "|";
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    md += std::string(" ") + kColumns[i] + " |";
    rule += i < 5 ? "---|" : "---:|";  // text and settings left, measurements right
  }
  md += "\n" + rule + "\n";
  for (const TradeoffRow& row : rows) {
    md += "|";
    for (const std::string& cell : Cells(row, "%.2f", "%.3g")) md += " " + cell + " |";
    md += row.pareto ? " **yes** |\n" : " |\n";
  }
  return md;
}

std::string SettingText(const TradeoffSetting& s) {
  // Appended piecewise: "literal" + string trips GCC 12's -Wrestrict.
  std::string text = MethodName(s.method);
  text += ' ';
  text += PrecisionName(s.precision);
  if (s.method == Method::March) {
    text += ' ';
    text += std::to_string(s.march.steps);
    text += " steps ";
    text += std::to_string(s.march.bisections);
    text += " bisections";
  }
  if (s.method == Method::Interval) {
    text += " tolerance ";
    text += FormatNumber("%g", s.interval.tolerance);
  }
  return text;
}

}  // namespace fm::cli
