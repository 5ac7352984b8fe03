// The CUDA launcher: a frame is one upload of the flat scene, three kernels over core's code
// (prune every cell, select every subcell's objects, render every pixel) and one copy back, all
// queued on the slot's stream. No formula lives here: every decision and every pixel is the
// FM_CPU_GPU code the CPU renderer runs, and a textured frame gets the CPU renderer's texture pass
// on the host once it is back.
#include "render_cuda/cuda_renderer.h"

#include <cuda_runtime.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/cell_scene.h"
#include "core/error.h"
#include "core/render_pixel.h"
#include "render_cpu/texture_pass.h"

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

// Offsets of several arrays packed in one buffer, each aligned for its type.
class Layout {
 public:
  template <class U> std::size_t Add(std::size_t count) {
    constexpr std::size_t align = alignof(U) > 16 ? alignof(U) : 16;
    size_ = (size_ + align - 1) / align * align;
    const std::size_t offset = size_;
    size_ += sizeof(U) * count;
    return offset;
  }
  std::size_t Size() const { return size_ ? size_ : 1; }

 private:
  std::size_t size_ = 0;
};

template <class U> U* At(char* base, std::size_t offset) {
  return reinterpret_cast<U*>(base + offset);
}

// Every cell's pruned scene and every subcell's selection, side by side in device memory: cell c
// owns entries [c·capacity, (c + 1)·capacity) of each cell array.
template <class T> struct CellArena {
  Perturbation<T>* perturbations;
  PrunedObject<FreeFormView<T>, T>* objects;
  PrunedObject<MorphView<T>, T>* morphs;
  PrunedObject<TreeView<T>, T>* trees;
  TreeNode<T>* treeNodes;
  FreeFormView<T>* treeLeaves;
  FreeFormView<T>* subObjects;
  MorphView<T>* subMorphs;
  TreeView<T>* subTrees;
  SceneView<T>* subViews;  // per subcell: the view its pixels render
  int* kept;               // per subcell: perturbations its objects keep
  CellCapacity capacity;
  int cellsX, cells;

  FM_CPU_GPU CellStore<T> Cell(int c) const {
    return {perturbations + c * capacity.perturbations, objects + c * capacity.objects,
            morphs + c * capacity.morphs,               trees + c * capacity.trees,
            treeNodes + c * capacity.treeNodes,         treeLeaves + c * capacity.treeLeaves};
  }
  FM_CPU_GPU SubcellStore<T> Subcell(int s) const {
    return {subObjects + s * capacity.objects, subMorphs + s * capacity.morphs,
            subTrees + s * capacity.trees};
  }
};

struct DeviceImage {
  float* rgba;
  float* depth;   // null unless asked for or the scene is textured
  float* normal;  // null unless asked for or the scene is textured
  int* object;    // null unless asked for or the scene is textured
  int width, height;
};

// One thread per cell: the loop body of the CPU renderer's Prune.
template <class T> __global__ void PruneCellsKernel(PruneInput<T> in, CellArena<T> arena) {
  const int c = int(blockIdx.x * blockDim.x + threadIdx.x);
  if (c >= arena.cells) return;
  const PixelRect cell = CellRect(c % arena.cellsX, c / arena.cellsX, in.scene.camera.width,
                                  in.scene.camera.height);
  PruneCell(in, cell, arena.Cell(c));
}

// One thread per subcell, after every cell is pruned.
template <class T> __global__ void SelectSubcellsKernel(PruneInput<T> in, CellArena<T> arena) {
  const int s = int(blockIdx.x * blockDim.x + threadIdx.x);
  if (s >= arena.cells * kSubcellsPerCell) return;
  const int c = s / kSubcellsPerCell;
  const PixelRect cell = CellRect(c % arena.cellsX, c / arena.cellsX, in.scene.camera.width,
                                  in.scene.camera.height);
  const PixelRect sub = SubcellRect(cell, s % kSubcellsPerCell);
  if (sub.x0 >= sub.x1 || sub.y0 >= sub.y1) {  // beyond a partial cell's edge: no pixels
    arena.kept[s] = 0;
    return;
  }
  int kept = 0;
  arena.subViews[s] = SelectSubcell(in, arena.Cell(c), sub, arena.Subcell(s), kept);
  arena.kept[s] = kept;
}

