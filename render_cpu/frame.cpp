#include "render_cpu/frame.h"

#include "core/color.h"

namespace fm {

std::vector<std::uint8_t> ToSrgb8(const FrameBuffers& frame) {
  const std::size_t pixels = std::size_t(frame.width) * std::size_t(frame.height);
  std::vector<std::uint8_t> rgb(pixels * 3);
  for (std::size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c) rgb[p * 3 + c] = LinearToSrgb8(frame.rgba[p * 4 + c]);
  return rgb;
}

}  // namespace fm
