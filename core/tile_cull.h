#pragma once
// Per-tile pruning: a perturbation contributes only where Q_i > 0, so a tile whose rays never
// enter {Q_i >= 0} can drop it. The test projects the set's box onto the image: a ray through a
// pixel outside the projection of the box cannot meet the set, so along it Q_i < 0 everywhere and
// has no root: dropping the perturbation changes neither the breaks, nor any value, nor the bits.
#include "box.h"
#include "camera.h"

namespace fm {

// Pixels [x0, x1) × [y0, y1).
struct PixelRect {
  int x0, y0, x1, y1;
};

// False only when no ray through a pixel centre of `rect` can meet `box`. Conservative: a box
// reaching behind the camera, or an infinite one, may cover any tile.
template <class T>
FM_CPU_GPU inline bool BoxMayCoverPixels(const CameraView<T>& cam, const Box<T>& box,
                                         PixelRect rect) {
  if (box.Empty()) return false;
  T iLo, iHi, jLo, jHi;
  if (!ProjectBox(cam, box.lo, box.hi, iLo, iHi, jLo, jHi)) return true;
  // The projection of a box is inside the hull of its corners' projections; a margin of one
  // pixel absorbs rounding.
  return iHi >= T(rect.x0 - 1) && iLo <= T(rect.x1) && jHi >= T(rect.y0 - 1) && jLo <= T(rect.y1);
}

}  // namespace fm
