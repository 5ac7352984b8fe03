#include "core/mip_texture.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace fm {

MipTexture::MipTexture(int width, int height, std::vector<float> rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != 3 * std::size_t(width) * std::size_t(height))
    return;
  Level first = Level::Sized(width, height);
  for (std::size_t k = 0; k < rgb.size() / 3; ++k)
    for (int c = 0; c < 3; ++c) first.rgba[4 * k + std::size_t(c)] = rgb[3 * k + std::size_t(c)];
  levels_.push_back(std::move(first));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& below = levels_.back();
    Level up = Level::Sized((below.width + 1) / 2, (below.height + 1) / 2);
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

}  // namespace fm