// One block of kSubcellSize² threads per subcell, so a block's pixels share one pruned view.
// Without pruning (`subViews` null) every pixel renders the whole scene.
template <class T>
__global__ void PixelKernel(SceneView<T> scene, const SceneView<T>* subViews, int cellsX,
                            TraceSettings trace, DeviceImage out) {
  const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
  const int j = int(blockIdx.y * blockDim.y + threadIdx.y);
  if (i >= out.width || j >= out.height) return;
  constexpr int perRow = kCellSize / kSubcellSize;
  const int c = int(blockIdx.y) / perRow * cellsX + int(blockIdx.x) / perRow;
  const int s = int(blockIdx.y) % perRow * perRow + int(blockIdx.x) % perRow;
  const SceneView<T>& view = subViews ? subViews[c * kSubcellsPerCell + s] : scene;
  const PixelResult<T> px = RenderPixel(view, trace, i, j);
  const std::size_t idx = std::size_t(j) * std::size_t(out.width) + std::size_t(i);
  float* rgba = out.rgba + idx * 4;
  rgba[0] = float(px.color.x);
  rgba[1] = float(px.color.y);
  rgba[2] = float(px.color.z);
  rgba[3] = float(px.alpha);
  if (out.depth) out.depth[idx] = float(px.depth);
  if (out.object) out.object[idx] = px.object;
  if (out.normal) {
    float* n = out.normal + idx * 3;
    n[0] = float(px.normal.x);
    n[1] = float(px.normal.y);
    n[2] = float(px.normal.z);
  }
}

// A frame in flight: its stream, the buffers it owns and where its outputs lie.
struct Slot {
  cudaStream_t stream = nullptr;
  cudaEvent_t kernelsStart = nullptr, kernelsEnd = nullptr;
  DeviceBuffer scene, cells, image;
  PinnedBuffer sceneStage, imageStage;
  SceneData sized;  // the frame's scene at its size, for the texture pass once it is back
  bool pending = false;
  int width = 0, height = 0, cellsX = 0, cellsY = 0;
  bool prune = false;
  bool depth = false, normal = false, object = false;  // the buffers coming back
  bool textured = false;
  double perturbations = 0;  // in the whole scene
  std::size_t rgbaAt = 0, depthAt = 0, normalAt = 0, objectAt = 0, keptAt = 0, imageBytes = 0;
};

}  // namespace

struct CudaSequence::Impl {
  RenderSettings settings;
  Slot slots[kInFlight];
  int submitted = 0, collected = 0;

  template <class T> void Submit(const SceneData& scene, Slot& slot);
};

