#include "tools/io/image_writer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

#include "core/error.h"
#include "tests/tools/read_image.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

using test::Names;
using test::ReadText;
using test::TempDir;
using test::WriteText;

constexpr float kInf = std::numeric_limits<float>::infinity();

// 3x2: the top row hit (finite depth, unit normals), the bottom row a miss but for pixel (1, 1).
FrameBuffers SyntheticFrame(bool depth, bool normal) {
  FrameBuffers f;
  f.width = 3;
  f.height = 2;
  f.rgba = {1.0f, 0.0f, 0.5f, 1.0f, 0.25f, 0.25f, 0.25f, 1.0f, 0.0f, 1.0f, 0.0f, 1.0f,
            0.0f, 0.0f, 0.0f, 0.0f, 2.0f,  -1.0f, 0.5f,  1.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  if (depth) f.depth = {1.5f, 2.5f, 3.5f, kInf, 4.0f, kInf};
  if (normal) f.normal = {0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0};
  return f;
}

using test::ReadBack;
ReadBack Read(const std::filesystem::path& path) { return test::ReadImage(path); }

TEST(BeautyFormatFor, ByExtensionInAnyCase) {
  EXPECT_EQ(BeautyFormatFor("a/b.png"), ImageFormat::Png);
  EXPECT_EQ(BeautyFormatFor("B.PNG"), ImageFormat::Png);
  EXPECT_EQ(BeautyFormatFor("x.exr"), ImageFormat::Exr);
  EXPECT_EQ(BeautyFormatFor("x.jpg"), ImageFormat::Jpeg);
  EXPECT_EQ(BeautyFormatFor("x.jpeg"), ImageFormat::Jpeg);
  EXPECT_EQ(BeautyFormatFor("x.tif"), ImageFormat::Tiff);
  EXPECT_EQ(BeautyFormatFor("x.tiff"), ImageFormat::Tiff);
  EXPECT_THROW(BeautyFormatFor("x.bmp"), ValueError);
  EXPECT_THROW(BeautyFormatFor("png"), ValueError);
}

TEST(WriteBeautyPng, HoldsExactlyTheSrgb8Bytes) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(true, true);
  WriteBeautyPng((dir / "beauty.png").string(), frame);
  const ReadBack r = Read(dir / "beauty.png");
  EXPECT_EQ(r.format, "png");
  EXPECT_EQ(r.spec.width, 3);
  EXPECT_EQ(r.spec.height, 2);
  ASSERT_EQ(r.spec.nchannels, 3);
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(r.bytes, ToSrgb8(frame));
  // Linear 1, 0, 0.5 -> 255, 0, 188; 0.25 -> 137; out of range clamps.
  const std::vector<std::uint8_t> expected = {255, 0, 188, 137, 137, 137, 0, 255, 0,
                                              0,   0, 0,   255, 0,   188, 0, 0,   0};
  EXPECT_EQ(r.bytes, expected);
  EXPECT_EQ(dir.Names(), Names{"beauty.png"});
}

TEST(WriteBeautyImage, PngByExtensionMatchesWriteBeautyPng) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(false, false);
  WriteBeautyImage((dir / "a.PNG").string(), frame);
  const ReadBack r = Read(dir / "a.PNG");
  EXPECT_EQ(r.format, "png");
  EXPECT_EQ(r.bytes, ToSrgb8(frame));
}

TEST(WriteBeautyImage, ExrIsLinearFloatRgbaWithoutAovs) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(true, true);
  WriteBeautyImage((dir / "beauty.exr").string(), frame);
  const ReadBack r = Read(dir / "beauty.exr");
  EXPECT_EQ(r.format, "openexr");
  EXPECT_EQ(r.spec.channelnames, (Names{"R", "G", "B", "A"}));
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(r.spec.alpha_channel, 3);
  EXPECT_EQ(r.spec.z_channel, -1);
  EXPECT_EQ(r.floats, frame.rgba);  // bit-exact, out-of-range values included
}

