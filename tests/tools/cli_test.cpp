// Runs the built freemorph command on scenes written to a temporary directory and checks exit
// codes, output and which files appear.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/cli_runner.h"
#include "tests/tools/read_image.h"
#include "tests/tools/temp_dir.h"
#include "tools/io/frame_hash.h"

namespace fm {
namespace {

using test::Names;
using test::ReadText;
using test::WriteText;

const char kGoodScene[] =
    "format: 1\n"
    "objects:\n"
    "  - freeform:\n"
    "      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]\n";

// Two problems: an unknown key on line 2, a base with nine coefficients on line 5.
const char kBadScene[] =
    "format: 1\n"
    "no_such_key: 3\n"
    "objects:\n"
    "  - freeform:\n"
    "      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0]\n";

using test::Contains;
using test::Result;

class Cli : public test::CliRunner {
 protected:
  void SetUp() override {
    CliRunner::SetUp();
    WriteText(Work("good.yaml"), kGoodScene);
    WriteText(Work("bad.yaml"), kBadScene);
  }
};

std::vector<std::string> ChannelNames(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return {};
  return in->spec().channelnames;
}

TEST_F(Cli, NoArgumentsIsAUsageError) {
  const Result r = Run({});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(Contains(r.err, "missing command")) << r.err;
}

TEST_F(Cli, UnknownCommandIsAUsageError) {
  EXPECT_EQ(Run({"paint", "good.yaml"}).code, 2);
  EXPECT_EQ(Run({"--frobnicate"}).code, 2);
}

TEST_F(Cli, UnknownFlagIsAUsageErrorAndWritesNothing) {
  const Result r = Run({"render", "good.yaml", "--bogus"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(Contains(r.err, "--bogus")) << r.err;
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml"}));
}

TEST_F(Cli, BadValuesAreUsageErrors) {
  const std::vector<std::vector<std::string>> cases = {{"--size", "0x5"},
                                                       {"--size", "32"},
                                                       {"--size", "32x-1"},
                                                       {"--size", "x"},
                                                       {"--threads", "-1"},
                                                       {"--threads", "two"},
                                                       {"--tile", "0"},
                                                       {"--steps", "0"},
                                                       {"--bisections", "-1"},
                                                       {"--method", "fast"},
                                                       {"--precision", "half"},
                                                       {"-o", "out.bmp"},
                                                       {"--aov", "aov.png"},
                                                       {"-o", "same.exr", "--aov", "same.exr"},
                                                       {"--md5=yes"},
                                                       {"--size"},
                                                       {"--steps", "1", "--steps", "2"},
                                                       {"bad.yaml"}};
  for (const std::vector<std::string>& extra : cases) {
    std::vector<std::string> args = {"render", "good.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = Run(args);
    EXPECT_EQ(r.code, 2) << extra.front() << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(Run({"render"}).code, 2);
  EXPECT_EQ(Run({"validate"}).code, 2);
  EXPECT_EQ(Run({"info", "good.yaml", "--size", "4x4"}).code, 2);
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml"}));
}

TEST_F(Cli, InvalidSceneReportsEveryProblemAndWritesNothing) {
  const Result r = Run({"render", "bad.yaml", "-o", "out.png", "--aov", "out.exr"});
  EXPECT_EQ(r.code, 3);
  EXPECT_TRUE(Contains(r.err, "bad.yaml:2:")) << r.err;
  EXPECT_TRUE(Contains(r.err, "bad.yaml:5:")) << r.err;
  EXPECT_TRUE(Contains(r.err, "no_such_key")) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml"}));
}

TEST_F(Cli, FailedRunLeavesAnExistingOutputByteIdentical) {
  WriteText(Work("out.png"), "an earlier image");
  EXPECT_EQ(Run({"render", "bad.yaml", "-o", "out.png"}).code, 3);
  EXPECT_EQ(Run({"render", "good.yaml", "-o", "out.png", "--size", "0x5"}).code, 2);
  EXPECT_EQ(ReadText(Work("out.png")), "an earlier image");
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml", "out.png"}));
}

TEST_F(Cli, MissingSceneFileIsAnIoError) {
  const Result r = Run({"render", "missing.yaml", "-o", "out.png"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(Contains(r.err, "missing.yaml")) << r.err;
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml"}));
}

TEST_F(Cli, UnwritableOutputIsAnIoError) {
  WriteText(Work("blocker"), "x");
  const Result r = Run({"render", "good.yaml", "-o", "blocker/out.png", "--size", "8x6"});
  EXPECT_EQ(r.code, 4);
  EXPECT_TRUE(Contains(r.err, "blocker/out.png")) << r.err;
  EXPECT_EQ(ReadText(Work("blocker")), "x");
}

TEST_F(Cli, RendersAPngOfTheRequestedSize) {
  const Result r = Run({"render", "good.yaml", "-o", "out.png", "--size", "32x24"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote out.png\n");
  const test::ReadBack img = test::ReadImage(Work("out.png"));
  EXPECT_EQ(img.spec.width, 32);
  EXPECT_EQ(img.spec.height, 24);
  EXPECT_EQ(img.spec.nchannels, 3);
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml", "out.png"}));
}

TEST_F(Cli, DefaultOutputIsTheSceneStemInTheWorkingDirectory) {
  const Result r = Run({"render", "good.yaml", "--size", "8x6", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(test::ReadImage(Work("good.png")).spec.width, 8);
}

TEST_F(Cli, Md5IsTheHashOfTheWrittenPixels) {
  const Result r = Run({"render", "good.yaml", "--size", "16x12", "-o", "a.png", "--md5", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const test::ReadBack img = test::ReadImage(Work("a.png"));
  EXPECT_EQ(r.out, "md5 " + Md5Hex(img.bytes.data(), img.bytes.size()) + "\n");
}

TEST_F(Cli, SameFrameWhateverThreadsAndTiles) {
  const Result a = Run({"render", "good.yaml", "--size", "20x10", "-o", "a.png", "--md5",
                        "--threads", "1", "--tile", "3"});
  const Result b = Run({"render", "good.yaml", "--size", "20x10", "-o", "b.png", "--md5",
                        "--threads=2", "--tile=64"});
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out.substr(a.out.find("md5 ")), b.out.substr(b.out.find("md5 ")));
}

TEST_F(Cli, MarchAndFloatRender) {
  const Result r = Run({"render", "good.yaml", "--size", "8x6", "-o", "m.png", "--method", "march",
                        "--steps", "64", "--bisections", "10", "--precision", "float"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::ReadImage(Work("m.png")).spec.height, 6);
}

TEST_F(Cli, AovWritesBothFilesWithDepthAndNormal) {
  const Result r =
      Run({"render", "good.yaml", "--size", "8x6", "-o", "img/a.png", "--aov", "img/a.exr"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote img/a.png\nwrote img/a.exr\n");
  EXPECT_EQ(ChannelNames(Work("img/a.exr")), (Names{"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z"}));
  EXPECT_EQ(dir.Names("work/img"), (Names{"a.exr", "a.png"}));
}

TEST_F(Cli, AovAloneWritesNoBeauty) {
  const Result r = Run({"render", "good.yaml", "--size", "8x6", "--aov", "only.exr"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote only.exr\n");
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml", "only.exr"}));
}

// The temporary files appear once the scene is loaded and the handler installed, before the
// render starts: the moment to press Ctrl-C.
TEST_F(Cli, InterruptCancelsWithStatus130AndWritesNothing) {
  WriteText(Work("big.png"), "an earlier image");
  std::vector<std::string> args = {
      "render", Work("good.yaml").string(), "-q", "--size", "2000x1500", "--threads", "1"};
  args.insert(args.end(), {"-o", Work("big.png").string(), "--aov", Work("big.exr").string()});
  const pid_t pid = Spawn(args);
  ASSERT_FALSE(HasFailure()) << "the command did not start";

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (WorkNames().size() < 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(WorkNames().size(), 5u) << "no temporary files appeared";
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(ReadText(dir / "stderr"), "freemorph: cancelled\n");
  EXPECT_EQ(ReadText(Work("big.png")), "an earlier image");
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "big.png", "good.yaml"}));
}

TEST_F(Cli, ValidateGoodAndBad) {
  const Result good = Run({"validate", "good.yaml"});
  EXPECT_EQ(good.code, 0) << good.err;
  EXPECT_EQ(good.out, "good.yaml: ok\n");
  const Result bad = Run({"validate", "bad.yaml"});
  EXPECT_EQ(bad.code, 3);
  EXPECT_EQ(bad.out, "");
  EXPECT_TRUE(Contains(bad.err, "bad.yaml:2:")) << bad.err;
  EXPECT_TRUE(Contains(bad.err, "bad.yaml:5:")) << bad.err;
}

TEST_F(Cli, InfoDescribesTheScene) {
  const Result r = Run({"info", "good.yaml"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "scene: good.yaml\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "image: ")) << r.out;
  EXPECT_TRUE(Contains(r.out, "camera: ")) << r.out;
  EXPECT_TRUE(Contains(r.out, "objects: 1\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "0 perturbations, 10 coefficients, bounds ")) << r.out;
  const std::string sizeLine = "description: " + std::to_string(sizeof kGoodScene - 1) +
                               " bytes of scene file, 10 coefficients, 80 bytes as doubles\n";
  EXPECT_TRUE(Contains(r.out, sizeLine)) << r.out;
  EXPECT_EQ(Run({"info", "bad.yaml"}).code, 3);
}

TEST_F(Cli, InfoListsMorphsAndTrees) {
  WriteText(Work("tree.yaml"), R"(format: 1
objects:
  - name: a
    visible: false
    freeform: {base: {shape: sphere, radius: 1}}
  - name: b
    visible: false
    freeform:
      base: {shape: sphere, center: [1, 0, 0], radius: 1}
      perturbations: [{shape: sphere, center: [1.5, 0, 0], radius: 0.3, factor: 2}]
  - name: m
    morph: {from: a, to: b, s: 0.25}
  - name: t
    tree:
      blend: smooth_union
      k: 0.5
      of: [{object: a}, {union: [{object: b}, {object: a}]}]
)");
  const Result r = Run({"info", "tree.yaml"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "objects: 0\nmorphs: 1\n")) << r.out;
  EXPECT_TRUE(Contains(r.out, "  [0] m: s 0.25, 0 + 1 perturbations, 30 coefficients\n")) << r.out;
  // Leaves a, b, a: 10 + 20 + 10 coefficients; the operators in postfix order of appearance.
  EXPECT_TRUE(Contains(r.out, "trees: 1\n  [0] t: 3 leaves, 1 perturbation, 1 union, "
                              "1 smooth_union, 40 coefficients, bounds "))
      << r.out;
  EXPECT_TRUE(Contains(r.out, " of scene file, 70 coefficients, 560 bytes as doubles\n")) << r.out;
}

TEST_F(Cli, HelpAndVersion) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--help"}, {"-h"}, {"help"}}) {
    const Result r = Run(args);
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(Contains(r.out, "freemorph render SCENE")) << r.out;
    EXPECT_TRUE(Contains(r.out, "130")) << r.out;
  }
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"render", "--help"}, {"help", "render"}, {"render", "good.yaml", "--bogus", "-h"}}) {
    const Result r = Run(args);
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(Contains(r.out, "--aov PATH")) << r.out;
  }
  EXPECT_TRUE(Contains(Run({"validate", "--help"}).out, "usage: freemorph validate"));
  EXPECT_TRUE(Contains(Run({"help", "info"}).out, "usage: freemorph info"));
  EXPECT_EQ(Run({"help", "paint"}).code, 2);

  const Result v = Run({"--version"});
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("freemorph ", 0), 0u) << v.out;
  EXPECT_TRUE(Contains(v.out, "OpenImageIO ")) << v.out;
  EXPECT_TRUE(Contains(v.out, "libavcodec ")) << v.out;
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml"}));
}

}  // namespace
}  // namespace fm
