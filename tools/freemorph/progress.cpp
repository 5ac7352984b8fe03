#include "tools/freemorph/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fm::cli {
namespace {

constexpr int kBarWidth = 24;

// "4.10 frames/s  ETA 0:56"
std::string RateAndEta(int done, int total, double seconds) {
  char buf[64];
  if (done < 1 || seconds <= 0.0) return "-- frames/s  ETA ?";
  const double rate = done / seconds;
  std::snprintf(buf, sizeof buf, "%.2f frames/s", rate);
  return std::string(buf) + "  ETA " + FormatDuration((total - done) / rate);
}

}  // namespace

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e9) return "?";
  const long long s = std::llround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  return buf;
}

std::string ProgressBarText(int done, int total, double seconds) {
  const int filled =
      total > 0 ? std::clamp(int((long long)kBarWidth * done / total), 0, kBarWidth) : kBarWidth;
  std::string bar = "[";  // appended piecewise: "literal" + string trips GCC 12's -Wrestrict
  bar.append(std::size_t(filled), '#');
  bar.append(std::size_t(kBarWidth - filled), '-');
  bar += "] frame ";
  bar += std::to_string(done);
  bar += '/';
  bar += std::to_string(total);
  bar += "  ";
  bar += RateAndEta(done, total, seconds);
  return bar;
}

std::string ProgressLineText(int done, int total, int frame, double seconds) {
  return "frame " + std::to_string(done) + "/" + std::to_string(total) + " (#" +
         std::to_string(frame) + ")  " + RateAndEta(done, total, seconds);
}

FrameProgress::FrameProgress(std::ostream& err, ProgressStyle style, int total)
    : err_(err), style_(style), total_(total), start_(std::chrono::steady_clock::now()) {
  if (style_ == ProgressStyle::Bar) err_ << "\r" << ProgressBarText(0, total_, 0.0) << std::flush;
}

FrameProgress::~FrameProgress() {
  if (style_ == ProgressStyle::Bar) err_ << "\r\x1b[2K" << std::flush;
}

void FrameProgress::Done(int frame) {
  ++done_;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (style_ == ProgressStyle::Bar)
    err_ << "\r\x1b[2K" << ProgressBarText(done_, total_, seconds) << std::flush;
  else if (style_ == ProgressStyle::Lines)
    err_ << ProgressLineText(done_, total_, frame, seconds) << "\n" << std::flush;
}

}  // namespace fm::cli
