#include "tools/freemorph/device.h"

#include "render_cuda/cuda_renderer.h"

namespace fm::cli {

FrameBuffers RenderOn(Device device, const SceneData& scene, const RenderSettings& settings,
                      const RenderControl& control) {
  if (device == Device::Cuda) return RenderFrameCuda(scene, settings, control);
  return RenderFrame(scene, settings, control);
}

}  // namespace fm::cli
