#include "tools/freemorph/labels.h"

#include <gtest/gtest.h>

#include <bitset>

#include "core/camera.h"
#include "core/shapes.h"
#include "tools/freemorph/bitmap_font.h"

namespace fm::cli {
namespace {

TEST(Labels, NameIsDrawnCentredUnderTheObjectsBox) {
  SceneData scene;
  scene.width = 200;
  scene.height = 100;
  scene.camera = MakeCamera({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, true, 40, 4.0, 200, 100);
  FreeFormData ff;
  ff.name = "ab";
  ff.base = SphereQuadric({0, 0, 0}, 1.0);
  ff.bounds = {Vec3<double>(-1), Vec3<double>(1)};
  scene.objects.push_back(ff);
  FrameBuffers frame;
  frame.width = 200;
  frame.height = 100;
  frame.rgba.assign(200 * 100 * 4, 0.0f);
  frame.depth.assign(200 * 100, 7.0f);
  DrawObjectLabels(scene, frame);

  // Orthographic, 4 units over 100 pixels: the box spans columns 74.5–124.5 and rows up to
  // 74.5; "AB" at scale 1 is 11 pixels wide, so it starts at column 100 − 5 = 95, row 75 + 2.
  int lit = 0, expected = 0;
  for (char c : std::string("AB"))
    for (int row = 0; row < kGlyphHeight; ++row)
      expected += int(std::bitset<8>(GlyphRow(c, row)).count());
  int xMin = 1000, xMax = -1, yMin = 1000, yMax = -1;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 200; ++x) {
      const float* p = &frame.rgba[(std::size_t(y) * 200 + std::size_t(x)) * 4];
      if (p[3] == 0.0f) continue;
      ++lit;
      EXPECT_EQ(p[0], 0.8f);
      xMin = std::min(xMin, x), xMax = std::max(xMax, x);
      yMin = std::min(yMin, y), yMax = std::max(yMax, y);
    }
  }
  EXPECT_EQ(lit, expected);
  EXPECT_EQ(xMin, 95);
  EXPECT_EQ(xMax, 105);
  EXPECT_EQ(yMin, 77);
  EXPECT_EQ(yMax, 83);
  for (float d : frame.depth) EXPECT_EQ(d, 7.0f);  // AOVs untouched
}

}  // namespace
}  // namespace fm::cli
