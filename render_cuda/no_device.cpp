// The CUDA renderer's functions in a build without the CUDA backend: every caller links the same
// API and learns at run time, as NoDevice, that no device can render.
#include "core/error.h"
#include "render_cuda/cuda_renderer.h"

namespace fm {
namespace {

constexpr char kNoBackend[] = "no CUDA device: this build has no CUDA backend (FM_ENABLE_CUDA)";

}  // namespace

bool CudaAvailable() { return false; }

std::string CudaDeviceDescription() { return kNoBackend; }

FrameBuffers RenderFrameCuda(const SceneData&, const RenderSettings&, const RenderControl&) {
  throw NoDevice(kNoBackend);
}

struct CudaSequence::Impl {};

CudaSequence::CudaSequence(const RenderSettings&) { throw NoDevice(kNoBackend); }
CudaSequence::~CudaSequence() = default;
void CudaSequence::Submit(const SceneData&) { throw NoDevice(kNoBackend); }
FrameBuffers CudaSequence::Wait(RenderStats*, double*) { throw NoDevice(kNoBackend); }
int CudaSequence::Pending() const { return 0; }

}  // namespace fm
