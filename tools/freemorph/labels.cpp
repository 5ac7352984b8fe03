#include "tools/freemorph/labels.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/camera.h"
#include "tools/freemorph/bitmap_font.h"

namespace fm::cli {
namespace {

// Light grey in linear RGB, readable on the dark backgrounds of the example clips.
constexpr float kLabelLinear = 0.8f;

void DrawLabel(const CameraView<double>& cam, const Box<double>& box, const std::string& name,
               FrameBuffers& frame) {
  if (box.Empty() || name.empty()) return;
  double iLo, iHi, jLo, jHi;
  if (!ProjectBox(cam, box.lo, box.hi, iLo, iHi, jLo, jHi)) return;
  std::string text = name;
  for (char& c : text) c = char(std::toupper(static_cast<unsigned char>(c)));
  const int scale = std::max(1, frame.height / 360);
  const int width = TextWidth(text, scale), height = kGlyphHeight * scale;
  // The text goes through an 8-bit mask, the font's own target, then onto the float beauty.
  Rgb8Image mask(width, height);
  DrawText(mask, 0, 0, text, scale, {255, 255, 255});
  const int x0 = int(std::lround(0.5 * (iLo + iHi))) - width / 2;
  const int y0 = std::min(int(std::lround(jHi)) + 2 * scale, frame.height - height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int px = x0 + x, py = y0 + y;
      if (px < 0 || py < 0 || px >= frame.width || py >= frame.height) continue;
      if (mask.rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3] == 0) continue;
      float* rgba = &frame.rgba[(std::size_t(py) * std::size_t(frame.width) + std::size_t(px)) * 4];
      rgba[0] = rgba[1] = rgba[2] = kLabelLinear;
      rgba[3] = 1.0f;
    }
  }
}

}  // namespace

void DrawObjectLabels(const SceneData& sceneIn, FrameBuffers& frame) {
  CameraView<double> cam = sceneIn.camera;
  cam.width = frame.width;
  cam.height = frame.height;
  for (const FreeFormData& o : sceneIn.objects) DrawLabel(cam, o.bounds, o.name, frame);
  for (const MorphData& m : sceneIn.morphs) {
    const Box<double> box{glm::min(m.from.bounds.lo, m.to.bounds.lo),
                          glm::max(m.from.bounds.hi, m.to.bounds.hi)};
    DrawLabel(cam, box, m.name, frame);
  }
  for (const TreeData& t : sceneIn.trees) DrawLabel(cam, t.bounds, t.name, frame);
}

}  // namespace fm::cli
