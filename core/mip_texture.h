#pragma once
// A filtered image texture: linear RGB texels and their MIP pyramid, sampled trilinearly with
// the level chosen from the pixel's footprint in texture space (as a trilinear MIP lookup does,
// conservatively: the footprint's larger extent sets the level, so minified texels blur rather
// than alias). Filtering happens on linear values, after decoding, in float (the texels' own
// precision), four channels at a time. Host code; built once per image, then sampled from any
// number of threads without allocating.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "fm_base.h"

namespace fm {

// What s or t beyond [0, 1) reads: the image repeated, or its edge texels.
enum class TextureWrap { Periodic, Clamp };

class MipTexture {
 public:
  // `rgb` holds width × height texels of 3 linear values each, row by row from t = 0 (the image's
  // top row) down. Each level above the first halves the one below (rounding up) by averaging
  // 2 × 2 texels, an odd last row or column averaged with itself, down to 1 × 1. An empty or
  // mis-sized image gives a texture that samples black.
  MipTexture(int width, int height, std::vector<float> rgb);

  int Width() const { return levels_.empty() ? 0 : levels_[0].width; }
  int Height() const { return levels_.empty() ? 0 : levels_[0].height; }
  int Levels() const { return int(levels_.size()); }
  // The texel (x, y) of `level`, in range.
  Vec3<double> Texel(int level, int x, int y) const;

  // The colour at (s, t), texel centres at ((x + ½)/width, (y + ½)/height), for a pixel whose
  // neighbours across and down lie at (s, t) + (dsdx, dtdx) and + (dsdy, dtdy). The footprint in
  // texels of the first level, ρ = max(|dsdx|, |dsdy|)·width and max(|dtdx|, |dtdy|)·height,
  // whichever is larger, picks the levels: bilinear on the first where ρ ≤ 1, else bilinear on
  // levels ⌊log2 ρ⌋ and the next, blended by the fraction (the last level alone beyond it). The
  // fraction is log2 ρ's to within 2e-7, from ρ's exponent and a series in its mantissa:
  // arithmetic alone, so the same bits on every platform. A non-finite footprint counts as none.
  // Black where s or t is not finite.
  // Inline, so that the pass's work at a pixel stays in one function.
  Vec3<double> Sample(double s, double t, double dsdx, double dtdx, double dsdy, double dtdy,
                      TextureWrap sWrap, TextureWrap tWrap) const;

 private:
  struct Level {
    // A level of width × height texels, not yet filled.
    static Level Sized(int width, int height) {
      return {width, height, std::vector<float>(4 * std::size_t(width) * std::size_t(height)),
              double(width), double(height)};
    }
    int width = 0, height = 0;
    std::vector<float> rgba;  // 4 per texel, row by row: r, g, b and 0
    // width and height as doubles, for Sample's arithmetic: converting them at every sample
    // costs more than the conversion's one instruction (it waits on the register it writes).
    double across = 0.0, down = 0.0;
  };

