#pragma once
// The buffers a render fills: linear RGBA always, depth, normal and object ids only when asked
// for (texture coordinates only where the scene has a textured object).
#include <cstdint>
#include <vector>

namespace fm {

struct FrameBuffers {
  int width = 0, height = 0;
  std::vector<float> rgba;    // 4 per pixel, linear, row 0 at the top
  std::vector<float> depth;   // 1 per pixel (Z); empty unless requested
  std::vector<float> normal;  // 3 per pixel (N.X, N.Y, N.Z); empty unless requested
  std::vector<float> uv;      // 2 per pixel (U, V) where a textured object was hit, else 0; empty
                              // unless requested and the scene has a textured object
  std::vector<int> object;    // 1 per pixel: PixelResult::object (the scene's index of the
                              // object hit, −1 for none); empty unless requested

  bool HasDepth() const { return !depth.empty(); }
  bool HasNormal() const { return !normal.empty(); }
  bool HasUv() const { return !uv.empty(); }
};

// The beauty as 8-bit sRGB, 3 per pixel, alpha dropped (the background is already in RGB).
std::vector<std::uint8_t> ToSrgb8(const FrameBuffers& frame);

}  // namespace fm
