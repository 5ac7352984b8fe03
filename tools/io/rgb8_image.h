#pragma once
// An 8-bit RGB picture as a viewer sees it: the bytes a PNG frame holds and framemd5 hashes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fm {

struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 per pixel, rows top to bottom, no padding

  Rgb8Image() = default;
  Rgb8Image(int w, int h) : width(w), height(h), rgb(std::size_t(w) * std::size_t(h) * 3) {}

  std::uint8_t* Pixel(int x, int y) { return &rgb[(std::size_t(y) * std::size_t(width) + x) * 3]; }
  const std::uint8_t* Pixel(int x, int y) const {
    return &rgb[(std::size_t(y) * std::size_t(width) + x) * 3];
  }
};

}  // namespace fm
