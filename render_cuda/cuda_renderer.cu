// The CUDA launcher: a frame is one upload of the flat scene, three kernels over core's code
// (prune every cell, select every subcell's objects, render every pixel) and one copy back, all
// queued on the slot's stream. No formula lives here: every decision and every pixel is the
// FM_CPU_GPU code the CPU renderer runs, the buffers' layouts and each thread's work are
// launch_plan.h's, and a textured frame gets the CPU renderer's texture pass on the host once it
// is back.
#include <cuda_runtime.h>

#include <string>
#include <utility>

#include "core/error.h"
#include "render_cuda/cuda_renderer.h"
#include "render_cuda/launch_plan.h"

namespace fm {
namespace {

void Check(cudaError_t status, const char* file, int line) {
  if (status != cudaSuccess) throw CudaError(file, line, cudaGetErrorString(status));
}
#define FM_CUDA_CHECK(expr) ::fm::Check((expr), __FILE__, __LINE__)

// Empty string when a device can render, else the reason.
std::string DeviceProblem() {
  int count = 0;
  const cudaError_t status = cudaGetDeviceCount(&count);
  if (status != cudaSuccess) {
    cudaGetLastError();  // clear the sticky error so a later query starts afresh
    return std::string("no CUDA device: ") + cudaGetErrorString(status);
  }
  if (count == 0) return "no CUDA device: none found";
  return {};
}

void RequireDevice() {
  const std::string problem = DeviceProblem();
  if (!problem.empty()) throw NoDevice(problem);
}

void Validate(const RenderSettings& settings) { CheckTraceSettings(settings.trace); }

// Device memory that grows to the largest frame seen and is kept for the next.
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  ~DeviceBuffer() { cudaFree(data_); }
  void Reserve(std::size_t bytes) {
    if (bytes <= size_) return;
    cudaFree(data_);
    data_ = nullptr;
    size_ = 0;
    FM_CUDA_CHECK(cudaMalloc(&data_, bytes));
    size_ = bytes;
  }
  char* Data() const { return static_cast<char*>(data_); }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

// Page-locked host memory: what cudaMemcpyAsync needs to copy without blocking the host.
class PinnedBuffer {
 public:
  PinnedBuffer() = default;
  PinnedBuffer(const PinnedBuffer&) = delete;
  PinnedBuffer& operator=(const PinnedBuffer&) = delete;
  ~PinnedBuffer() { cudaFreeHost(data_); }
  void Reserve(std::size_t bytes) {
    if (bytes <= size_) return;
    cudaFreeHost(data_);
    data_ = nullptr;
    size_ = 0;
    FM_CUDA_CHECK(cudaMallocHost(&data_, bytes));
    size_ = bytes;
  }
  char* Data() const { return static_cast<char*>(data_); }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

// One thread per cell.
template <class T> __global__ void PruneCellsKernel(PruneInput<T> in, CellArena<T> arena) {
  PruneCellThread(in, arena, int(blockIdx.x * blockDim.x + threadIdx.x));
}

// One thread per subcell, after every cell is pruned.
template <class T> __global__ void SelectSubcellsKernel(PruneInput<T> in, CellArena<T> arena) {
  SelectSubcellThread(in, arena, int(blockIdx.x * blockDim.x + threadIdx.x));
}

// One block of kSubcellSize² threads per subcell, so a block's pixels share one pruned view.
template <class T>
__global__ void PixelKernel(SceneView<T> scene, const SceneView<T>* subViews, int cellsX,
                            TraceSettings trace, DeviceImage out) {
  PixelThread(scene, subViews, cellsX, trace, out, int(blockIdx.x * blockDim.x + threadIdx.x),
              int(blockIdx.y * blockDim.y + threadIdx.y));
}

// A frame in flight: its stream, the buffers it owns and where its outputs lie.
struct Slot {
  cudaStream_t stream = nullptr;
  cudaEvent_t kernelsStart = nullptr, kernelsEnd = nullptr;
  DeviceBuffer scene, cells, image;
  PinnedBuffer sceneStage, imageStage;
  SceneData sized;  // the frame's scene at its size, for the texture pass once it is back
  FramePlan plan;
};

}  // namespace

struct CudaSequence::Impl {
  RenderSettings settings;
  Slot slots[kInFlight];
  int submitted = 0, collected = 0;

