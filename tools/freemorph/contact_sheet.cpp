#include "tools/freemorph/contact_sheet.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "tools/freemorph/bitmap_font.h"

namespace fm::cli {

int SheetLayout::Width() const { return columns * thumbWidth + (columns + 1) * kSheetGap; }
int SheetLayout::Height() const {
  return rows * (thumbHeight + labelHeight) + (rows + 1) * kSheetGap;
}

SheetLayout LayoutSheet(int count, int columns, int thumbWidth, int thumbHeight) {
  if (count < 1 || columns < 1 || thumbWidth < 1 || thumbHeight < 1)
    throw ValueError("a contact sheet needs a thumbnail, a column and a size");
  SheetLayout l;
  l.count = count;
  l.columns = std::min(columns, count);
  l.rows = (count + l.columns - 1) / l.columns;
  l.thumbWidth = thumbWidth;
  l.thumbHeight = thumbHeight;
  l.labelScale = std::max(1, thumbWidth / 120);
  l.labelHeight = (kGlyphHeight + 2) * l.labelScale;
  return l;
}

Rgb8Image BlankSheet(const SheetLayout& layout) {
  Rgb8Image sheet(layout.Width(), layout.Height());
  for (std::size_t p = 0; p < sheet.rgb.size(); p += 3)
    std::copy(kSheetBackground.begin(), kSheetBackground.end(), sheet.rgb.begin() + p);
  return sheet;
}

void PlaceThumbnail(Rgb8Image& sheet, const SheetLayout& layout, int index, const Rgb8Image& thumb,
                    int frame) {
  if (thumb.width != layout.thumbWidth || thumb.height != layout.thumbHeight)
    throw ValueError("thumbnail of " + std::to_string(thumb.width) + "x" +
                     std::to_string(thumb.height) + " for cells of " +
                     std::to_string(layout.thumbWidth) + "x" + std::to_string(layout.thumbHeight));
  const int col = index % layout.columns, row = index / layout.columns;
  const int left = kSheetGap + col * (layout.thumbWidth + kSheetGap);
  const int top = kSheetGap + row * (layout.thumbHeight + layout.labelHeight + kSheetGap);
  for (int y = 0; y < thumb.height; ++y)
    std::memcpy(sheet.Pixel(left, top + y), thumb.Pixel(0, y), std::size_t(thumb.width) * 3);
  // Clip the label to its cell, so a long number never spills into the next one.
  const std::string label = std::to_string(frame);
  Rgb8Image strip(layout.thumbWidth, layout.labelHeight);
  for (std::size_t p = 0; p < strip.rgb.size(); p += 3)
    std::copy(kSheetBackground.begin(), kSheetBackground.end(), strip.rgb.begin() + p);
  DrawText(strip, layout.labelScale, layout.labelScale, label, layout.labelScale, kSheetLabel);
  for (int y = 0; y < strip.height; ++y)
    std::memcpy(sheet.Pixel(left, top + layout.thumbHeight + y), strip.Pixel(0, y),
                std::size_t(strip.width) * 3);
}

}  // namespace fm::cli
