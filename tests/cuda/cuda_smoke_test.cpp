// The shared kernel on a CUDA device against the CPU renderer. Skips when no device is present.
#include <gtest/gtest.h>

#include <cmath>

#include "../render/render_test_util.h"
#include "render_cpu/renderer.h"
#include "render_cuda/smoke.h"

namespace fm {
namespace {

TEST(CudaSmoke, DeviceDepthMatchesTheCpuOnEveryClip) {
  if (CudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device present; GPU parity not checked";
  for (const std::string& clip : test::ClipFiles()) {
    SceneData scene = test::LoadClip(clip);
    scene.width = 64;
    scene.height = 48;
    RenderSettings s;
    s.depth = true;
    const FrameBuffers cpu = RenderFrame(scene, s);
    const std::vector<double> gpu = RenderDepthOnDevice(scene, s.trace);
    ASSERT_EQ(gpu.size(), cpu.depth.size());
    for (std::size_t p = 0; p < gpu.size(); ++p) {
      ASSERT_EQ(std::isfinite(gpu[p]), std::isfinite(cpu.depth[p])) << clip << " pixel " << p;
      if (std::isfinite(gpu[p])) {
        EXPECT_NEAR(gpu[p], cpu.depth[p], 1e-5 * gpu[p]) << clip << " pixel " << p;
      }
    }
  }
}

}  // namespace
}  // namespace fm