namespace {

// Stages the flat scene into the slot's pinned buffer with device pointers, queues its copy and
// returns what the kernels read.
template <class T>
PruneInput<T> UploadScene(const FlatScene<T>& flat, int materialCount, Slot& slot) {
  const SceneView<T>& v = flat.View();
  const CellCapacity cap = CapacityOf(v);
  Layout layout;
  const std::size_t perturbationsAt = layout.Add<Perturbation<T>>(cap.perturbations);
  const std::size_t supportsAt = layout.Add<Box<T>>(cap.perturbations);
  const std::size_t objectsAt = layout.Add<FreeFormView<T>>(cap.objects);
  const std::size_t morphsAt = layout.Add<MorphView<T>>(cap.morphs);
  const std::size_t treesAt = layout.Add<TreeView<T>>(cap.trees);
  const std::size_t nodesAt = layout.Add<TreeNode<T>>(cap.treeNodes);
  const std::size_t leavesAt = layout.Add<FreeFormView<T>>(cap.treeLeaves);
  const std::size_t leafSupportsAt = layout.Add<const Box<T>*>(cap.treeLeaves);
  const std::size_t materialsAt = layout.Add<MaterialView<T>>(std::size_t(materialCount));
  const std::size_t lightsAt = layout.Add<LightView<T>>(std::size_t(v.lightCount));
  slot.sceneStage.Reserve(layout.Size());
  slot.scene.Reserve(layout.Size());
  char* host = slot.sceneStage.Data();
  char* device = slot.scene.Data();

  Perturbation<T>* const devicePerturbations = At<Perturbation<T>>(device, perturbationsAt);
  const Box<T>* const deviceSupports = At<Box<T>>(device, supportsAt);
  int used = 0;
  auto rebase = [&](FreeFormView<T> ff) {
    for (int i = 0; i < ff.perturbationCount; ++i) {
      At<Perturbation<T>>(host, perturbationsAt)[used + i] = ff.perturbations[i];
      At<Box<T>>(host, supportsAt)[used + i] = flat.SupportOf(ff.perturbations + i);
    }
    ff.perturbations = devicePerturbations + used;
    used += ff.perturbationCount;
    return ff;
  };
  for (int k = 0; k < v.objectCount; ++k)
    At<FreeFormView<T>>(host, objectsAt)[k] = rebase(v.objects[k]);
  for (int k = 0; k < v.morphCount; ++k) {
    MorphView<T> m = v.morphs[k];
    m.from = rebase(m.from);
    m.to = rebase(m.to);
    At<MorphView<T>>(host, morphsAt)[k] = m;
  }
  int nodes = 0, leaves = 0;
  for (int k = 0; k < v.treeCount; ++k) {
    TreeView<T> t = v.trees[k];
    std::copy(t.nodes, t.nodes + t.nodeCount, At<TreeNode<T>>(host, nodesAt) + nodes);
    for (int i = 0; i < t.leafCount; ++i) {
      const FreeFormView<T> leaf = rebase(t.leaves[i]);
      At<FreeFormView<T>>(host, leavesAt)[leaves + i] = leaf;
      At<const Box<T>*>(host, leafSupportsAt)[leaves + i] =
          leaf.perturbationCount ? deviceSupports + (leaf.perturbations - devicePerturbations)
                                 : nullptr;
    }
    t.nodes = At<TreeNode<T>>(device, nodesAt) + nodes;
    t.leaves = At<FreeFormView<T>>(device, leavesAt) + leaves;
    At<TreeView<T>>(host, treesAt)[k] = t;
    nodes += t.nodeCount;
    leaves += t.leafCount;
  }
  std::copy(v.materials, v.materials + materialCount, At<MaterialView<T>>(host, materialsAt));
  std::copy(v.lights, v.lights + v.lightCount, At<LightView<T>>(host, lightsAt));
  FM_CUDA_CHECK(cudaMemcpyAsync(device, host, layout.Size(), cudaMemcpyHostToDevice, slot.stream));

  SceneView<T> d = v;
  d.objects = At<FreeFormView<T>>(device, objectsAt);
  d.morphs = At<MorphView<T>>(device, morphsAt);
  d.trees = At<TreeView<T>>(device, treesAt);
  d.materials = At<MaterialView<T>>(device, materialsAt);
  d.lights = At<LightView<T>>(device, lightsAt);
  return {d, devicePerturbations, deviceSupports, At<const Box<T>*>(device, leafSupportsAt)};
}

// Carves the slot's cell buffer into every cell's and subcell's storage.
template <class T>
CellArena<T> ReserveCells(const CellCapacity& cap, int cellsX, int cells, int* kept, Slot& slot) {
  const std::size_t n = std::size_t(cells), subs = n * kSubcellsPerCell;
  Layout layout;
  const std::size_t perturbationsAt = layout.Add<Perturbation<T>>(n * cap.perturbations);
  const std::size_t objectsAt = layout.Add<PrunedObject<FreeFormView<T>, T>>(n * cap.objects);
  const std::size_t morphsAt = layout.Add<PrunedObject<MorphView<T>, T>>(n * cap.morphs);
  const std::size_t treesAt = layout.Add<PrunedObject<TreeView<T>, T>>(n * cap.trees);
  const std::size_t nodesAt = layout.Add<TreeNode<T>>(n * cap.treeNodes);
  const std::size_t leavesAt = layout.Add<FreeFormView<T>>(n * cap.treeLeaves);
  const std::size_t subObjectsAt = layout.Add<FreeFormView<T>>(subs * cap.objects);
  const std::size_t subMorphsAt = layout.Add<MorphView<T>>(subs * cap.morphs);
  const std::size_t subTreesAt = layout.Add<TreeView<T>>(subs * cap.trees);
  const std::size_t subViewsAt = layout.Add<SceneView<T>>(subs);
  slot.cells.Reserve(layout.Size());
  char* d = slot.cells.Data();
  return {At<Perturbation<T>>(d, perturbationsAt),
          At<PrunedObject<FreeFormView<T>, T>>(d, objectsAt),
          At<PrunedObject<MorphView<T>, T>>(d, morphsAt),
          At<PrunedObject<TreeView<T>, T>>(d, treesAt),
          At<TreeNode<T>>(d, nodesAt),
          At<FreeFormView<T>>(d, leavesAt),
          At<FreeFormView<T>>(d, subObjectsAt),
          At<MorphView<T>>(d, subMorphsAt),
          At<TreeView<T>>(d, subTreesAt),
          At<SceneView<T>>(d, subViewsAt),
          kept,
          cap,
          cellsX,
          cells};
}

}  // namespace

