#pragma once
// Where a frame renders: the CPU renderer or the CUDA one, which take the same settings and give
// the same outputs. A build or a machine without CUDA answers `cuda` with NoDevice.
#include <array>

#include "render_cpu/renderer.h"
#include "tools/freemorph/setting_names.h"

namespace fm::cli {

enum class Device { Cpu, Cuda };

inline constexpr std::array<Named<Device>, 2> kDeviceNames = {
    {{"cpu", Device::Cpu}, {"cuda", Device::Cuda}}};

FrameBuffers RenderOn(Device device, const SceneData& scene, const RenderSettings& settings,
                      const RenderControl& control);

}  // namespace fm::cli
