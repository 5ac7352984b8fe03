#include "tools/freemorph/bitmap_font.h"

namespace fm::cli {
namespace {

// One row per line, top to bottom, bit 4 the leftmost pixel.
constexpr std::uint8_t kDigits[10][kGlyphHeight] = {
    {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110},  // 0
    {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110},  // 1
    {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111},  // 2
    {0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110},  // 3
    {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010},  // 4
    {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110},  // 5
    {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110},  // 6
    {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000},  // 7
    {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110},  // 8
    {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100},  // 9
};
constexpr std::uint8_t kMinus[kGlyphHeight] = {0, 0, 0, 0b11111, 0, 0, 0};

}  // namespace

std::uint8_t GlyphRow(char c, int row) {
  if (row < 0 || row >= kGlyphHeight) return 0;
  if (c >= '0' && c <= '9') return kDigits[c - '0'][row];
  if (c == '-') return kMinus[row];
  return 0;
}

int TextWidth(const std::string& text, int scale) {
  if (text.empty()) return 0;
  return (int(text.size()) * (kGlyphWidth + 1) - 1) * scale;
}

void DrawText(Rgb8Image& image, int x, int y, const std::string& text, int scale,
              std::array<std::uint8_t, 3> colour) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int left = x + int(i) * (kGlyphWidth + 1) * scale;
    for (int row = 0; row < kGlyphHeight; ++row) {
      const std::uint8_t bits = GlyphRow(text[i], row);
      for (int col = 0; col < kGlyphWidth; ++col) {
        if (!(bits & (0x10 >> col))) continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx) {
            const int px = left + col * scale + dx, py = y + row * scale + dy;
            if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
            std::uint8_t* p = image.Pixel(px, py);
            p[0] = colour[0];
            p[1] = colour[1];
            p[2] = colour[2];
          }
      }
    }
  }
}

}  // namespace fm::cli
