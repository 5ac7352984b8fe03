// --device: cpu renders as before; cuda without a usable device exits 6 and writes nothing; on a
// device, sequences, videos and resumed sequences give the frames of single renders.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "render_cuda/cuda_renderer.h"

namespace fm::test {
namespace {

class CliDevice : public CliRunner {};

TEST_F(CliDevice, CudaWithoutADeviceExitsSixAndWritesNothing) {
  if (CudaAvailable()) GTEST_SKIP() << "a CUDA device is present: " << CudaDeviceDescription();
  const std::string clip = std::string(FM_SOURCE_DIR) + "/clips/default.yaml";
  for (const char* command : {"render", "sheet"}) {
    const Result r = Run({command, clip, "--device", "cuda", "--size", "16x9", "-o", "out.png"});
    EXPECT_EQ(r.code, 6) << command << ": " << r.err;
    EXPECT_NE(r.err.find("no CUDA device"), std::string::npos) << r.err;
    EXPECT_TRUE(WorkNames().empty()) << command;
  }
}

TEST_F(CliDevice, CpuIsTheDefaultAndAnUnknownDeviceIsAUsageError) {
  const std::string clip = std::string(FM_SOURCE_DIR) + "/clips/default.yaml";
  const Result cpu = Run({"render", clip, "--device", "cpu", "--size", "16x9", "--md5", "-q"});
  const Result plain = Run({"render", clip, "--size", "16x9", "--md5", "-q"});
  ASSERT_EQ(cpu.code, 0) << cpu.err;
  EXPECT_EQ(cpu.out, plain.out);  // the same frame, to the bit
  const Result bad = Run({"render", clip, "--device", "gpu", "--size", "16x9"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--device: 'gpu' is not cpu or cuda"), std::string::npos) << bad.err;
}

// A sequence on the device queues each frame while the one before is written; a video and a
// --skip-existing resume go the same way, passing over the kept frames.
TEST_F(CliDevice, CudaSequencesAndVideosGiveTheFramesOfSingleRenders) {
  if (!CudaAvailable())
    GTEST_SKIP() << CudaDeviceDescription() << "; sequences on the device are not checked here";
  const std::string clip = std::string(FM_SOURCE_DIR) + "/clips/move_perturbation.yaml";
  auto render = [&](const std::vector<std::string>& args) {
    std::vector<std::string> line = {"render", clip, "--device", "cuda", "--size", "32x18", "-q"};
    line.insert(line.end(), args.begin(), args.end());
    const Result r = Run(line);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0;
  };
  auto frame = [](const std::string& folder, int f) {
    return folder + "/f.000" + std::to_string(f) + ".png";
  };
  ASSERT_TRUE(render({"--frames", "0-5", "-o", "seq/f.####.png", "--hash", "seq.framemd5"}));
  ASSERT_TRUE(render({"--frames", "0-5", "-o", "v.mkv", "--hash", "v.framemd5"}));
  for (int f = 0; f <= 5; ++f) {
    ASSERT_TRUE(render({"--frames", std::to_string(f), "-o", "one/f.####.png"}));
    EXPECT_EQ(ReadText(Work(frame("seq", f))), ReadText(Work(frame("one", f)))) << "frame " << f;
  }
  EXPECT_EQ(ReadText(Work("seq.framemd5")), ReadText(Work("v.framemd5")));

  std::filesystem::remove(Work(frame("seq", 1)));
  std::filesystem::remove(Work(frame("seq", 4)));
  ASSERT_TRUE(render({"--frames", "0-5", "-o", "seq/f.####.png", "--skip-existing", "--hash",
                      "resumed.framemd5"}));
  for (int f : {1, 4})
    EXPECT_EQ(ReadText(Work(frame("seq", f))), ReadText(Work(frame("one", f)))) << "frame " << f;
  EXPECT_EQ(ReadText(Work("seq.framemd5")), ReadText(Work("resumed.framemd5")));
}

}  // namespace
}  // namespace fm::test
