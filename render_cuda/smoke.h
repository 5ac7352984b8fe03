#pragma once
// Build smoke test of the shared kernel: core's per-pixel code compiled by nvcc and launched over
// a small image. The full CUDA backend (streams, pinned buffers, every output) builds on this.
#include <string>
#include <vector>

#include "core/intersect.h"
#include "core/scene.h"

namespace fm {

// Number of CUDA devices usable here; 0 without a driver or a device.
int CudaDeviceCount();

// Renders the scene at its own size on device 0 and returns each pixel's depth (inf for a
// miss). Throws CudaError (as std::runtime_error with file and line) on failure.
std::vector<double> RenderDepthOnDevice(const SceneData& scene, const TraceSettings& trace);

}  // namespace fm
