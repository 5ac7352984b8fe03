#include "core/mip_texture.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace fm {

MipTexture::MipTexture(int width, int height, std::vector<float> rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != 3 * std::size_t(width) * std::size_t(height))
    return;
  levels_.push_back({width, height, std::move(rgb)});
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& below = levels_.back();
    Level up;
    up.width = (below.width + 1) / 2;
    up.height = (below.height + 1) / 2;
    up.rgb.resize(3 * std::size_t(up.width) * std::size_t(up.height));
    for (int y = 0; y < up.height; ++y)
      for (int x = 0; x < up.width; ++x) {
        const int x0 = 2 * x, x1 = std::min(2 * x + 1, below.width - 1);
        const int y0 = 2 * y, y1 = std::min(2 * y + 1, below.height - 1);
        for (int c = 0; c < 3; ++c) {
          auto at = [&](int tx, int ty) {
            return double(below.rgb[(std::size_t(ty) * std::size_t(below.width) + tx) * 3 + c]);
          };
          up.rgb[(std::size_t(y) * std::size_t(up.width) + x) * 3 + c] =
              float(0.25 * ((at(x0, y0) + at(x1, y0)) + (at(x0, y1) + at(x1, y1))));
        }
      }
    levels_.push_back(std::move(up));
  }
}

Vec3<double> MipTexture::Texel(int level, int x, int y) const {
  const Level& l = levels_[std::size_t(level)];
  const float* v = &l.rgb[(std::size_t(y) * std::size_t(l.width) + std::size_t(x)) * 3];
  return {v[0], v[1], v[2]};
}

namespace {

// The coordinate brought into [0, 1] the wrap's way, so that texel indices stay small whatever
// it is.
double Wrapped(double coordinate, TextureWrap wrap) {
  return wrap == TextureWrap::Periodic ? coordinate - std::floor(coordinate)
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

}  // namespace

inline Vec3<double> MipTexture::Bilinear(const Level& level, double s, double t, TextureWrap sWrap,
                                         TextureWrap tWrap) const {
  const Span x = SpanOf(s, level.width, sWrap), y = SpanOf(t, level.height, tWrap);
  const float* rows[2] = {&level.rgb[std::size_t(y.first) * std::size_t(level.width) * 3],
                          &level.rgb[std::size_t(y.second) * std::size_t(level.width) * 3]};
  auto at = [&](int tx, int row) {
    const float* v = rows[row] + std::size_t(tx) * 3;
    return Vec3<double>(v[0], v[1], v[2]);
  };
  const Vec3<double> top = at(x.first, 0) + x.weight * (at(x.second, 0) - at(x.first, 0));
  const Vec3<double> bottom = at(x.first, 1) + x.weight * (at(x.second, 1) - at(x.first, 1));
  return top + y.weight * (bottom - top);
}

Vec3<double> MipTexture::Sample(double s, double t, double dsdx, double dtdx, double dsdy,
                                double dtdy, TextureWrap sWrap, TextureWrap tWrap) const {
  if (levels_.empty() || !IsFinite(s) || !IsFinite(t)) return Vec3<double>(0.0);
  // Bilinear reads s and t wrapped into [0, 1], the same on every level.
  const double sw = Wrapped(s, sWrap), tw = Wrapped(t, tWrap);
  const double rho = Max(Max(std::fabs(dsdx), std::fabs(dsdy)) * levels_[0].width,
                         Max(std::fabs(dtdx), std::fabs(dtdy)) * levels_[0].height);
  if (!(rho > 1.0) || !IsFinite(rho)) return Bilinear(levels_[0], sw, tw, sWrap, tWrap);
  const double lambda = std::log2(rho);
  const double lower = std::floor(lambda);
  const int last = int(levels_.size()) - 1;
  if (lower >= double(last)) return Bilinear(levels_[std::size_t(last)], sw, tw, sWrap, tWrap);
  const int level = int(lower);
  const Vec3<double> fine = Bilinear(levels_[std::size_t(level)], sw, tw, sWrap, tWrap);
  const Vec3<double> coarse = Bilinear(levels_[std::size_t(level) + 1], sw, tw, sWrap, tWrap);
  return fine + (lambda - lower) * (coarse - fine);
}

}  // namespace fm
