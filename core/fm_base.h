#pragma once
// The one place that spells the CUDA execution-space qualifiers: code marked FM_CPU_GPU is
// compiled for the host by the C++ compiler and for the device by nvcc.
#if defined(__CUDACC__)
#define FM_CPU_GPU __host__ __device__
#else
#define FM_CPU_GPU
#endif

#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace fm {

template <class T> using Vec2 = glm::vec<2, T, glm::defaultp>;
template <class T> using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using Mat3 = glm::mat<3, 3, T, glm::defaultp>;

template <class T> FM_CPU_GPU inline T Sqrt(T x) { return std::sqrt(x); }
template <class T> FM_CPU_GPU inline T Abs(T x) { return std::fabs(x); }
template <class T> FM_CPU_GPU inline T Min(T a, T b) { return b < a ? b : a; }
template <class T> FM_CPU_GPU inline T Max(T a, T b) { return a < b ? b : a; }
template <class T> FM_CPU_GPU inline T Clamp(T x, T lo, T hi) { return Min(Max(x, lo), hi); }
template <class T> FM_CPU_GPU inline T Pow(T x, T y) { return std::pow(x, y); }
template <class T> FM_CPU_GPU inline T Infinity() { return std::numeric_limits<T>::infinity(); }
template <class T> FM_CPU_GPU inline T Epsilon() { return std::numeric_limits<T>::epsilon(); }
template <class T> FM_CPU_GPU inline bool IsFinite(T x) { return std::isfinite(x); }

// ⌊x⌋, ⌈x⌉ and x rounded half away from zero, as std::floor, std::ceil and std::round give them
// (but for the sign of a zero), from x truncated: a few operations where the processor has no
// rounding instruction (the x86-64 baseline), against the library's bit tests. From 2^52 on a
// double is whole and is returned as it is, as are infinities and NaN.
FM_CPU_GPU inline double FloorOf(double x) {
  if (!(Abs(x) < 0x1p52)) return x;
  const double t = double(static_cast<long long>(x));
  return t > x ? t - 1.0 : t;
}
FM_CPU_GPU inline double CeilOf(double x) {
  if (!(Abs(x) < 0x1p52)) return x;
  const double t = double(static_cast<long long>(x));
  return t < x ? t + 1.0 : t;
}
FM_CPU_GPU inline double RoundOf(double x) {
  if (!(Abs(x) < 0x1p52)) return x;
  const double t = double(static_cast<long long>(x)), rest = x - t;  // exact
  return rest >= 0.5 ? t + 1.0 : rest <= -0.5 ? t - 1.0 : t;
}

template <class T> FM_CPU_GPU inline void Swap(T& a, T& b) {
  T t = a;
  a = b;
  b = t;
}

}  // namespace fm
