#pragma once
// A contact sheet: thumbnails in rows, left to right, each with its frame number in a strip
// below it, on a dark background.
//
//   gap | thumb | gap | thumb | gap          width  = columns * thumbWidth + (columns + 1) * gap
//       | label |     | label |              height = rows * (thumbHeight + labelHeight)
//   gap                                               + (rows + 1) * gap
#include <array>
#include <cstdint>

#include "tools/io/rgb8_image.h"

namespace fm::cli {

inline constexpr int kSheetGap = 4;
inline constexpr std::array<std::uint8_t, 3> kSheetBackground = {32, 32, 32};
inline constexpr std::array<std::uint8_t, 3> kSheetLabel = {230, 230, 230};

struct SheetLayout {
  int count = 0, columns = 1, rows = 1;
  int thumbWidth = 0, thumbHeight = 0;
  int labelScale = 1;   // font pixels are labelScale x labelScale: max(1, thumbWidth / 120)
  int labelHeight = 9;  // 9 * labelScale: the 7-pixel glyphs and a pixel above and below

  int Width() const;
  int Height() const;
};

// The layout of `count` thumbnails in `columns` columns (fewer when count is smaller).
SheetLayout LayoutSheet(int count, int columns, int thumbWidth, int thumbHeight);

// An empty sheet in the background colour.
Rgb8Image BlankSheet(const SheetLayout& layout);

// Copies `thumb` (thumbWidth x thumbHeight) into cell `index` and writes `frame` under it.
void PlaceThumbnail(Rgb8Image& sheet, const SheetLayout& layout, int index, const Rgb8Image& thumb,
                    int frame);

}  // namespace fm::cli
