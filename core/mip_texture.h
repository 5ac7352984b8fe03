#pragma once
// A filtered image texture: linear RGB texels and their MIP pyramid, sampled trilinearly with
// the level chosen from the pixel's footprint in texture space (as a trilinear MIP lookup does,
// conservatively: the footprint's larger extent sets the level, so minified texels blur rather
// than alias). Filtering happens on linear values, after decoding, in float (the texels' own
// precision), four channels at a time. Host code; built once per image, then sampled from any
// number of threads without allocating.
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
  Vec3<double> Sample(double s, double t, double dsdx, double dtdx, double dsdy, double dtdy,
                      TextureWrap sWrap, TextureWrap tWrap) const;

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<float> rgba;  // 4 per texel, row by row: r, g, b and 0
  };

  std::vector<Level> levels_;
};

}  // namespace fm
