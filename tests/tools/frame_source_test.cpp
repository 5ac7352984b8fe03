// FrameSource: which scenes it builds and when, on the CPU and on the CUDA device; the frames it
// gives are those of one render each. The device tests skip with a message without a device.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <vector>

#include "anim/clip.h"
#include "core/error.h"
#include "render_cuda/cuda_renderer.h"
#include "tools/freemorph/device.h"

namespace fm::cli {
namespace {

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Frames 0-3 of an animated clip, recording the index of every scene asked for.
class Frames {
 public:
  Frames() : clip_(LoadClipFile("clips/move_perturbation.yaml")) {
    settings.width = 40;
    settings.height = 24;
  }
  std::function<SceneData(int)> SceneAt() {
    return [this](int index) {
      asked.push_back(index);
      return Scene(index);
    };
  }
  SceneData Scene(int index) const { return clip_.SceneAt(double(clip_.Frames().first + index)); }

  RenderSettings settings;
  std::vector<int> asked;
  static constexpr int kCount = 4;

 private:
  Clip clip_;
};

TEST(FrameSource, CpuBuildsEachSceneWhenItsFrameIsAskedFor) {
  Frames frames;
  FrameSource source(Device::Cpu, frames.settings, Frames::kCount, frames.SceneAt(),
                     [](int index) { return index != 1; });
  const RenderedFrame first = source.Render(0, {});
  EXPECT_EQ(frames.asked, std::vector<int>{0});
  const RenderedFrame third = source.Render(2, {});
  EXPECT_EQ(frames.asked, (std::vector<int>{0, 2}));
  EXPECT_TRUE(SameBits(third.buffers.rgba, RenderFrame(frames.Scene(2), frames.settings).rgba));
  EXPECT_EQ(third.scene.objects.size(), frames.Scene(2).objects.size());
  EXPECT_TRUE(SameBits(first.buffers.rgba, RenderFrame(frames.Scene(0), frames.settings).rgba));
}

TEST(FrameSource, CudaWithoutADeviceIsNoDeviceBeforeAnySceneIsBuilt) {
  if (CudaAvailable()) GTEST_SKIP() << "a CUDA device is present: " << CudaDeviceDescription();
  Frames frames;
  FrameSource source(Device::Cuda, frames.settings, Frames::kCount, frames.SceneAt());
  EXPECT_THROW(source.Render(0, {}), NoDevice);
  EXPECT_TRUE(frames.asked.empty());
}

TEST(FrameSource, CudaIsCancelledBeforeAnythingIsQueued) {
  Frames frames;
  FrameSource source(Device::Cuda, frames.settings, Frames::kCount, frames.SceneAt());
  const std::atomic<bool> cancel{true};
  RenderControl control;
  control.cancel = &cancel;
  EXPECT_THROW(source.Render(0, control), Cancelled);
  EXPECT_TRUE(frames.asked.empty());
}

// The next frame the caller will ask for is queued before the current one is returned; a frame
// passed over is never built; one asked for out of the look-ahead's order still comes right.
TEST(FrameSource, CudaQueuesTheNextFrameItWillBeAskedFor) {
  if (!CudaAvailable())
    GTEST_SKIP() << CudaDeviceDescription() << "; the device's look-ahead is not checked here";
  Frames frames;
  {
    FrameSource source(Device::Cuda, frames.settings, Frames::kCount, frames.SceneAt(),
                       [](int index) { return index != 1; });
    const RenderedFrame first = source.Render(0, {});
    EXPECT_EQ(frames.asked, (std::vector<int>{0, 2}));
    EXPECT_TRUE(
        SameBits(first.buffers.rgba, RenderFrameCuda(frames.Scene(0), frames.settings).rgba));
    const RenderedFrame third = source.Render(2, {});
    EXPECT_EQ(frames.asked, (std::vector<int>{0, 2, 3}));
    EXPECT_TRUE(
        SameBits(third.buffers.rgba, RenderFrameCuda(frames.Scene(2), frames.settings).rgba));
    EXPECT_EQ(third.scene.objects.size(), frames.Scene(2).objects.size());
  }
  frames.asked.clear();
  FrameSource source(Device::Cuda, frames.settings, Frames::kCount, frames.SceneAt());
  source.Render(0, {});
  const RenderedFrame last = source.Render(3, {});  // 1 was queued instead: it is dropped
  EXPECT_EQ(frames.asked, (std::vector<int>{0, 1, 3}));
  EXPECT_TRUE(SameBits(last.buffers.rgba, RenderFrameCuda(frames.Scene(3), frames.settings).rgba));
}

}  // namespace
}  // namespace fm::cli
