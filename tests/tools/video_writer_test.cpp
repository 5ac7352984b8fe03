#include "tools/io/video_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>

#include "core/error.h"
#include "tests/tools/read_video.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

using test::Names;
using test::ReadText;
using test::ReadVideo;
using test::TempDir;
using test::VideoReadBack;
using test::WriteText;

constexpr FrameRate kNtsc{30000, 1001};

// Frames of uniform noise (fixed seed): any loss shows, and no two frames are alike.
std::vector<Rgb8Image> NoiseFrames(int count, int width, int height, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::vector<Rgb8Image> frames;
  for (int i = 0; i < count; ++i) {
    Rgb8Image f(width, height);
    for (std::uint8_t& b : f.rgb) b = std::uint8_t(rng() & 0xff);
    frames.push_back(std::move(f));
  }
  return frames;
}

Rgb8Image Uniform(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Rgb8Image f(width, height);
  for (std::size_t p = 0; p < f.rgb.size(); p += 3) {
    f.rgb[p] = r;
    f.rgb[p + 1] = g;
    f.rgb[p + 2] = b;
  }
  return f;
}

void Encode(const std::filesystem::path& path, const std::vector<Rgb8Image>& frames, FrameRate rate,
            const VideoSettings& settings = {}) {
  VideoWriter video(path, frames.at(0).width, frames.at(0).height, rate, settings);
  for (const Rgb8Image& f : frames) video.Write(f);
  EXPECT_EQ(video.FramesWritten(), std::int64_t(frames.size()));
  video.Finish();
}

// pts strictly increasing, one frame apart in the stream's time base, the first at 0.
void ExpectFramePts(const VideoReadBack& v, FrameRate rate) {
  for (std::size_t i = 0; i < v.frames.size(); ++i) {
    // Frame i starts at i / fps seconds: i * den / num, in units of timeBase.
    const double seconds = double(v.frames[i].pts) * v.timeBase.num / v.timeBase.den;
    EXPECT_NEAR(seconds, double(i) * rate.den / rate.num, 0.0006) << "frame " << i;
    if (i > 0) {
      EXPECT_GT(v.frames[i].pts, v.frames[i - 1].pts) << "frame " << i;
    }
  }
}

TEST(VideoCodecFor, ByExtension) {
  EXPECT_TRUE(IsVideoPath("a/b.mp4"));
  EXPECT_TRUE(IsVideoPath("B.MKV"));
  EXPECT_FALSE(IsVideoPath("a.png"));
  EXPECT_FALSE(IsVideoPath("mp4"));
  EXPECT_EQ(DefaultVideoCodec("x.mp4"), VideoCodec::H264);
  EXPECT_EQ(DefaultVideoCodec("x.mkv"), VideoCodec::Ffv1);
  EXPECT_THROW(DefaultVideoCodec("x.avi"), ValueError);
}

TEST(CheckVideoSettings, RefusesWhatCannotBeWritten) {
  EXPECT_NO_THROW(CheckVideoSettings("a.mp4", {}));
  VideoSettings s;
  s.codec = VideoCodec::Ffv1;
  EXPECT_THROW(CheckVideoSettings("a.mp4", s), ValueError);  // MP4 holds no FFV1
  EXPECT_NO_THROW(CheckVideoSettings("a.mkv", s));
  s.codec = VideoCodec::H264;
  EXPECT_NO_THROW(CheckVideoSettings("a.mkv", s));  // Matroska holds both
  s.crf = 52;
  EXPECT_THROW(CheckVideoSettings("a.mp4", s), ValueError);
  s.crf = 0;
  s.preset = "medum";
  EXPECT_THROW(CheckVideoSettings("a.mp4", s), ValueError);
  s.preset = "veryslow";
  EXPECT_NO_THROW(CheckVideoSettings("a.mp4", s));
}

TEST(VideoWriter, H264Mp4AtNtscRate) {
  TempDir dir;
  const std::vector<Rgb8Image> frames = NoiseFrames(7, 32, 24);
  VideoSettings fast;
  fast.preset = "ultrafast";
  Encode(dir / "a.mp4", frames, kNtsc, fast);
  EXPECT_EQ(dir.Names(), Names{"a.mp4"});
  const VideoReadBack v = ReadVideo(dir / "a.mp4");
  ASSERT_TRUE(v.opened);
  EXPECT_NE(v.container.find("mp4"), std::string::npos) << v.container;
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pixelFormat, "yuv420p");
  EXPECT_EQ(v.width, 32);
  EXPECT_EQ(v.height, 24);
  EXPECT_EQ(v.frameRate.num, 30000);
  EXPECT_EQ(v.frameRate.den, 1001);
  EXPECT_EQ(v.packets, 7);
  ASSERT_EQ(v.frames.size(), 7u);
  ExpectFramePts(v, kNtsc);
  // MP4 keeps exact times: the stream lasts 7 frames, 7 * 1001 / 30000 s, to the tick.
  ASSERT_NE(v.streamDuration, AV_NOPTS_VALUE);
  EXPECT_EQ(v.streamDuration * v.timeBase.num * 30000, 7 * 1001 * std::int64_t(v.timeBase.den));
  EXPECT_EQ(v.primaries, AVCOL_PRI_BT709);
  EXPECT_EQ(v.transfer, AVCOL_TRC_BT709);
  EXPECT_EQ(v.matrix, AVCOL_SPC_BT709);
  EXPECT_EQ(v.range, AVCOL_RANGE_MPEG);
}

