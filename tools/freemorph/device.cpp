#include "tools/freemorph/device.h"

#include "tools/freemorph/cli.h"
#include "render_cuda/cuda_renderer.h"

namespace fm::cli {

FrameBuffers RenderOn(Device device, const SceneData& scene, const RenderSettings& settings,
                      const RenderControl& control) {
  if (device == Device::Cuda) {
    if (!scene.textured.empty())
      throw UsageError("textured objects render on the CPU only: use --device cpu");
    return RenderFrameCuda(scene, settings, control);
  }
  return RenderFrame(scene, settings, control);
}

}  // namespace fm::cli
