#pragma once
// A clip's time: frames per second as a rational, and an inclusive range of frame numbers.
#include <cstdint>

namespace fm {

// Frames per second as a rational: 24, 30000/1001.
struct FrameRate {
  std::int64_t num = 24;
  std::int64_t den = 1;

  double FramesPerSecond() const { return double(num) / double(den); }
};

// Inclusive frame numbers.
struct FrameRange {
  int first = 0;
  int last = 0;

  int Count() const { return last - first + 1; }
};

}  // namespace fm