TEST(VideoWriter, Ffv1MkvIsLosslessAtAnOddSize) {
  TempDir dir;
  const std::vector<Rgb8Image> frames = NoiseFrames(5, 33, 25);
  Encode(dir / "a.mkv", frames, kNtsc);
  const VideoReadBack v = ReadVideo(dir / "a.mkv");
  ASSERT_TRUE(v.opened);
  EXPECT_EQ(v.container, "matroska,webm");
  EXPECT_EQ(v.codec, "ffv1");
  EXPECT_EQ(v.pixelFormat, "bgr0");
  EXPECT_EQ(v.width, 33);  // no padding: RGB has no subsampled chroma
  EXPECT_EQ(v.height, 25);
  ASSERT_EQ(v.frames.size(), 5u);
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(v.frames[i].rgb, frames[i].rgb) << "frame " << i;
  ExpectFramePts(v, kNtsc);
  // Matroska counts milliseconds: the length is 5 frames to within a millisecond or two.
  EXPECT_NEAR(double(v.formatDurationUs), 5.0 * 1001 / 30000 * 1e6, 2000.0);
  EXPECT_EQ(v.primaries, AVCOL_PRI_BT709);
  EXPECT_EQ(v.transfer, AVCOL_TRC_IEC61966_2_1);
  EXPECT_EQ(v.matrix, AVCOL_SPC_RGB);
  EXPECT_EQ(v.range, AVCOL_RANGE_JPEG);
}

TEST(VideoWriter, H264InMatroskaByCodecOverride) {
  TempDir dir;
  VideoSettings s;
  s.codec = VideoCodec::H264;
  s.preset = "ultrafast";
  Encode(dir / "a.mkv", NoiseFrames(3, 16, 16), FrameRate{24, 1}, s);
  const VideoReadBack v = ReadVideo(dir / "a.mkv");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.frames.size(), 3u);
  ExpectFramePts(v, FrameRate{24, 1});
}

TEST(VideoWriter, H264PadsOddSidesByRepeatingTheEdge) {
  TempDir dir;
  // Left part black, the last column and row white: the padding must repeat white.
  Rgb8Image f = Uniform(31, 23, 0, 0, 0);
  for (int y = 0; y < 23; ++y)
    for (int c = 0; c < 3; ++c) f.Pixel(30, y)[c] = 255;
  for (int x = 0; x < 31; ++x)
    for (int c = 0; c < 3; ++c) f.Pixel(x, 22)[c] = 255;
  VideoSettings s;
  s.crf = 0;
  VideoWriter video(dir / "odd.mp4", 31, 23, FrameRate{24, 1}, s);
  EXPECT_EQ(video.CodedWidth(), 32);
  EXPECT_EQ(video.CodedHeight(), 24);
  video.Write(f);
  video.Finish();
  const VideoReadBack v = ReadVideo(dir / "odd.mp4");
  EXPECT_EQ(v.width, 32);
  EXPECT_EQ(v.height, 24);
  ASSERT_EQ(v.frames.size(), 1u);
  const std::vector<std::uint8_t>& y = v.frames[0].y;
  ASSERT_EQ(y.size(), 32u * 24u);
  EXPECT_NEAR(y[5 * 32 + 31], 235, 3);  // the padding column: white, as column 30
  EXPECT_NEAR(y[23 * 32 + 5], 235, 3);  // the padding row: white, as row 22
  EXPECT_NEAR(y[5 * 32 + 5], 16, 3);    // black inside
}

// BT.709 limited range: Y = 16 + 219 (0.2126 R + 0.7152 G + 0.0722 B), Cr = 128 + 224 (R - Y)
// / 1.5748. Pure red gives Y 63 and Cr 240; BT.601 would give Y 81.
TEST(VideoWriter, H264UsesTheBt709MatrixInLimitedRange) {
  TempDir dir;
  VideoSettings s;
  s.crf = 0;
  Encode(dir / "red.mp4", {Uniform(32, 32, 255, 0, 0)}, FrameRate{24, 1}, s);
  Encode(dir / "white.mp4", {Uniform(32, 32, 255, 255, 255)}, FrameRate{24, 1}, s);
  const VideoReadBack red = ReadVideo(dir / "red.mp4");
  const VideoReadBack white = ReadVideo(dir / "white.mp4");
  ASSERT_EQ(red.frames.size(), 1u);
  ASSERT_EQ(white.frames.size(), 1u);
  EXPECT_NEAR(red.frames[0].y[16 * 32 + 16], 63, 1);
  EXPECT_NEAR(red.frames[0].v[8 * 16 + 8], 240, 1);
  EXPECT_NEAR(red.frames[0].u[8 * 16 + 8], 102, 1);
  EXPECT_NEAR(white.frames[0].y[16 * 32 + 16], 235, 1);
  EXPECT_NEAR(white.frames[0].u[8 * 16 + 8], 128, 1);
}