TEST(WriteBeautyImage, TiffAndJpegAreEightBitRgb) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(false, false);
  WriteBeautyImage((dir / "a.tif").string(), frame);
  WriteBeautyImage((dir / "a.jpg").string(), frame);
  const ReadBack tif = Read(dir / "a.tif");
  EXPECT_EQ(tif.format, "tiff");
  EXPECT_EQ(tif.bytes, ToSrgb8(frame));  // lossless
  const ReadBack jpg = Read(dir / "a.jpg");
  EXPECT_EQ(jpg.format, "jpeg");
  EXPECT_EQ(jpg.spec.nchannels, 3);
  EXPECT_EQ(jpg.spec.width, 3);
}

TEST(WriteAovExr, AllChannelsNamedInOrderWithInfiniteDepthKept) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(true, true);
  WriteAovExr((dir / "aov.exr").string(), frame);
  const ReadBack r = Read(dir / "aov.exr");
  EXPECT_EQ(r.format, "openexr");
  ASSERT_EQ(r.spec.channelnames, (Names{"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z"}));
  EXPECT_EQ(r.spec.alpha_channel, 3);
  EXPECT_EQ(r.spec.z_channel, 4);
  ASSERT_EQ(r.floats.size(), 6u * 8u);
  for (int p = 0; p < 6; ++p) {
    const float* px = &r.floats[std::size_t(p) * 8];
    for (int c = 0; c < 4; ++c) EXPECT_EQ(px[c], frame.rgba[std::size_t(p) * 4 + c]) << p;
    EXPECT_EQ(px[4], frame.depth[std::size_t(p)]) << p;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(px[5 + c], frame.normal[std::size_t(p) * 3 + c]) << p;
  }
  EXPECT_TRUE(std::isinf(r.floats[3 * 8 + 4]) && r.floats[3 * 8 + 4] > 0);
  EXPECT_EQ(r.floats[5 * 8 + 4], kInf);
  EXPECT_EQ(r.floats[4 * 8 + 4], 4.0f);
}

TEST(WriteAovExr, ColourIsPremultipliedByAlpha) {
  TempDir dir;
  FrameBuffers frame;
  frame.width = 2;
  frame.height = 1;
  frame.rgba = {0.8f, 0.4f, 0.2f, 0.5f, 0.3f, 0.6f, 0.9f, 1.0f};
  WriteAovExr((dir / "p.exr").string(), frame);
  const ReadBack r = Read(dir / "p.exr");
  ASSERT_EQ(r.floats.size(), 8u);
  EXPECT_EQ(r.floats[0], 0.4f);
  EXPECT_EQ(r.floats[1], 0.2f);
  EXPECT_EQ(r.floats[2], 0.1f);
  EXPECT_EQ(r.floats[3], 0.5f);
  EXPECT_EQ(r.floats[4], 0.3f);  // alpha 1: unchanged
  EXPECT_EQ(r.floats[6], 0.9f);
}

