// freemorph render on a textured clip: a chunked render gives the frames of a whole one, bit for
// bit, whatever the thread count, and on the CUDA device too; the AOV file carries U and V;
// `--device cuda` without a device is answered as for any scene; a texture that cannot be read
// is reported at its key with the file's name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "render_cuda/cuda_renderer.h"
#include "tests/tools/cli_runner.h"
#include "tests/tools/read_image.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

using test::Contains;
using test::ReadText;
using test::Result;
using test::WriteText;

// A ball whose bump slides over it while the texture sticks and jitters: every frame's samples
// depend on all the frames before it.
const char kClip[] = R"(format: 1
image: {width: 48, height: 36}
camera: {position: [0, 0, 3.2]}
objects:
  - name: ball
    freeform:
      base: {shape: sphere, radius: 0.8}
      perturbations:
        - {name: bump, shape: sphere, center: [0.6, 0.2, 0.3], radius: 0.4, factor: 3}
    texture:
      chart: spherical
      axis: [0, 1, 0]
      checker: {checks: 6, colors: [[1, 0.2, 0.1], [0.1, 0.3, 1]]}
      spacing: 0.08
      fields: [{type: stick}, {type: jitter, amplitude: 0.004, scale: 0.3, seed: 5}]
timeline:
  frames: [0, 5]
  tracks:
    - target: objects.ball.freeform.perturbations.bump.center
      keys: [{frame: 0, value: [0.6, 0.2, 0.3]}, {frame: 5, value: [-0.2, 0.5, 0.6]}]
)";

class Texture : public test::CliRunner {
 protected:
  void SetUp() override {
    CliRunner::SetUp();
    WriteText(Work("ball.yaml"), kClip);
  }
  std::string Bytes(const std::string& name) const { return ReadText(Work(name)); }

  // Frames 0-5 whole, in the chunks 0-2 and 3-5 and frame 5 alone, on `device` at 2, 1, 3 and
  // the default number of threads, must give the same PNG files; the texture moves, so frames 0
  // and 5 differ.
  void ExpectChunksEqualTheWhole(const std::string& device) const {
    const std::vector<std::vector<std::string>> runs = {
        {"-o", "whole/f.####.png", "--threads", "2"},
        {"--frames", "0-2", "-o", "chunk/f.####.png", "--threads", "1"},
        {"--frames", "3-5", "-o", "chunk/f.####.png", "--threads", "3"},
        {"--frames", "5", "-o", "alone.png"}};
    for (const std::vector<std::string>& run : runs) {
      std::vector<std::string> args = {"render", "ball.yaml", "--device", device, "-q"};
      args.insert(args.end(), run.begin(), run.end());
      const Result r = Run(args);
      ASSERT_EQ(r.code, 0) << device << ": " << r.err;
    }
    for (int f = 0; f <= 5; ++f) {
      const std::string name = "f.000" + std::to_string(f) + ".png";
      EXPECT_EQ(Bytes("whole/" + name), Bytes("chunk/" + name)) << device << " " << name;
    }
    EXPECT_EQ(Bytes("whole/f.0005.png"), Bytes("alone.png")) << device;
    EXPECT_NE(Bytes("whole/f.0000.png"), Bytes("whole/f.0005.png")) << device;
  }
};

TEST_F(Texture, ChunkedRendersGiveTheFramesOfAWholeOneAtAnyThreadCount) {
  ExpectChunksEqualTheWhole("cpu");
}

// On the device, the whole render and the chunks queue each frame while the one before is
// written; the frame alone renders by itself.
TEST_F(Texture, ChunkedRendersGiveTheFramesOfAWholeOneOnTheDevice) {
  if (!CudaAvailable())
    GTEST_SKIP() << CudaDeviceDescription() << "; textured frames on the device are not checked";
  ExpectChunksEqualTheWhole("cuda");
}

TEST_F(Texture, TheAovFileCarriesTextureCoordinates) {
  const Result r = Run({"render", "ball.yaml", "--frames", "0", "--aov", "aov.exr", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const test::ReadBack exr = test::ReadImage(Work("aov.exr"));
  // OpenEXR keeps its own channel order, so channels are found by name.
  std::vector<std::string> names(exr.spec.channelnames.begin(), exr.spec.channelnames.end());
  auto channel = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : int(it - names.begin());
  };
  std::sort(names.begin(), names.end());
  const std::vector<std::string> expected = {"A",   "B",   "G", "N.X", "N.Y",
                                             "N.Z", "R",   "U", "V",   "Z"};
  ASSERT_EQ(names, expected);
  names.assign(exr.spec.channelnames.begin(), exr.spec.channelnames.end());
  const int uc = channel("U"), vc = channel("V");
  const int w = exr.spec.width, h = exr.spec.height, c = exr.spec.nchannels;
  auto at = [&](int i, int j, int k) { return exr.floats[(std::size_t(j) * w + i) * c + k]; };
  // The corner misses the ball: U, V are 0 there. The centre hits it: v is the polar angle from
  // +y over π, about 1/2 at the height of the camera, and u lies in [0, 1).
  EXPECT_EQ(at(0, 0, uc), 0.0f);
  EXPECT_EQ(at(0, 0, vc), 0.0f);
  const float u = at(w / 2, h / 2, uc), v = at(w / 2, h / 2, vc);
  EXPECT_GE(u, 0.0f);
  EXPECT_LT(u, 1.0f);
  EXPECT_NEAR(v, 0.5, 0.08);
}

TEST_F(Texture, CudaWithoutADeviceExitsSixAndWritesNothing) {
  if (CudaAvailable()) GTEST_SKIP() << "a CUDA device is present: " << CudaDeviceDescription();
  for (const char* frames : {"0", "0-5"}) {
    const Result r = Run({"render", "ball.yaml", "--frames", frames, "--device", "cuda", "-o",
                          "x.####.png", "--aov", "x.####.exr"});
    EXPECT_EQ(r.code, 6) << frames << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, "no CUDA device")) << r.err;
    EXPECT_EQ(WorkNames(), std::vector<std::string>{"ball.yaml"}) << frames;
  }
}

TEST_F(Texture, AnUnreadableImageIsReportedAtItsKeyWithTheFileName) {
  std::string clip = kClip;
  clip.replace(clip.find("checker: {checks: 6, colors: [[1, 0.2, 0.1], [0.1, 0.3, 1]]}"),
               std::string("checker: {checks: 6, colors: [[1, 0.2, 0.1], [0.1, 0.3, 1]]}").size(),
               "image: maps/missing.png");
  WriteText(Work("missing.yaml"), clip);
  const Result r = Run({"render", "missing.yaml", "-o", "out.####.png"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(Contains(r.err, "missing.yaml:13:")) << r.err;
  EXPECT_TRUE(Contains(r.err, "objects[0].texture.image")) << r.err;
  EXPECT_TRUE(Contains(r.err, "maps/missing.png")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(Work("out.0000.png")));
}

}  // namespace
}  // namespace fm