TEST(VideoWriter, SameFramesGiveTheSameBytes) {
  TempDir dir;
  const std::vector<Rgb8Image> frames = NoiseFrames(4, 24, 16, 7);
  VideoSettings fast;
  fast.preset = "ultrafast";
  Encode(dir / "a.mkv", frames, kNtsc);
  Encode(dir / "b.mkv", frames, kNtsc);
  Encode(dir / "a.mp4", frames, kNtsc, fast);
  Encode(dir / "b.mp4", frames, kNtsc, fast);
  EXPECT_EQ(ReadText(dir / "a.mkv"), ReadText(dir / "b.mkv"));
  EXPECT_EQ(ReadText(dir / "a.mp4"), ReadText(dir / "b.mp4"));
}

TEST(VideoWriter, WritesFrameBuffersAsTheirSrgb8Bytes) {
  TempDir dir;
  FrameBuffers fb;
  fb.width = 2;
  fb.height = 1;
  fb.rgba = {1.0f, 0.0f, 0.5f, 1.0f, 0.25f, 0.25f, 0.25f, 1.0f};
  {
    VideoWriter video(dir / "fb.mkv", 2, 1, FrameRate{24, 1});
    video.Write(fb);
    video.Finish();
  }
  const VideoReadBack v = ReadVideo(dir / "fb.mkv");
  ASSERT_EQ(v.frames.size(), 1u);
  EXPECT_EQ(v.frames[0].rgb, ToSrgb8(fb));
}

TEST(VideoWriter, AbandonedEncodeLeavesNoFileAndKeepsAnExistingOne) {
  TempDir dir;
  WriteText(dir / "old.mp4", "an earlier video");
  {
    VideoWriter video(dir / "old.mp4", 16, 16, FrameRate{24, 1});
    video.Write(Uniform(16, 16, 1, 2, 3));
    EXPECT_EQ(dir.Names().size(), 2u);  // the target and the temporary file beside it
  }
  {
    VideoWriter video(dir / "new.mkv", 16, 16, FrameRate{24, 1});
    video.Write(Uniform(16, 16, 1, 2, 3));
    EXPECT_THROW(video.Write(Uniform(8, 8, 0, 0, 0)), ValueError);  // wrong size
  }
  EXPECT_EQ(ReadText(dir / "old.mp4"), "an earlier video");
  EXPECT_EQ(dir.Names(), Names{"old.mp4"});
}

TEST(VideoWriter, FailedFinishLeavesNoFile) {
  TempDir dir;
  std::filesystem::create_directory(dir / "taken.mkv");
  {
    VideoWriter video(dir / "taken.mkv", 16, 16, FrameRate{24, 1});
    video.Write(Uniform(16, 16, 1, 2, 3));
    EXPECT_THROW(video.Finish(), IoError);  // the rename onto a directory fails
  }
  {
    VideoWriter empty(dir / "empty.mkv", 16, 16, FrameRate{24, 1});
    EXPECT_THROW(empty.Finish(), ValueError);  // a video needs a frame
  }
  EXPECT_EQ(dir.Names(), Names{"taken.mkv"});
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken.mkv"));
}

TEST(VideoWriter, UnwritableFolderThrowsIoErrorNamingTheFile) {
  TempDir dir;
  WriteText(dir / "blocker", "x");
  const std::filesystem::path target = dir / "blocker" / "v.mp4";
  try {
    VideoWriter video(target, 16, 16, FrameRate{24, 1});
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.Path(), target.string());
  }
  EXPECT_EQ(dir.Names(), Names{"blocker"});
}

TEST(VideoWriter, BadArgumentsThrowValueErrorBeforeCreatingAnything) {
  TempDir dir;
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 0, 16, FrameRate{24, 1}), ValueError);
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 16, 16, FrameRate{0, 1}), ValueError);
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 16, 16, FrameRate{24, -1}), ValueError);
  EXPECT_THROW(VideoWriter(dir / "a.avi", 16, 16, FrameRate{24, 1}), ValueError);
  VideoSettings ffv1;
  ffv1.codec = VideoCodec::Ffv1;
  EXPECT_THROW(VideoWriter(dir / "a.mp4", 16, 16, FrameRate{24, 1}, ffv1), ValueError);
  EXPECT_TRUE(dir.Names().empty());
}

}  // namespace
}  // namespace fm
