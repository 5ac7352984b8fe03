#include "core/mip_texture.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <utility>

namespace fm {

MipTexture::MipTexture(int width, int height, std::vector<float> rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != 3 * std::size_t(width) * std::size_t(height))
    return;
  Level first{width, height, std::vector<float>(4 * std::size_t(width) * std::size_t(height))};
  for (std::size_t k = 0; k < rgb.size() / 3; ++k)
    for (int c = 0; c < 3; ++c) first.rgba[4 * k + std::size_t(c)] = rgb[3 * k + std::size_t(c)];
  levels_.push_back(std::move(first));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& below = levels_.back();
    Level up;
    up.width = (below.width + 1) / 2;
    up.height = (below.height + 1) / 2;
    up.rgba.resize(4 * std::size_t(up.width) * std::size_t(up.height));
    for (int y = 0; y < up.height; ++y)
      for (int x = 0; x < up.width; ++x) {
        const int x0 = 2 * x, x1 = std::min(2 * x + 1, below.width - 1);
        const int y0 = 2 * y, y1 = std::min(2 * y + 1, below.height - 1);
        for (int c = 0; c < 3; ++c) {
          auto at = [&](int tx, int ty) {
            return double(below.rgba[(std::size_t(ty) * std::size_t(below.width) + tx) * 4 + c]);
          };
          up.rgba[(std::size_t(y) * std::size_t(up.width) + x) * 4 + c] =
              float(0.25 * ((at(x0, y0) + at(x1, y0)) + (at(x0, y1) + at(x1, y1))));
        }
      }
    levels_.push_back(std::move(up));
  }
}

Vec3<double> MipTexture::Texel(int level, int x, int y) const {
  const Level& l = levels_[std::size_t(level)];
  const float* v = &l.rgba[(std::size_t(y) * std::size_t(l.width) + std::size_t(x)) * 4];
  return {v[0], v[1], v[2]};
}

namespace {

// The coordinate brought into [0, 1] the wrap's way, so that texel indices stay small whatever
// it is.
double Wrapped(double coordinate, TextureWrap wrap) {
  return wrap == TextureWrap::Periodic ? coordinate - FloorOf(coordinate)
                                       : Clamp(coordinate, 0.0, 1.0);
}

// The two texels a wrapped coordinate c falls between along an axis of `size` texels, and the
// weight of the second: x = c · size − ½ between texel centres.
struct Span {
  int first, second;
  double weight;
};

inline Span SpanOf(double c, int size, TextureWrap wrap) {
  const double x = c * size - 0.5;  // in [−½, size − ½]: ⌊x⌋ is x truncated, less 1 below 0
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
void Log2Parts(double x, int& level, double& fraction) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  level = int((bits >> 52) & 0x7ff) - 1023;
  const double m = std::bit_cast<double>((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull);
  const double z = (m - 1.0) / (m + 1.0), z2 = z * z;
  const double series =
      1.0 + z2 * (1.0 / 3 + z2 * (1.0 / 5 + z2 * (1.0 / 7 + z2 * (1.0 / 9 + z2 * (1.0 / 11)))));
  fraction = 2.0 / std::numbers::ln2 * z * series;
}

// Bilinear at (s, t), both already wrapped into [0, 1], on a level of width × height texels
// (4 channels each, row by row).
inline Rgba Bilinear(int width, int height, const float* rgba, double s, double t,
                     TextureWrap sWrap, TextureWrap tWrap) {
  const Span x = SpanOf(s, width, sWrap), y = SpanOf(t, height, tWrap);
  const std::size_t row = 4 * std::size_t(width);
  const float* rows[2] = {rgba + std::size_t(y.first) * row, rgba + std::size_t(y.second) * row};
  const float across = float(x.weight);
  const Rgba top = Lerp(Load(rows[0] + 4 * x.first), Load(rows[0] + 4 * x.second), across);
  const Rgba bottom = Lerp(Load(rows[1] + 4 * x.first), Load(rows[1] + 4 * x.second), across);
  return Lerp(top, bottom, float(y.weight));
}

}  // namespace

Vec3<double> MipTexture::Sample(double s, double t, double dsdx, double dtdx, double dsdy,
                                double dtdy, TextureWrap sWrap, TextureWrap tWrap) const {
  if (levels_.empty() || !IsFinite(s) || !IsFinite(t)) return Vec3<double>(0.0);
  // Bilinear reads s and t wrapped into [0, 1], the same on every level.
  const double sw = Wrapped(s, sWrap), tw = Wrapped(t, tWrap);
  const double rho = Max(Max(std::fabs(dsdx), std::fabs(dsdy)) * levels_[0].width,
                         Max(std::fabs(dtdx), std::fabs(dtdy)) * levels_[0].height);
  const int last = int(levels_.size()) - 1;
  auto bilinear = [&](int level) {
    const Level& l = levels_[std::size_t(level)];
    return Bilinear(l.width, l.height, l.rgba.data(), sw, tw, sWrap, tWrap);
  };
  Rgba colour;
  if (!(rho > 1.0) || !IsFinite(rho)) {
    colour = bilinear(0);
  } else {
    int level;
    double fraction;
    Log2Parts(rho, level, fraction);
    if (level >= last) {
      colour = bilinear(last);
    } else {
      const Rgba fine = bilinear(level);
      const Rgba coarse = bilinear(level + 1);
      colour = Lerp(fine, coarse, float(fraction));
    }
  }
  return {colour[0], colour[1], colour[2]};
}

}  // namespace fm