  std::vector<Level> levels_;
};

// What Sample is made of.
namespace mip_detail {

// The coordinate brought into [0, 1] the wrap's way, so that texel indices stay small whatever
// it is.
inline double Wrapped(double coordinate, TextureWrap wrap) {
  return wrap == TextureWrap::Periodic ? coordinate - FloorOf(coordinate)
                                       : Clamp(coordinate, 0.0, 1.0);
}

// The two texels a wrapped coordinate c falls between along an axis of `size` texels, and the
// weight of the second: x = c · size − ½ between texel centres.
struct Span {
  int first, second;
  double weight;
};

inline Span SpanOf(double c, int size, double sizeAsDouble, TextureWrap wrap) {
  const double x = c * sizeAsDouble - 0.5;  // in [−½, size − ½]: ⌊x⌋ is x truncated, less 1 below 0
  const int truncated = int(x);
  const int lower = double(truncated) > x ? truncated - 1 : truncated;
  int first = lower, second = first + 1;  // first ≥ −1, second ≤ size
  if (wrap == TextureWrap::Periodic) {
    if (first < 0) first += size;
    if (second >= size) second -= size;
  } else {
    first = std::max(first, 0);
    second = std::min(second, size - 1);
  }
  return {first, second, x - double(lower)};
}

// A texel's four channels, filtered together: four floats in one register (GCC's and Clang's
// vector extension), each lane rounded as its scalar expression would be.
typedef float Rgba __attribute__((vector_size(16)));

// a + w·(b − a), channel by channel.
inline Rgba Lerp(Rgba a, Rgba b, float w) { return a + Rgba{w, w, w, w} * (b - a); }

inline Rgba Load(const float* texel) {
  Rgba out;
  std::memcpy(&out, texel, sizeof out);
  return out;
}

// A finite x > 1 as 2^level · m with m in [1, 2), and log2 m from the series
// 2/ln 2 · (z + z³/3 + … + z¹¹/11), z = (m − 1)/(m + 1) < 1/3: short of log2 m by less than
// 2/ln 2 · z¹³/13 / (1 − z²) < 2e-7, so in [0, 1).
inline void Log2Parts(double x, int& level, double& fraction) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  level = int((bits >> 52) & 0x7ff) - 1023;
  const double m = std::bit_cast<double>((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull);
  const double z = (m - 1.0) / (m + 1.0), z2 = z * z;
  const double series =
      1.0 + z2 * (1.0 / 3 + z2 * (1.0 / 5 + z2 * (1.0 / 7 + z2 * (1.0 / 9 + z2 * (1.0 / 11)))));
  fraction = 2.0 / std::numbers::ln2 * z * series;
}

// Bilinear at (s, t), both already wrapped into [0, 1], on a level of width × height texels
// (4 channels each, row by row; `across` and `down` the same sizes as doubles).
inline Rgba Bilinear(int width, int height, double across, double down, const float* rgba, double s,
                     double t, TextureWrap sWrap, TextureWrap tWrap) {
  const Span x = SpanOf(s, width, across, sWrap), y = SpanOf(t, height, down, tWrap);
  const std::size_t row = 4 * std::size_t(width);
  const float* rows[2] = {rgba + std::size_t(y.first) * row, rgba + std::size_t(y.second) * row};
  const float weight = float(x.weight);
  const Rgba top = Lerp(Load(rows[0] + 4 * x.first), Load(rows[0] + 4 * x.second), weight);
  const Rgba bottom = Lerp(Load(rows[1] + 4 * x.first), Load(rows[1] + 4 * x.second), weight);
  return Lerp(top, bottom, float(y.weight));
}

}  // namespace mip_detail

inline Vec3<double> MipTexture::Sample(double s, double t, double dsdx, double dtdx, double dsdy,
                                       double dtdy, TextureWrap sWrap, TextureWrap tWrap) const {
  if (levels_.empty() || !IsFinite(s) || !IsFinite(t)) return Vec3<double>(0.0);
  // Bilinear reads s and t wrapped into [0, 1], the same on every level.
  const double sw = mip_detail::Wrapped(s, sWrap), tw = mip_detail::Wrapped(t, tWrap);
  const double rho = Max(Max(std::fabs(dsdx), std::fabs(dsdy)) * levels_[0].across,
                         Max(std::fabs(dtdx), std::fabs(dtdy)) * levels_[0].down);
  const int last = int(levels_.size()) - 1;
  auto bilinear = [&](int level) {
    const Level& l = levels_[std::size_t(level)];
    return mip_detail::Bilinear(l.width, l.height, l.across, l.down, l.rgba.data(), sw, tw, sWrap,
                                tWrap);
  };
  mip_detail::Rgba colour;
  if (!(rho > 1.0) || !IsFinite(rho)) {
    colour = bilinear(0);
  } else {
    int level;
    double fraction;
    mip_detail::Log2Parts(rho, level, fraction);
    if (level >= last) {
      colour = bilinear(last);
    } else {
      const mip_detail::Rgba fine = bilinear(level);
      const mip_detail::Rgba coarse = bilinear(level + 1);
      colour = mip_detail::Lerp(fine, coarse, float(fraction));
    }
  }
  return {colour[0], colour[1], colour[2]};
}

}  // namespace fm
