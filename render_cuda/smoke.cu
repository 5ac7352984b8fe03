#include "render_cuda/smoke.h"

#include <cuda_runtime.h>

#include <stdexcept>

#include "core/render_pixel.h"

namespace fm {
namespace {

void Check(cudaError_t status, const char* file, int line) {
  if (status != cudaSuccess)
    throw std::runtime_error(std::string(file) + ":" + std::to_string(line) + ": CUDA: " +
                             cudaGetErrorString(status));
}
#define FM_CUDA_CHECK(expr) Check((expr), __FILE__, __LINE__)

template <class T>
__global__ void DepthKernel(SceneView<T> scene, TraceSettings trace, double* depth) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  const int j = blockIdx.y * blockDim.y + threadIdx.y;
  if (i >= scene.camera.width || j >= scene.camera.height) return;
  depth[j * scene.camera.width + i] = double(RenderPixel(scene, trace, i, j).depth);
}

// Both precisions must compile for the device from the one source.
template __global__ void DepthKernel<float>(SceneView<float>, TraceSettings, double*);

template <class T> T* Upload(const T* host, std::size_t count, std::vector<void*>& owned) {
  T* device = nullptr;
  FM_CUDA_CHECK(cudaMalloc(&device, sizeof(T) * (count ? count : 1)));
  owned.push_back(device);
  if (count) FM_CUDA_CHECK(cudaMemcpy(device, host, sizeof(T) * count, cudaMemcpyHostToDevice));
  return device;
}

}  // namespace

int CudaDeviceCount() {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) return 0;
  return count;
}

std::vector<double> RenderDepthOnDevice(const SceneData& sceneIn, const TraceSettings& trace) {
  SceneData scene = sceneIn;
  scene.camera.width = scene.width;
  scene.camera.height = scene.height;
  const FlatScene<double> flat(scene);
  SceneView<double> view = flat.View();
  std::vector<void*> owned;
  try {
    auto uploadLeaf = [&](FreeFormView<double>& ff) {
      ff.perturbations = Upload(ff.perturbations, std::size_t(ff.perturbationCount), owned);
    };
    std::vector<FreeFormView<double>> objects(view.objects, view.objects + view.objectCount);
    for (FreeFormView<double>& ff : objects) uploadLeaf(ff);
    view.objects = Upload(objects.data(), objects.size(), owned);
    std::vector<MorphView<double>> morphs(view.morphs, view.morphs + view.morphCount);
    for (MorphView<double>& m : morphs) {
      uploadLeaf(m.from);
      uploadLeaf(m.to);
    }
    view.morphs = Upload(morphs.data(), morphs.size(), owned);
    std::vector<TreeView<double>> trees(view.trees, view.trees + view.treeCount);
    for (TreeView<double>& t : trees) {
      std::vector<FreeFormView<double>> leaves(t.leaves, t.leaves + t.leafCount);
      for (FreeFormView<double>& ff : leaves) uploadLeaf(ff);
      t.leaves = Upload(leaves.data(), leaves.size(), owned);
      t.nodes = Upload(t.nodes, std::size_t(t.nodeCount), owned);
    }
    view.trees = Upload(trees.data(), trees.size(), owned);
    view.materials = Upload(view.materials, scene.materials.size(), owned);
    view.lights = Upload(view.lights, std::size_t(view.lightCount), owned);
    const std::size_t pixels = std::size_t(scene.width) * std::size_t(scene.height);
    double* depth = nullptr;
    FM_CUDA_CHECK(cudaMalloc(&depth, sizeof(double) * pixels));
    owned.push_back(depth);
    const dim3 block(16, 8);
    const dim3 grid((scene.width + block.x - 1) / block.x, (scene.height + block.y - 1) / block.y);
    DepthKernel<double><<<grid, block>>>(view, trace, depth);
    FM_CUDA_CHECK(cudaGetLastError());
    FM_CUDA_CHECK(cudaDeviceSynchronize());
    std::vector<double> out(pixels);
    FM_CUDA_CHECK(cudaMemcpy(out.data(), depth, sizeof(double) * pixels, cudaMemcpyDeviceToHost));
    for (void* p : owned) cudaFree(p);
    return out;
  } catch (...) {
    for (void* p : owned) cudaFree(p);
    throw;
  }
}

}  // namespace fm
