// freemorph render over several frames, encode, check and sheet: runs the built command on clips
// written to a temporary directory.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <sstream>
#include <thread>

#include "tests/tools/cli_runner.h"
#include "tests/tools/read_image.h"
#include "tests/tools/read_video.h"
#include "tests/tools/temp_dir.h"
#include "tools/io/frame_hash.h"

namespace fm {
namespace {

using test::Contains;
using test::Names;
using test::ReadText;
using test::Result;
using test::WriteText;

const char kScene[] =
    "format: 1\n"
    "image: {width: 32, height: 24}\n"
    "objects:\n"
    "  - freeform:\n"
    "      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]\n";

// Frames 0-5 at 30000/1001 fps, the camera moving so that every frame differs.
// (docs/CLIP_FORMAT.md has the timeline syntax; only this text depends on it.)
const char kTimeline[] =
    "timeline:\n"
    "  fps: 30000/1001\n"
    "  frames: [0, 5]\n"
    "  tracks:\n"
    "    - target: camera.position\n"
    "      keys:\n"
    "        - {frame: 0, value: [0, 0, 4]}\n"
    "        - {frame: 5, value: [1, 0.5, 4]}\n";

constexpr int kFrames = 6;

class Sequence : public test::CliRunner {
 protected:
  void SetUp() override {
    CliRunner::SetUp();
    WriteText(Work("scene.yaml"), kScene);
    WriteText(Work("clip.yaml"), std::string(kScene) + kTimeline);
    // The same clip with a narrower object: every frame differs from clip.yaml's.
    std::string changed = std::string(kScene) + kTimeline;
    changed.replace(changed.find("[-1, -1"), 7, "[-1.5, -1");
    WriteText(Work("changed.yaml"), changed);
  }