TEST(WriteAovExr, DepthOnly) {
  TempDir dir;
  WriteAovExr((dir / "z.exr").string(), SyntheticFrame(true, false));
  const ReadBack r = Read(dir / "z.exr");
  EXPECT_EQ(r.spec.channelnames, (Names{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(r.spec.z_channel, 4);
  EXPECT_EQ(r.floats[3 * 5 + 4], kInf);
}

TEST(WriteAovExr, NormalOnly) {
  TempDir dir;
  WriteAovExr((dir / "n.exr").string(), SyntheticFrame(false, true));
  const ReadBack r = Read(dir / "n.exr");
  EXPECT_EQ(r.spec.channelnames, (Names{"R", "G", "B", "A", "N.X", "N.Y", "N.Z"}));
  // No z_channel check: EXR stores none, and OIIO's reader infers it from the names, taking
  // "N.Z" for depth when there is no "Z".
  EXPECT_EQ(r.floats[1 * 7 + 4], 1.0f);  // pixel (1, 0): N = +x
}

TEST(WriteAovExr, NoAovsRequestedGivesRgbaOnly) {
  TempDir dir;
  WriteAovExr((dir / "rgba.exr").string(), SyntheticFrame(false, false));
  const ReadBack r = Read(dir / "rgba.exr");
  EXPECT_EQ(r.spec.channelnames, (Names{"R", "G", "B", "A"}));
  EXPECT_EQ(r.spec.z_channel, -1);
}

// No time of writing in the files (OpenImageIO would stamp EXR and TIFF): a frame written again
// a second later is the same file, which --skip-existing's resumed runs rely on.
TEST(ImageWriter, SameFrameGivesTheSameBytesWhenWrittenAgain) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(true, true);
  const auto writeAll = [&](const std::string& tag) {
    WriteBeautyImage((dir / (tag + ".png")).string(), frame);
    WriteBeautyImage((dir / (tag + ".tif")).string(), frame);
    WriteBeautyImage((dir / (tag + ".exr")).string(), frame);
    WriteAovExr((dir / (tag + ".aov.exr")).string(), frame);
  };
  writeAll("a");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  writeAll("b");
  for (const char* ext : {".png", ".tif", ".exr", ".aov.exr"})
    EXPECT_EQ(ReadText(dir / (std::string("a") + ext)), ReadText(dir / (std::string("b") + ext)))
        << ext;
}

TEST(ImageWriter, UnwritablePathThrowsIoErrorAndCreatesNothing) {
  TempDir dir;
  WriteText(dir / "blocker", "x");
  const std::filesystem::path target = dir / "blocker" / "out.png";
  try {
    WriteBeautyPng(target.string(), SyntheticFrame(false, false));
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.Path(), target.string());
  }
  EXPECT_EQ(dir.Names(), Names{"blocker"});
}

TEST(ImageWriter, FailedWriteLeavesTheExistingTargetAndNoTempFile) {
  TempDir dir;
  WriteText(dir / "out.png", "previous image");
  WriteText(dir / "out.exr", "previous aovs");
  FrameBuffers broken = SyntheticFrame(true, true);
  broken.rgba.pop_back();
  EXPECT_THROW(WriteBeautyPng((dir / "out.png").string(), broken), ValueError);
  EXPECT_THROW(WriteAovExr((dir / "out.exr").string(), broken), ValueError);
  FrameBuffers empty;
  EXPECT_THROW(WriteBeautyImage((dir / "out.png").string(), empty), ValueError);
  EXPECT_EQ(ReadText(dir / "out.png"), "previous image");
  EXPECT_EQ(ReadText(dir / "out.exr"), "previous aovs");
  EXPECT_EQ(dir.Names(), (Names{"out.exr", "out.png"}));
}

TEST(ImageWriter, TargetThatIsADirectoryThrowsIoErrorAndLeavesNoTempFile) {
  TempDir dir;
  std::filesystem::create_directory(dir / "taken.exr");
  EXPECT_THROW(WriteAovExr((dir / "taken.exr").string(), SyntheticFrame(true, true)), IoError);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken.exr"));
  EXPECT_EQ(dir.Names(), Names{"taken.exr"});
}

TEST(ImageWriter, UnknownExtensionThrowsValueErrorBeforeCreatingAnything) {
  TempDir dir;
  EXPECT_THROW(WriteBeautyImage((dir / "sub" / "a.bmp").string(), SyntheticFrame(false, false)),
               ValueError);
  EXPECT_TRUE(dir.Names().empty());
}

TEST(ImageWriter, UncommittedAtomicFilesWriteNothing) {
  TempDir dir;
  const FrameBuffers frame = SyntheticFrame(true, true);
  {
    AtomicFile beauty(dir / "a.png");
    AtomicFile aov(dir / "a.exr");
    WriteBeautyImage(beauty, frame);
    WriteAovExr(aov, frame);
  }
  EXPECT_TRUE(dir.Names().empty());
}

}  // namespace
}  // namespace fm