template <class T> void CudaSequence::Impl::Submit(const SceneData& sceneIn, Slot& slot) {
  slot.sized = SizedScene(sceneIn, settings);
  const SceneData& scene = slot.sized;
  const FlatScene<T> flat(scene);

  slot.width = scene.width;
  slot.height = scene.height;
  slot.cellsX = (scene.width + kCellSize - 1) / kCellSize;
  slot.cellsY = (scene.height + kCellSize - 1) / kCellSize;
  slot.prune = settings.prune;
  slot.perturbations = double(flat.PerturbationCount());
  const int cells = slot.cellsX * slot.cellsY;
  const std::size_t pixels = std::size_t(scene.width) * std::size_t(scene.height);
  // The texture pass reads depth, normal and object ids; Wait drops those not asked for.
  const bool textured = !scene.textured.empty();
  slot.textured = textured;
  slot.depth = settings.depth || textured;
  slot.normal = settings.normal || textured;
  slot.object = settings.object || textured;

  Layout image;
  slot.rgbaAt = image.Add<float>(pixels * 4);
  slot.depthAt = image.Add<float>(slot.depth ? pixels : 0);
  slot.normalAt = image.Add<float>(slot.normal ? pixels * 3 : 0);
  slot.objectAt = image.Add<int>(slot.object ? pixels : 0);
  slot.keptAt = image.Add<int>(std::size_t(cells) * kSubcellsPerCell);
  slot.imageBytes = image.Size();
  slot.image.Reserve(slot.imageBytes);
  slot.imageStage.Reserve(slot.imageBytes);
  char* d = slot.image.Data();
  const DeviceImage out{At<float>(d, slot.rgbaAt),
                        slot.depth ? At<float>(d, slot.depthAt) : nullptr,
                        slot.normal ? At<float>(d, slot.normalAt) : nullptr,
                        slot.object ? At<int>(d, slot.objectAt) : nullptr,
                        scene.width,
                        scene.height};

  const PruneInput<T> in = UploadScene(flat, int(scene.materials.size()), slot);
  FM_CUDA_CHECK(cudaEventRecord(slot.kernelsStart, slot.stream));
  if (cells > 0) {
    const SceneView<T>* subViews = nullptr;
    if (settings.prune) {
      const CellArena<T> arena =
          ReserveCells<T>(CapacityOf(flat.View()), slot.cellsX, cells, At<int>(d, slot.keptAt), slot);
      constexpr int threads = 64;
      PruneCellsKernel<T><<<(cells + threads - 1) / threads, threads, 0, slot.stream>>>(in, arena);
      FM_CUDA_CHECK(cudaGetLastError());
      const int subs = cells * kSubcellsPerCell;
      SelectSubcellsKernel<T><<<(subs + threads - 1) / threads, threads, 0, slot.stream>>>(in, arena);
      FM_CUDA_CHECK(cudaGetLastError());
      subViews = arena.subViews;
    }
    constexpr int perRow = kCellSize / kSubcellSize;
    const dim3 block(kSubcellSize, kSubcellSize);
    const dim3 grid(unsigned(slot.cellsX * perRow), unsigned(slot.cellsY * perRow));
    PixelKernel<T><<<grid, block, 0, slot.stream>>>(in.scene, subViews, slot.cellsX,
                                                    settings.trace, out);
    FM_CUDA_CHECK(cudaGetLastError());
  }
  FM_CUDA_CHECK(cudaEventRecord(slot.kernelsEnd, slot.stream));
  FM_CUDA_CHECK(cudaMemcpyAsync(slot.imageStage.Data(), d, slot.imageBytes, cudaMemcpyDeviceToHost,
                                slot.stream));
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
  slot.pending = true;
  ++impl_->submitted;
}