  // Each file of a folder under work/ with its bytes.
  std::map<std::string, std::string> Files(const std::string& sub) const {
    std::map<std::string, std::string> files;
    for (const std::string& name : WorkNames(sub)) files[name] = ReadText(Work(sub) / name);
    return files;
  }
};

std::string Frame(const std::string& prefix, int n, const std::string& ext = ".png") {
  char digits[8];
  std::snprintf(digits, sizeof digits, "%04d", n);
  return prefix + digits + ext;
}

// The hash lines of a framemd5 file, by pts.
std::map<int, std::string> HashLines(const std::string& text) {
  std::map<int, std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    lines[std::stoi(line.substr(b + 1, c - b - 1))] = line;
  }
  return lines;
}

std::string PngMd5(const std::filesystem::path& path) {
  const test::ReadBack img = test::ReadImage(path);
  return Md5Hex(img.bytes.data(), img.bytes.size());
}

TEST_F(Sequence, SceneWithoutTimelineIsTheSingleFrameZero) {
  const Result range = Run({"render", "scene.yaml", "--frames", "0-3", "-o", "f.####.png"});
  EXPECT_EQ(range.code, 2);
  EXPECT_TRUE(Contains(range.err, "single frame 0")) << range.err;
  const Result one = Run({"render", "scene.yaml", "-o", "f.####.png", "-q"});
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(WorkNames(), (Names{"changed.yaml", "clip.yaml", "f.0000.png", "scene.yaml"}));
}

TEST_F(Sequence, WritesOneFilePerFrameWithTheirHashes) {
  const Result r =
      Run({"render", "clip.yaml", "-o", "out/frame.####.png", "--hash", "out/clip.framemd5"});
  ASSERT_EQ(r.code, 0) << r.err;
  Names expected;
  for (int f = 0; f < kFrames; ++f) expected.push_back(Frame("frame.", f));
  expected.insert(expected.begin(), "clip.framemd5");
  EXPECT_EQ(WorkNames("out"), expected);
  EXPECT_TRUE(Contains(r.out, "wrote out/frame.0005.png\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "wrote out/clip.framemd5\n")) << r.out;
  // Not a terminal: one progress line per frame.
  EXPECT_TRUE(Contains(r.err, "frame 1/6 (#0)  ")) << r.err;
  EXPECT_TRUE(Contains(r.err, "frame 6/6 (#5)  ")) << r.err;

  const std::string hash = ReadText(Work("out/clip.framemd5"));
  EXPECT_EQ(hash.rfind("#format: frame checksums\n#version: 2\n#hash: MD5\n#tb 0: 1001/30000\n", 0),
            0u)
      << hash;
  EXPECT_TRUE(Contains(hash, "#dimensions 0: 32x24\n")) << hash;
  const std::map<int, std::string> lines = HashLines(hash);
  ASSERT_EQ(lines.size(), std::size_t(kFrames));
  std::set<std::string> distinct;
  for (int f = 0; f < kFrames; ++f) {
    const std::string md5 = PngMd5(Work("out") / Frame("frame.", f));
    distinct.insert(md5);
    char line[128];
    std::snprintf(line, sizeof line, "0, %10d, %10d,        1,     2304, %s", f, f, md5.c_str());
    EXPECT_EQ(lines.at(f), line);
  }
  EXPECT_EQ(distinct.size(), std::size_t(kFrames)) << "the frames should all differ";
}

TEST_F(Sequence, FrameStepAndQuiet) {
  const Result r = Run({"render", "clip.yaml", "--frames", "1-5:2", "-o", "s/f.##.png", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(WorkNames("s"), (Names{"f.01.png", "f.03.png", "f.05.png"}));
}

TEST_F(Sequence, BadFramesAndNamesAreUsageErrorsAndWriteNothing) {
  const std::vector<std::vector<std::string>> cases = {
      {"--frames", "0-6", "-o", "f.####.png"},   // past the clip's last frame
      {"--frames", "-1-2", "-o", "f.####.png"},  // before its first
      {"--frames", "3-1", "-o", "f.####.png"},   // reversed
      {"--frames", "0-3:0", "-o", "f.####.png"},
      {"--frames", "a-b", "-o", "f.####.png"},
      {"-o", "one.png"},  // six frames into one file
      {"--frames", "0-1", "--aov", "one.exr", "-o", "f.####.png"},
      {"-o", "v.mp4", "--codec", "ffv1"},
      {"-o", "v.####.mp4"},
      {"-o", "f.####.png", "--crf", "20"},  // --crf needs a video
      {"-o", "v.mp4", "--crf", "60"},
      {"-o", "v.mp4", "--preset", "quick"},
      {"-o", "v.avi"},
      {"--hash", "h.framemd5", "-o", "h.framemd5"},
  };
  for (const std::vector<std::string>& extra : cases) {
    std::vector<std::string> args = {"render", "clip.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = Run(args);
    EXPECT_EQ(r.code, 2) << testing::PrintToString(extra) << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(WorkNames(), (Names{"changed.yaml", "clip.yaml", "scene.yaml"}));
}

// Frame n's line depends on nothing but frame n: not the threads, the tiles or the chunking.
TEST_F(Sequence, HashesAreTheSameWhateverThreadsTilesAndChunks) {
  ASSERT_EQ(
      Run({"render", "clip.yaml", "--hash", "whole.framemd5", "--threads", "1", "--tile", "3"})
          .code,
      0);
  ASSERT_EQ(Run({"render", "clip.yaml", "--frames", "0-2", "--hash", "a.framemd5", "--threads", "2",
                 "--tile", "64"})
                .code,
            0);
  ASSERT_EQ(
      Run({"render", "clip.yaml", "--frames", "3-5", "--hash", "b.framemd5", "--tile", "7"}).code,
      0);
  const std::string whole = ReadText(Work("whole.framemd5"));
  std::map<int, std::string> chunks = HashLines(ReadText(Work("a.framemd5")));
  chunks.merge(HashLines(ReadText(Work("b.framemd5"))));
  EXPECT_EQ(chunks, HashLines(whole));
  EXPECT_EQ(ReadText(Work("a.framemd5")).substr(0, whole.find("\n0,")),
            whole.substr(0, whole.find("\n0,")));
  // --hash alone writes no images.
  EXPECT_EQ(WorkNames(), (Names{"a.framemd5", "b.framemd5", "changed.yaml", "clip.yaml",
                                "scene.yaml", "whole.framemd5"}));
}

TEST_F(Sequence, SkipExistingRendersOnlyTheMissingFramesAndGivesTheSameFiles) {
  ASSERT_EQ(Run({"render", "clip.yaml", "-o", "out/f.####.png", "--aov", "out/a.####.exr", "--hash",
                 "out/h.framemd5", "-q"})
                .code,
            0);
  const std::map<std::string, std::string> before = Files("out");
  ASSERT_EQ(before.size(), std::size_t(2 * kFrames + 1));
  std::filesystem::remove(Work("out/f.0001.png"));
  std::filesystem::remove(Work("out/f.0004.png"));
  std::filesystem::remove(Work("out/a.0004.exr"));
  std::filesystem::remove(Work("out/h.framemd5"));
  const Result r = Run({"render", "clip.yaml", "-o", "out/f.####.png", "--aov", "out/a.####.exr",
                        "--hash", "out/h.framemd5", "--skip-existing"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Files("out"), before);
  EXPECT_TRUE(Contains(r.out, "wrote out/f.0001.png\nkept out/a.0001.exr\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "wrote out/f.0004.png\nwrote out/a.0004.exr\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "kept out/f.0000.png\nkept out/a.0000.exr\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "wrote out/h.framemd5\n")) << r.out;

  // Everything there: nothing is rendered, the hash is made again from the PNGs.
  const Result again = Run({"render", "clip.yaml", "-o", "out/f.####.png", "--hash",
                            "out/h.framemd5", "--skip-existing"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_FALSE(Contains(again.out, "wrote out/f.")) << again.out;
  EXPECT_EQ(Files("out"), before);
}

// A kept EXR does not hold the hashed 8-bit bytes: the frame renders again for its hash, and its
// file is left alone.
TEST_F(Sequence, SkipExistingRendersKeptExrFramesForTheirHashOnly) {
  ASSERT_EQ(Run({"render", "clip.yaml", "--frames", "0-4:2", "-o", "e/f.####.exr", "--hash",
                 "e/h.framemd5", "-q"})
                .code,
            0);
  const std::map<std::string, std::string> before = Files("e");
  std::filesystem::remove(Work("e/h.framemd5"));
  const Result r = Run({"render", "clip.yaml", "--frames", "0-4:2", "-o", "e/f.####.exr", "--hash",
                        "e/h.framemd5", "--skip-existing"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "kept e/f.0000.exr\nkept e/f.0002.exr\nkept e/f.0004.exr\nwrote e/h.framemd5\n");
  EXPECT_EQ(Files("e"), before);
  std::vector<int> pts;
  for (const auto& [frame, line] : HashLines(before.at("h.framemd5"))) pts.push_back(frame);
  EXPECT_EQ(pts, (std::vector<int>{0, 2, 4}));  // pts is the frame number, whatever the step
}

// A run killed at any moment leaves whole frames and perhaps a temporary file; run again with
// --skip-existing it ends with exactly the files of a run never interrupted.
TEST_F(Sequence, KilledRunResumedGivesTheFilesOfAnUninterruptedRun) {
  // Large enough that six frames take a second or so on one thread: time to die mid-run.
  const std::vector<std::string> common = {"render",    "clip.yaml", "--size", "800x600",
                                           "--threads", "1",         "-q"};
  std::vector<std::string> ref = common, out = common;
  ref.insert(ref.end(), {"-o", "ref/f.####.png", "--hash", "ref/h.framemd5"});
  out.insert(out.end(), {"-o", "out/f.####.png", "--hash", "out/h.framemd5"});
  ASSERT_EQ(Run(ref).code, 0);
  const std::map<std::string, std::string> expected = Files("ref");

  const pid_t pid = Spawn(out);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!std::filesystem::exists(Work("out/f.0001.png")) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  EXPECT_FALSE(std::filesystem::exists(Work("out/h.framemd5")));
  // Whatever was there when it died is whole; add the temporary file a death mid-write leaves.
  for (const std::string& name : WorkNames("out"))
    if (name[0] != '.') {
      EXPECT_EQ(ReadText(Work("out") / name), expected.at(name)) << name;
    }
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, &status, 0);
  WriteText(Work("out") / (".f.0003.partial-" + std::to_string(dead) + "-0.png"), "half a frame");

  out.push_back("--skip-existing");
  const Result r = Run(out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Files("out"), expected);
}

TEST_F(Sequence, VideosHoldEveryFrameAtTheClipsRate) {
  ASSERT_EQ(Run({"render", "clip.yaml", "-o", "png/f.####.png", "-q"}).code, 0);
  const Result mkv = Run({"render", "clip.yaml", "-o", "clip.mkv"});
  ASSERT_EQ(mkv.code, 0) << mkv.err;
  EXPECT_TRUE(Contains(mkv.out, "wrote clip.mkv\n")) << mkv.out;
  const Result mp4 = Run({"render", "clip.yaml", "-o", "clip.mp4", "--crf", "23", "--preset",
                          "ultrafast", "--size", "33x25", "-q"});
  ASSERT_EQ(mp4.code, 0) << mp4.err;

  const test::VideoReadBack v = test::ReadVideo(Work("clip.mkv"));
  EXPECT_EQ(v.codec, "ffv1");
  EXPECT_EQ(v.frameRate.num, 30000);
  EXPECT_EQ(v.frameRate.den, 1001);
  ASSERT_EQ(v.frames.size(), std::size_t(kFrames));
  for (int f = 0; f < kFrames; ++f)  // lossless: the PNG frames exactly
    EXPECT_EQ(v.frames[std::size_t(f)].rgb, test::ReadImage(Work("png") / Frame("f.", f)).bytes)
        << "frame " << f;

  const test::VideoReadBack h = test::ReadVideo(Work("clip.mp4"));
  EXPECT_EQ(h.codec, "h264");
  EXPECT_EQ(h.pixelFormat, "yuv420p");
  EXPECT_EQ(h.width, 34);  // odd sides padded
  EXPECT_EQ(h.height, 26);
  EXPECT_EQ(h.frames.size(), std::size_t(kFrames));
  EXPECT_EQ(h.streamDuration * h.timeBase.num * 30000,
            std::int64_t(kFrames) * 1001 * h.timeBase.den);

  // Every other frame: half the frame rate, the same length in seconds.
  ASSERT_EQ(Run({"render", "clip.yaml", "--frames", "0-5:2", "-o", "half.mkv", "-q"}).code, 0);
  const test::VideoReadBack half = test::ReadVideo(Work("half.mkv"));
  EXPECT_EQ(half.frames.size(), 3u);
  EXPECT_EQ(half.frameRate.num, 15000);
  EXPECT_EQ(half.frameRate.den, 1001);
  EXPECT_EQ(half.frames[1].rgb, test::ReadImage(Work("png/f.0002.png")).bytes);
}

TEST_F(Sequence, VideoIsCreatedWholeOrNotAtAll) {
  WriteText(Work("blocker"), "x");
  const Result r = Run({"render", "clip.yaml", "-o", "blocker/v.mkv"});
  EXPECT_EQ(r.code, 4);
  EXPECT_TRUE(Contains(r.err, "blocker/v.mkv")) << r.err;
  WriteText(Work("v.mkv"), "an earlier video");
  std::filesystem::create_directory(Work("v.mp4"));  // the final rename fails
  const Result dir = Run({"render", "clip.yaml", "-o", "v.mp4", "--preset", "ultrafast"});
  EXPECT_EQ(dir.code, 4);
  EXPECT_TRUE(Contains(dir.err, "v.mp4")) << dir.err;
  const Result kept = Run({"render", "clip.yaml", "-o", "v.mkv", "--skip-existing"});
  EXPECT_EQ(kept.code, 0) << kept.err;
  EXPECT_EQ(kept.out, "kept v.mkv\n");
  EXPECT_EQ(ReadText(Work("v.mkv")), "an earlier video");
  EXPECT_EQ(WorkNames(),
            (Names{"blocker", "changed.yaml", "clip.yaml", "scene.yaml", "v.mkv", "v.mp4"}));
}

TEST_F(Sequence, EncodeAssemblesExistingFrames) {
  ASSERT_EQ(Run({"render", "clip.yaml", "-o", "frames/frame.####.png", "-q"}).code, 0);
  const Result r = Run({"encode", "frames/frame.####.png", "-o", "e.mkv", "--fps", "29.97"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "wrote e.mkv\n")) << r.out;
  const test::VideoReadBack v = test::ReadVideo(Work("e.mkv"));
  EXPECT_EQ(v.frameRate.num, 2997);
  EXPECT_EQ(v.frameRate.den, 100);
  ASSERT_EQ(v.frames.size(), std::size_t(kFrames));
  for (int f = 0; f < kFrames; ++f)
    EXPECT_EQ(v.frames[std::size_t(f)].rgb,
              test::ReadImage(Work("frames") / Frame("frame.", f)).bytes);

  ASSERT_EQ(Run({"encode", "frames/frame.####.png", "--frames", "2-4", "-o", "part.mp4", "-q",
                 "--preset", "ultrafast"})
                .code,
            0);
  EXPECT_EQ(test::ReadVideo(Work("part.mp4")).frames.size(), 3u);
  EXPECT_EQ(test::ReadVideo(Work("part.mp4")).frameRate.num, 24);  // the default --fps

  std::filesystem::remove(Work("frames/frame.0003.png"));
  const Result gap = Run({"encode", "frames/frame.####.png", "-o", "gap.mkv"});
  EXPECT_EQ(gap.code, 4);
  EXPECT_TRUE(Contains(gap.err, "frames/frame.0003.png")) << gap.err;
  const Result missing = Run({"encode", "frames/frame.####.png", "--frames", "0-9", "-o", "m.mkv"});
  EXPECT_EQ(missing.code, 4);
  EXPECT_TRUE(Contains(missing.err, "frames/frame.0003.png")) << missing.err;
  EXPECT_EQ(Run({"encode", "nothing.####.png", "-o", "n.mkv"}).code, 4);
  EXPECT_EQ(Run({"encode", "frames/frame.0000.png", "-o", "n.mkv"}).code, 2);  // no pattern
  EXPECT_EQ(Run({"encode", "frames/frame.####.png", "-o", "n.png"}).code, 2);
  EXPECT_EQ(Run({"encode", "frames/frame.####.png", "-o", "n.mkv", "--fps", "0"}).code, 2);
  EXPECT_EQ(Run({"encode", "frames/frame.####.png"}).code, 2);  // no -o
  EXPECT_EQ(WorkNames(),
            (Names{"changed.yaml", "clip.yaml", "e.mkv", "frames", "part.mp4", "scene.yaml"}));
}

TEST_F(Sequence, CheckPassesOnAFreshRenderAndFailsWithStatus5OnAChange) {
  ASSERT_EQ(
      Run({"render", "clip.yaml", "-o", "ref/f.####.png", "--hash", "ref/clip.framemd5", "-q"})
          .code,
      0);
  const Result ok = Run({"check", "clip.yaml", "--against", "ref/clip.framemd5", "--threads", "1",
                         "--tile", "5", "-q"});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.out, "check: 6 frames match ref/clip.framemd5\n");
  const Result some =
      Run({"check", "clip.yaml", "--against", "ref/clip.framemd5", "--frames", "2-3", "-q"});
  EXPECT_EQ(some.code, 0) << some.err;
  EXPECT_EQ(some.out, "check: 2 frames match ref/clip.framemd5\n");

  const Result bare = Run({"check", "changed.yaml", "--against", "ref/clip.framemd5", "-q"});
  EXPECT_EQ(bare.code, 5) << bare.err;
  EXPECT_TRUE(Contains(bare.out, "frame 0 differs: md5 ")) << bare.out;
  EXPECT_TRUE(Contains(bare.out,
                       "check: 6 of 6 frames differ from ref/clip.framemd5; the first "
                       "is frame 0\n"))
      << bare.out;
  EXPECT_TRUE(Contains(bare.out, "--reference-frames")) << bare.out;
  EXPECT_FALSE(std::filesystem::exists(Work("ref/clip.diff.png")));

  const Result full = Run({"check", "changed.yaml", "--against", "ref/clip.framemd5", "--frames",
                           "1-2", "--reference-frames", "ref/f.####.png", "-q"});
  EXPECT_EQ(full.code, 5) << full.err;
  EXPECT_TRUE(Contains(full.out, "frame 1 differs: md5 ")) << full.out;
  EXPECT_TRUE(Contains(full.out, "  max abs difference ")) << full.out;
  EXPECT_TRUE(Contains(full.out, " of 255, PSNR ")) << full.out;
  EXPECT_TRUE(Contains(full.out, " dB against ref/f.0001.png\n")) << full.out;
  EXPECT_TRUE(Contains(full.out, "the first is frame 1\n")) << full.out;
  const test::ReadBack diff = test::ReadImage(Work("ref/clip.diff.png"));  // beside the reference
  EXPECT_EQ(diff.spec.width, 32);
  EXPECT_EQ(diff.spec.height, 24);
  EXPECT_EQ(*std::max_element(diff.bytes.begin(), diff.bytes.end()), 255);

  ASSERT_EQ(Run({"check", "changed.yaml", "--against", "ref/clip.framemd5", "--reference-frames",
                 "ref/f.####.png", "--diff", "d/first.png", "-q"})
                .code,
            5);
  EXPECT_TRUE(std::filesystem::exists(Work("d/first.png")));

  // Bad requests: a frame the reference lacks, no reference, a reference that is not one.
  EXPECT_EQ(Run({"check", "clip.yaml", "--against", "ref/clip.framemd5", "--frames", "0-6"}).code,
            2);
  ASSERT_EQ(Run({"render", "clip.yaml", "--frames", "0-1", "--hash", "two.framemd5"}).code, 0);
  EXPECT_EQ(Run({"check", "clip.yaml", "--against", "two.framemd5", "--frames", "1-2"}).code, 2);
  EXPECT_EQ(Run({"check", "clip.yaml"}).code, 2);
  EXPECT_EQ(Run({"check", "clip.yaml", "--against", "clip.yaml"}).code, 4);
  EXPECT_EQ(Run({"check", "clip.yaml", "--against", "missing.framemd5"}).code, 4);
  // Another size than the reference's: every frame differs, nothing is rendered.
  const Result size =
      Run({"check", "clip.yaml", "--against", "ref/clip.framemd5", "--size", "16x12"});
  EXPECT_EQ(size.code, 5);
  EXPECT_TRUE(Contains(size.out, "16x12")) << size.out;
}

TEST_F(Sequence, SheetSizeFollowsTheLayout) {
  const Result r = Run({"sheet", "clip.yaml", "-o", "s.png", "--cols", "4"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "wrote s.png\n")) << r.out;
  test::ReadBack s = test::ReadImage(Work("s.png"));
  EXPECT_EQ(s.spec.width, 4 * 32 + 5 * 4);         // 4 columns of 32, 5 gaps of 4
  EXPECT_EQ(s.spec.height, 2 * (24 + 9) + 3 * 4);  // 2 rows of thumbnail and label
  ASSERT_EQ(Run({"sheet", "clip.yaml", "--every", "2", "--size", "20x10", "-q"}).code, 0);
  s = test::ReadImage(Work("clip.sheet.png"));  // the default name
  EXPECT_EQ(s.spec.width, 3 * 20 + 4 * 4);      // frames 0, 2, 4 in one row
  EXPECT_EQ(s.spec.height, 10 + 9 + 2 * 4);
  EXPECT_EQ(Run({"sheet", "clip.yaml", "-o", "s.exr"}).code, 2);
  EXPECT_EQ(Run({"sheet", "clip.yaml", "--every", "0"}).code, 2);
}

TEST_F(Sequence, InterruptKeepsTheFramesWrittenAndNothingElse) {
  const pid_t pid = Spawn({"render", "clip.yaml", "--size", "800x600", "--threads", "1", "-o",
                           "out/f.####.png", "--hash", "out/h.framemd5", "-q"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(Work("out/f.0000.png")) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  const Names left = WorkNames("out");
  EXPECT_EQ(WEXITSTATUS(status), 130) << "the render ended before the interrupt";
  EXPECT_EQ(ReadText(dir / "stderr"), "freemorph: cancelled\n");
  ASSERT_FALSE(left.empty());
  for (const std::string& name : left) {
    EXPECT_NE(name[0], '.') << "temporary file left: " << name;
    EXPECT_NE(name, "h.framemd5");  // the hash is written only for a complete run
  }
}

TEST_F(Sequence, HelpNamesEveryCommand) {
  const Result r = Run({"--help"});
  for (const char* c : {"render CLIP", "encode PATTERN", "check CLIP", "sheet CLIP", "  5  "})
    EXPECT_TRUE(Contains(r.out, c)) << c;
  for (const char* c : {"encode", "check", "sheet"}) {
    const Result h = Run({"help", c});
    EXPECT_EQ(h.code, 0);
    EXPECT_TRUE(Contains(h.out, std::string("usage: freemorph ") + c)) << h.out;
  }
  EXPECT_TRUE(Contains(Run({"render", "--help"}).out, "--skip-existing"));
}

}  // namespace
}  // namespace fm
