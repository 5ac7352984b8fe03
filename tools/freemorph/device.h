#pragma once
// Where frames render: the CPU renderer or the CUDA one, which take the same settings and give
// the same outputs. A build or a machine without CUDA answers `cuda` with NoDevice.
#include <array>
#include <functional>
#include <memory>

#include "core/scene.h"
#include "render_cpu/renderer.h"
#include "tools/freemorph/setting_names.h"

namespace fm {
class CudaSequence;
}  // namespace fm

namespace fm::cli {

enum class Device { Cpu, Cuda };

inline constexpr std::array<Named<Device>, 2> kDeviceNames = {
    {{"cpu", Device::Cpu}, {"cuda", Device::Cuda}}};

// A frame as FrameSource gives it: the scene `sceneAt` made for it, and what it rendered.
struct RenderedFrame {
  SceneData scene;
  FrameBuffers buffers;
};

// The frames of a list of `count`, rendered on `device`, asked for by index in increasing order;
// the caller may pass over an index, as long as `renders` says so. On the CPU a frame renders
// when it is asked for. On CUDA the next index `renders` accepts is queued on the device before
// the frame asked for is waited on and returned (CudaSequence), so the device renders it while
// the caller writes this one and builds the scene of the one after. Either way the frames are
// those of one render per frame.
class FrameSource {
 public:
  // `sceneAt(index)` is the scene of a frame, called once for each index rendered, in
  // increasing order, on the thread that calls Render. `renders(index)` is whether the caller
  // will ask for that index; null means every one. On CUDA it is asked ahead of the caller.
  FrameSource(Device device, const RenderSettings& settings, int count,
              std::function<SceneData(int index)> sceneAt,
              std::function<bool(int index)> renders = nullptr);
  ~FrameSource();
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  // The frame at `index`, with `control` as RenderFrame takes it; on CUDA `control.cancel` is
  // checked before each frame is queued and `control.progress` called once, with (1, 1), when the
  // frame is done. Throws what RenderFrame, CudaSequence and `sceneAt` throw; NoDevice comes with
  // the first frame asked for.
  RenderedFrame Render(int index, const RenderControl& control);

 private:
  // The first index after `index` that the caller will ask for, or -1.
  int NextIndex(int index) const;

  Device device_;
  RenderSettings settings_;
  int count_;
  std::function<SceneData(int)> sceneAt_;
  std::function<bool(int)> renders_;
  std::unique_ptr<CudaSequence> sequence_;  // made with the first frame asked for on CUDA
  int queuedIndex_ = -1;                    // the frame queued ahead on the device, if any
  SceneData queuedScene_;
};

}  // namespace fm::cli
