#include "tools/io/framemd5.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "tests/tools/temp_dir.h"
#include "tools/io/frame_hash.h"

namespace fm {
namespace {

using test::Names;
using test::ReadText;
using test::TempDir;
using test::WriteText;

// Written by FFmpeg 5.1 (libavformat 59.27.100) for three 4x3 RGB24 frames (all 0; the bytes
// 0, 1, ..., 35; all 255) at 30000/1001 fps:
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s 4x3 -framerate 30000/1001 -i frames.rgb
//          -vf setsar=1 -pix_fmt rgb24 -flags +bitexact -fflags +bitexact -f framemd5 out
// (+bitexact leaves out the "#software: Lavf..." line). The same command on the PNG frames that
// `freemorph render` writes gives the same text, byte for byte; that was checked by hand, with
// -framerate and the PNGs in place of the raw input and no setsar.
const char kFfmpegFramemd5[] =
    "#format: frame checksums\n"
    "#version: 2\n"
    "#hash: MD5\n"
    "#tb 0: 1001/30000\n"
    "#media_type 0: video\n"
    "#codec_id 0: rawvideo\n"
    "#dimensions 0: 4x3\n"
    "#sar 0: 1/1\n"
    "#stream#, dts,        pts, duration,     size, hash\n"
    "0,          0,          0,        1,       36, 81684c2e68ade2cd4bf9f2e8a67dd4fe\n"
    "0,          1,          1,        1,       36, 07602fe0229e486957081a49e3f06f83\n"
    "0,          2,          2,        1,       36, 19317008e3605621e53c4686a32d1448\n";

std::vector<std::vector<std::uint8_t>> GoldenFrames() {
  std::vector<std::uint8_t> zeros(36, 0), ramp(36), ones(36, 255);
  for (int i = 0; i < 36; ++i) ramp[std::size_t(i)] = std::uint8_t(i);
  return {zeros, ramp, ones};
}

std::string Md5Of(const std::vector<std::uint8_t>& bytes) {
  return Md5Hex(bytes.data(), bytes.size());
}

// The lines after the header.
std::string FrameLines(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out += line + "\n";
  return out;
}

TEST(FrameMd5, HeaderAndLinesMatchWhatFfmpegWrites) {
  std::string text = FrameMd5Header(FrameRate{30000, 1001}, 4, 3);
  const auto frames = GoldenFrames();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    FrameMd5Entry e;
    e.pts = std::int64_t(i);
    e.size = 36;
    e.md5 = Md5Of(frames[i]);
    text += FrameMd5Line(e);
  }
  EXPECT_EQ(text, kFfmpegFramemd5);
}

TEST(FrameMd5, WriterWritesTheSameFileAtomically) {
  TempDir dir;
  const auto frames = GoldenFrames();
  {
    FrameMd5Writer writer(dir / "a.framemd5", FrameRate{30000, 1001}, 4, 3);
    for (std::size_t i = 0; i < frames.size(); ++i) writer.Add(int(i), Md5Of(frames[i]));
    EXPECT_EQ(dir.Names().size(), 1u);
    EXPECT_FALSE(std::filesystem::exists(dir / "a.framemd5"));  // only the temporary file
    writer.Commit();
  }
  EXPECT_EQ(ReadText(dir / "a.framemd5"), kFfmpegFramemd5);
  EXPECT_EQ(dir.Names(), Names{"a.framemd5"});
}

TEST(FrameMd5, UncommittedWriterLeavesAnExistingFile) {
  TempDir dir;
  WriteText(dir / "a.framemd5", "old");
  {
    FrameMd5Writer writer(dir / "a.framemd5", FrameRate{24, 1}, 4, 3);
    writer.Add(0, Md5Of(GoldenFrames()[0]));
  }
  EXPECT_EQ(ReadText(dir / "a.framemd5"), "old");
  EXPECT_EQ(dir.Names(), Names{"a.framemd5"});
}

TEST(FrameMd5, TimeBaseIsTheInverseRateInLowestTerms) {
  EXPECT_NE(FrameMd5Header(FrameRate{24, 1}, 1, 1).find("#tb 0: 1/24\n"), std::string::npos);
  EXPECT_NE(FrameMd5Header(FrameRate{48, 2}, 1, 1).find("#tb 0: 1/24\n"), std::string::npos);
  EXPECT_NE(FrameMd5Header(FrameRate{2997, 100}, 1, 1).find("#tb 0: 100/2997\n"),
            std::string::npos);
  EXPECT_THROW(FrameMd5Header(FrameRate{0, 1}, 1, 1), ValueError);
  EXPECT_THROW(FrameMd5Header(FrameRate{24, 1}, 0, 1), ValueError);
}

TEST(FrameMd5, WideNumbersPushTheColumnsAsPrintfDoes) {
  FrameMd5Entry e;
  e.pts = 12345678901;
  e.size = 123456789;
  e.md5 = std::string(32, 'a');
  EXPECT_EQ(FrameMd5Line(e), "0, 12345678901, 12345678901,        1, 123456789, " + e.md5 + "\n");
  e.pts = -3;
  e.size = 36;
  EXPECT_EQ(FrameMd5Line(e), "0,         -3,         -3,        1,       36, " + e.md5 + "\n");
}

// Frame n's line depends on n and its pixels only, so chunks of a run concatenate to the run.
TEST(FrameMd5, ChunksGiveTheLinesOfTheWholeRun) {
  TempDir dir;
  std::vector<std::string> md5s;
  for (int i = 0; i < 6; ++i) md5s.push_back(Md5Of(std::vector<std::uint8_t>(36, std::uint8_t(i))));
  const auto write = [&](const std::string& name, int first, int last) {
    FrameMd5Writer w(dir / name, FrameRate{24, 1}, 4, 3);
    for (int f = first; f <= last; ++f) w.Add(f, md5s[std::size_t(f)]);
    w.Commit();
    return ReadText(dir / name);
  };
  const std::string whole = write("whole.framemd5", 0, 5);
  const std::string a = write("a.framemd5", 0, 2);
  const std::string b = write("b.framemd5", 3, 5);
  EXPECT_EQ(FrameLines(a) + FrameLines(b), FrameLines(whole));
  EXPECT_EQ(a.substr(0, a.find("\n0,")), whole.substr(0, whole.find("\n0,")));  // same header
}

TEST(ReadFrameMd5, ReadsWhatFfmpegWritesWithASoftwareLine) {
  TempDir dir;
  std::string text = kFfmpegFramemd5;
  text.insert(text.find("#tb"), "#software: Lavf59.27.100\n");
  WriteText(dir / "ref.framemd5", text);
  const FrameMd5File f = ReadFrameMd5((dir / "ref.framemd5").string());
  EXPECT_EQ(f.rate.num, 30000);
  EXPECT_EQ(f.rate.den, 1001);
  EXPECT_EQ(f.width, 4);
  EXPECT_EQ(f.height, 3);
  ASSERT_EQ(f.frames.size(), 3u);
  EXPECT_EQ(f.frames[1].pts, 1);
  EXPECT_EQ(f.frames[1].duration, 1);
  EXPECT_EQ(f.frames[1].size, 36);
  EXPECT_EQ(f.frames[1].md5, "07602fe0229e486957081a49e3f06f83");
}

TEST(ReadFrameMd5, RefusesOtherFilesNamingTheLine) {
  TempDir dir;
  const auto expectError = [&](const std::string& text, const std::string& part) {
    WriteText(dir / "x.framemd5", text);
    try {
      ReadFrameMd5((dir / "x.framemd5").string());
      ADD_FAILURE() << "no IoError for: " << text;
    } catch (const IoError& e) {
      EXPECT_EQ(e.Path(), (dir / "x.framemd5").string());
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  std::string badHash = kFfmpegFramemd5;
  badHash.replace(badHash.find("81684c2e"), 8, "zzzzzzzz");
  expectError(badHash, "line 10: ");
  std::string sha = kFfmpegFramemd5;
  sha.replace(sha.find("MD5"), 3, "SHA256");
  expectError(sha, "line 3: hash 'SHA256' is not MD5");
  std::string stream1 = kFfmpegFramemd5;
  stream1.replace(stream1.rfind("\n0,") + 1, 1, "1");
  expectError(stream1, "line 12: only stream 0");
  expectError("hello\n", "line 1: frame line before the framemd5 header");
  expectError("", "not a framemd5 file");
  EXPECT_THROW(ReadFrameMd5((dir / "missing.framemd5").string()), IoError);
}

}  // namespace
}  // namespace fm
