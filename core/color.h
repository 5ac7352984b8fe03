#pragma once
#include <cstdint>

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

}  // namespace fm