  template <class T> void Submit(const SceneData& scene, Slot& slot);
};

template <class T> void CudaSequence::Impl::Submit(const SceneData& sceneIn, Slot& slot) {
  slot.sized = SizedScene(sceneIn, settings);
  const SceneData& scene = slot.sized;
  const FlatScene<T> flat(scene);
  slot.plan = FramePlan(scene, settings, flat.PerturbationCount());
  const FramePlan& plan = slot.plan;
  slot.image.Reserve(plan.imageBytes);
  slot.imageStage.Reserve(plan.imageBytes);
  char* image = slot.image.Data();

  const SceneUpload<T> upload(flat, int(scene.materials.size()));
  slot.sceneStage.Reserve(upload.Bytes());
  slot.scene.Reserve(upload.Bytes());
  const PruneInput<T> in = upload.Stage(slot.sceneStage.Data(), slot.scene.Data());
  FM_CUDA_CHECK(cudaMemcpyAsync(slot.scene.Data(), slot.sceneStage.Data(), upload.Bytes(),
                                cudaMemcpyHostToDevice, slot.stream));
  FM_CUDA_CHECK(cudaEventRecord(slot.kernelsStart, slot.stream));
  const int cells = plan.Cells();
  if (cells > 0) {
    const SceneView<T>* subViews = nullptr;
    if (plan.prune) {
      const CellPlan<T> cellPlan(CapacityOf(flat.View()), cells);
      slot.cells.Reserve(cellPlan.Bytes());
      const CellArena<T> arena = cellPlan.Carve(slot.cells.Data(), plan.Kept(image), plan.cellsX);
      constexpr int threads = 64;
      PruneCellsKernel<T><<<(cells + threads - 1) / threads, threads, 0, slot.stream>>>(in, arena);
      FM_CUDA_CHECK(cudaGetLastError());
      const int subs = cells * kSubcellsPerCell;
      SelectSubcellsKernel<T><<<(subs + threads - 1) / threads, threads, 0, slot.stream>>>(in, arena);
      FM_CUDA_CHECK(cudaGetLastError());
      subViews = arena.subViews;
    }
    const dim3 block(kSubcellSize, kSubcellSize);
    const dim3 grid(unsigned(plan.BlocksX()), unsigned(plan.BlocksY()));
    PixelKernel<T><<<grid, block, 0, slot.stream>>>(in.scene, subViews, plan.cellsX, settings.trace,
                                                    plan.Image(image));
    FM_CUDA_CHECK(cudaGetLastError());
  }
  FM_CUDA_CHECK(cudaEventRecord(slot.kernelsEnd, slot.stream));
  for (const FramePlan::Span& span : plan.ComingBack())
    FM_CUDA_CHECK(cudaMemcpyAsync(slot.imageStage.Data() + span.at, image + span.at, span.bytes,
                                  cudaMemcpyDeviceToHost, slot.stream));
}

CudaSequence::CudaSequence(const RenderSettings& settings) : impl_(std::make_unique<Impl>()) {
  Validate(settings);
  RequireDevice();
  impl_->settings = settings;
  for (Slot& slot : impl_->slots) {
    FM_CUDA_CHECK(cudaStreamCreateWithFlags(&slot.stream, cudaStreamNonBlocking));
    FM_CUDA_CHECK(cudaEventCreate(&slot.kernelsStart));
    FM_CUDA_CHECK(cudaEventCreate(&slot.kernelsEnd));
  }
}

CudaSequence::~CudaSequence() {
  for (Slot& slot : impl_->slots) {
    if (slot.stream) cudaStreamSynchronize(slot.stream);
    if (slot.kernelsStart) cudaEventDestroy(slot.kernelsStart);
    if (slot.kernelsEnd) cudaEventDestroy(slot.kernelsEnd);
    if (slot.stream) cudaStreamDestroy(slot.stream);
  }
}

int CudaSequence::Pending() const { return impl_->submitted - impl_->collected; }

void CudaSequence::Submit(const SceneData& scene) {
  if (Pending() >= kInFlight) throw ValueError("CudaSequence: collect a frame before submitting more");
  Slot& slot = impl_->slots[impl_->submitted % kInFlight];
  if (impl_->settings.precision == Precision::Float)
    impl_->Submit<float>(scene, slot);
  else
    impl_->Submit<double>(scene, slot);
  ++impl_->submitted;
}

FrameBuffers CudaSequence::Wait(RenderStats* stats, double* kernelMs) {
  if (Pending() == 0) throw ValueError("CudaSequence: no frame submitted");
  Slot& slot = impl_->slots[impl_->collected % kInFlight];
  ++impl_->collected;
  FM_CUDA_CHECK(cudaStreamSynchronize(slot.stream));
  if (kernelMs) {
    float ms = 0;
    FM_CUDA_CHECK(cudaEventElapsedTime(&ms, slot.kernelsStart, slot.kernelsEnd));
    *kernelMs = double(ms);
  }
  const SceneData scene = std::move(slot.sized);
  return CollectFrame(slot.plan, slot.imageStage.Data(), scene, impl_->settings, stats);
}

bool CudaAvailable() { return DeviceProblem().empty(); }

std::string CudaDeviceDescription() {
  const std::string problem = DeviceProblem();
  if (!problem.empty()) return problem;
  cudaDeviceProp prop;
  if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) return "CUDA device 0";
  return prop.name;
}

FrameBuffers RenderFrameCuda(const SceneData& scene, const RenderSettings& settings,
                             const RenderControl& control) {
  CudaSequence sequence(settings);
  if (control.cancel && control.cancel->load()) throw Cancelled();
  sequence.Submit(scene);
  FrameBuffers frame = sequence.Wait(control.stats);
  if (control.progress) control.progress(1, 1);
  return frame;
}

}  // namespace fm
