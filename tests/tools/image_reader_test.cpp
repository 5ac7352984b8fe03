#include "tools/io/image_reader.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/tools/temp_dir.h"
#include "tools/io/image_writer.h"

namespace fm {
namespace {

using test::TempDir;
using test::WriteText;

FrameBuffers TwoByTwo() {
  FrameBuffers f;
  f.width = f.height = 2;
  f.rgba = {1.0f, 0.0f, 0.5f, 1.0f, 0.25f, 0.5f, 0.75f, 0.5f,
            0.0f, 0.0f, 0.0f, 0.0f, 0.9f,  0.1f, 0.2f,  1.0f};
  return f;
}

TEST(ReadRgb8Image, PngAndTiffGiveBackTheBytesWritten) {
  TempDir dir;
  const FrameBuffers frame = TwoByTwo();
  for (const char* name : {"a.png", "a.tif"}) {
    WriteBeautyImage((dir / name).string(), frame);
    const Rgb8Image image = ReadRgb8Image((dir / name).string());
    EXPECT_EQ(image.width, 2) << name;
    EXPECT_EQ(image.height, 2) << name;
    EXPECT_EQ(image.rgb, ToSrgb8(frame)) << name;
  }
}

TEST(ReadRgb8Image, GreyIsRepeatedAndAlphaDropped) {
  TempDir dir;
  const std::uint8_t grey[2] = {10, 200};
  auto out = OIIO::ImageOutput::create("png");
  ASSERT_TRUE(out->open((dir / "g.png").string(), OIIO::ImageSpec(2, 1, 1, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, grey));
  out->close();
  EXPECT_EQ(ReadRgb8Image((dir / "g.png").string()).rgb,
            (std::vector<std::uint8_t>{10, 10, 10, 200, 200, 200}));

  const std::uint8_t rgba[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  out = OIIO::ImageOutput::create("png");
  OIIO::ImageSpec spec(2, 1, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // store the colour as given
  ASSERT_TRUE(out->open((dir / "a.png").string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgba));
  out->close();
  EXPECT_EQ(ReadRgb8Image((dir / "a.png").string()).rgb,
            (std::vector<std::uint8_t>{1, 2, 3, 5, 6, 7}));
}

TEST(ReadRgb8Image, FloatImagesAndMissingFilesThrowIoErrorNamingThem) {
  TempDir dir;
  WriteBeautyImage((dir / "a.exr").string(), TwoByTwo());
  WriteText(dir / "junk.png", "not a png");
  for (const char* name : {"a.exr", "junk.png", "missing.png"}) {
    try {
      ReadRgb8Image((dir / name).string());
      ADD_FAILURE() << "no IoError for " << name;
    } catch (const IoError& e) {
      EXPECT_EQ(e.Path(), (dir / name).string());
    }
  }
}

TEST(WriteRgb8Image, PngByExtensionAndNeverExr) {
  TempDir dir;
  Rgb8Image image(2, 1);
  image.rgb = {1, 2, 3, 4, 5, 6};
  WriteRgb8Image((dir / "s.png").string(), image);
  EXPECT_EQ(ReadRgb8Image((dir / "s.png").string()).rgb, image.rgb);
  EXPECT_THROW(WriteRgb8Image((dir / "s.exr").string(), image), ValueError);
  image.rgb.pop_back();
  EXPECT_THROW(WriteRgb8Image((dir / "t.png").string(), image), ValueError);
  EXPECT_EQ(dir.Names(), std::vector<std::string>{"s.png"});
}

}  // namespace
}  // namespace fm
