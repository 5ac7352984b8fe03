#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "fm_base.h"

namespace fm {

// IEC 61966-2-1 transfer function, linear [0, 1] to encoded [0, 1].
template <class T> FM_CPU_GPU inline T LinearToSrgb(T x) {
  x = Clamp(x, T(0), T(1));
  return x <= T(0.0031308) ? T(12.92) * x : T(1.055) * Pow(x, T(1) / T(2.4)) - T(0.055);
}

// Its inverse, encoded [0, 1] to linear [0, 1]: how 8-bit image textures are decoded.
template <class T> FM_CPU_GPU inline T SrgbToLinear(T x) {
  x = Clamp(x, T(0), T(1));
  return x <= T(0.04045) ? x / T(12.92) : Pow((x + T(0.055)) / T(1.055), T(2.4));
}

template <class T> FM_CPU_GPU inline std::uint8_t LinearToSrgb8(T x) {
  return std::uint8_t(LinearToSrgb(x) * T(255) + T(0.5));
}

// A transfer function on [0, 1] tabulated at kSegments + 1 evenly spaced points and interpolated
// linearly between them: the per-pixel decode of filtered texture values, at a few nanoseconds
// instead of a pow. For SrgbToLinear the error is below 2e-7 (a few units in the last place of a
// float output; color_test measures it). Values beyond [0, 1] are clamped to it. Host code.
class TransferTable {
 public:
  static constexpr int kSegments = 4096;

  template <class F> explicit TransferTable(const F& f) : table_(kSegments + 1) {
    for (int k = 0; k <= kSegments; ++k) table_[std::size_t(k)] = f(double(k) / kSegments);
  }

  double operator()(double x) const {
    const double t = Clamp(x, 0.0, 1.0) * kSegments;  // NaN stays NaN: Clamp keeps it
    if (!(t >= 0.0)) return table_[0];
    const int k = std::min(int(t), kSegments - 1);
    const double f = t - double(k);
    return table_[std::size_t(k)] + f * (table_[std::size_t(k) + 1] - table_[std::size_t(k)]);
  }

 private:
  std::vector<double> table_;
};

}  // namespace fm
