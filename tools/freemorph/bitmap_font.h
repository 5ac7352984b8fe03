#pragma once
// A built-in 5x7 pixel font of the digits, capital letters and a little punctuation, enough to
// label frames and plots without a font file.
#include <array>
#include <cstdint>
#include <string>

#include "tools/io/rgb8_image.h"

namespace fm::cli {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

// Row `row` (0 at the top) of the glyph of `c` as 5 bits, the leftmost pixel in bit 4. A
// character the font lacks is blank.
std::uint8_t GlyphRow(char c, int row);

// Width in pixels of `text` drawn at `scale`: glyphs one blank column apart.
int TextWidth(const std::string& text, int scale);

// Draws `text` with its top-left corner at (x, y), each font pixel a scale x scale block of
// `colour`; what falls outside the image is left out.
void DrawText(Rgb8Image& image, int x, int y, const std::string& text, int scale,
              std::array<std::uint8_t, 3> colour);

}  // namespace fm::cli