FrameBuffers CudaSequence::Wait(RenderStats* stats, double* kernelMs) {
  if (Pending() == 0) throw ValueError("CudaSequence: no frame submitted");
  Slot& slot = impl_->slots[impl_->collected % kInFlight];
  ++impl_->collected;
  slot.pending = false;
  FM_CUDA_CHECK(cudaStreamSynchronize(slot.stream));
  if (kernelMs) {
    float ms = 0;
    FM_CUDA_CHECK(cudaEventElapsedTime(&ms, slot.kernelsStart, slot.kernelsEnd));
    *kernelMs = double(ms);
  }
  const RenderSettings& settings = impl_->settings;
  const SceneData scene = std::move(slot.sized);
  FrameBuffers frame;
  frame.width = slot.width;
  frame.height = slot.height;
  const std::size_t pixels = std::size_t(slot.width) * std::size_t(slot.height);
  const char* host = slot.imageStage.Data();
  auto take = [&]<class U>(std::vector<U>& to, std::size_t at, std::size_t count) {
    const U* from = reinterpret_cast<const U*>(host + at);
    to.assign(from, from + count);
  };
  take(frame.rgba, slot.rgbaAt, pixels * 4);
  if (slot.depth) take(frame.depth, slot.depthAt, pixels);
  if (slot.normal) take(frame.normal, slot.normalAt, pixels * 3);
  if (slot.object) take(frame.object, slot.objectAt, pixels);
  if (stats) {
    stats->perturbationsPerPixel = slot.perturbations;
    if (!slot.prune || pixels == 0) {
      stats->activePerturbationsPerPixel = slot.perturbations;
    } else {
      const int* kept = reinterpret_cast<const int*>(host + slot.keptAt);
      double sum = 0;
      for (int c = 0; c < slot.cellsX * slot.cellsY; ++c) {
        const PixelRect cell = CellRect(c % slot.cellsX, c / slot.cellsX, slot.width, slot.height);
        for (int s = 0; s < kSubcellsPerCell; ++s) {
          const PixelRect sub = SubcellRect(cell, s);
          if (sub.x0 >= sub.x1 || sub.y0 >= sub.y1) continue;
          sum += double(kept[c * kSubcellsPerCell + s]) * double(sub.x1 - sub.x0) *
                 double(sub.y1 - sub.y0);
        }
      }
      stats->activePerturbationsPerPixel = sum / double(pixels);
    }
  }
  // A textured frame gets the CPU renderer's texture pass here, on the host; then only the
  // buffers asked for stay.
  if (slot.textured) {
    ApplyTextures(scene, frame, settings.threads, settings.uv);
    if (!settings.depth) frame.depth = {};
    if (!settings.normal) frame.normal = {};
    if (!settings.object) frame.object = {};
  }
  return frame;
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
