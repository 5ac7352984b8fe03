// --device: cpu renders as before; cuda without a usable device exits 6 and writes nothing.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fm::test
