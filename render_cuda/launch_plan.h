#pragma once
// The CUDA launcher's plan of a frame, in plain code with no CUDA call: where every array lies in
// the frame's three buffers (scene, cells, image), what each device thread does, and how the
// image that comes back becomes FrameBuffers. cuda_renderer.cu carries the plan out with device
// memory, asynchronous copies and kernels; tests/cuda/launch_plan_test carries it out on the host,
// so that a build without a GPU checks the rebased scene, the cell arenas, the threads' pixels and
// the copy back against RenderFrame.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/cell_scene.h"
#include "core/render_pixel.h"
#include "core/scene.h"
#include "render_cpu/frame.h"
#include "render_cpu/renderer.h"

namespace fm {

// Offsets of several arrays packed in one buffer, each aligned for its type.
class Layout {
 public:
  template <class U>
  std::size_t Add(std::size_t count) {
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

template <class U>
U* At(char* base, std::size_t offset) {
  return reinterpret_cast<U*>(base + offset);
}

// The flat scene as one buffer the device reads: every perturbation in one array with its
// support box beside it, then the views, tree nodes and leaves, materials and lights.
template <class T>
class SceneUpload {
 public:
  SceneUpload(const FlatScene<T>& flat, int materialCount)
      : flat_(flat), materialCount_(materialCount) {
    const SceneView<T>& v = flat.View();
    const CellCapacity cap = CapacityOf(v);
    perturbationsAt_ = layout_.Add<Perturbation<T>>(cap.perturbations);
    supportsAt_ = layout_.Add<Box<T>>(cap.perturbations);
    objectsAt_ = layout_.Add<FreeFormView<T>>(cap.objects);
    morphsAt_ = layout_.Add<MorphView<T>>(cap.morphs);
    treesAt_ = layout_.Add<TreeView<T>>(cap.trees);
    nodesAt_ = layout_.Add<TreeNode<T>>(cap.treeNodes);
    leavesAt_ = layout_.Add<FreeFormView<T>>(cap.treeLeaves);
    leafSupportsAt_ = layout_.Add<const Box<T>*>(cap.treeLeaves);
    materialsAt_ = layout_.Add<MaterialView<T>>(std::size_t(materialCount));
    lightsAt_ = layout_.Add<LightView<T>>(std::size_t(v.lightCount));
  }

  std::size_t Bytes() const { return layout_.Size(); }

  // Writes the scene into `host` (Bytes() of them) with every pointer aimed at `device`, where a
  // copy of those bytes will lie; returns what the kernels read there.
  PruneInput<T> Stage(char* host, char* device) const {
    const SceneView<T>& v = flat_.View();
    Perturbation<T>* const devicePerturbations = At<Perturbation<T>>(device, perturbationsAt_);
    const Box<T>* const deviceSupports = At<Box<T>>(device, supportsAt_);
    int used = 0;
    auto rebase = [&](FreeFormView<T> ff) {
      for (int i = 0; i < ff.perturbationCount; ++i) {
        At<Perturbation<T>>(host, perturbationsAt_)[used + i] = ff.perturbations[i];
        At<Box<T>>(host, supportsAt_)[used + i] = flat_.SupportOf(ff.perturbations + i);
      }
      ff.perturbations = devicePerturbations + used;
      used += ff.perturbationCount;
      return ff;
    };
    for (int k = 0; k < v.objectCount; ++k)
      At<FreeFormView<T>>(host, objectsAt_)[k] = rebase(v.objects[k]);
    for (int k = 0; k < v.morphCount; ++k) {
      MorphView<T> m = v.morphs[k];
      m.from = rebase(m.from);
      m.to = rebase(m.to);
      At<MorphView<T>>(host, morphsAt_)[k] = m;
    }
    int nodes = 0, leaves = 0;
    for (int k = 0; k < v.treeCount; ++k) {
      TreeView<T> t = v.trees[k];
      std::copy(t.nodes, t.nodes + t.nodeCount, At<TreeNode<T>>(host, nodesAt_) + nodes);
      for (int i = 0; i < t.leafCount; ++i) {
        const FreeFormView<T> leaf = rebase(t.leaves[i]);
        At<FreeFormView<T>>(host, leavesAt_)[leaves + i] = leaf;
        At<const Box<T>*>(host, leafSupportsAt_)[leaves + i] =
            leaf.perturbationCount ? deviceSupports + (leaf.perturbations - devicePerturbations)
                                   : nullptr;
      }
      t.nodes = At<TreeNode<T>>(device, nodesAt_) + nodes;
      t.leaves = At<FreeFormView<T>>(device, leavesAt_) + leaves;
      At<TreeView<T>>(host, treesAt_)[k] = t;
      nodes += t.nodeCount;
      leaves += t.leafCount;
    }
    std::copy(v.materials, v.materials + materialCount_, At<MaterialView<T>>(host, materialsAt_));
    std::copy(v.lights, v.lights + v.lightCount, At<LightView<T>>(host, lightsAt_));

    SceneView<T> d = v;
    d.objects = At<FreeFormView<T>>(device, objectsAt_);
    d.morphs = At<MorphView<T>>(device, morphsAt_);
    d.trees = At<TreeView<T>>(device, treesAt_);
    d.materials = At<MaterialView<T>>(device, materialsAt_);
    d.lights = At<LightView<T>>(device, lightsAt_);
    return {d, devicePerturbations, deviceSupports, At<const Box<T>*>(device, leafSupportsAt_)};
  }

 private:
  const FlatScene<T>& flat_;
  int materialCount_;
  Layout layout_;
  std::size_t perturbationsAt_, supportsAt_, objectsAt_, morphsAt_, treesAt_, nodesAt_, leavesAt_,
      leafSupportsAt_, materialsAt_, lightsAt_;
};

// Every cell's pruned scene and every subcell's selection, side by side in one buffer: cell c
// owns entries [c·capacity, (c + 1)·capacity) of each cell array, subcell s likewise.
template <class T>
struct CellArena {
  CellStore<T> first;        // cell 0's storage
  SubcellStore<T> firstSub;  // subcell 0's
  SceneView<T>* subViews;    // per subcell: the view its pixels render
  int* kept;                 // per subcell: perturbations its objects keep
  CellCapacity capacity;
  int cellsX, cells;

  FM_CPU_GPU CellStore<T> Cell(int c) const {
    return {first.perturbations + c * capacity.perturbations,
            first.objects + c * capacity.objects,
            first.morphs + c * capacity.morphs,
            first.trees + c * capacity.trees,
            first.treeNodes + c * capacity.treeNodes,
            first.treeLeaves + c * capacity.treeLeaves};
  }
  FM_CPU_GPU SubcellStore<T> Subcell(int s) const {
    return {firstSub.objects + s * capacity.objects, firstSub.morphs + s * capacity.morphs,
            firstSub.trees + s * capacity.trees};
  }
};

// Where each cell array lies in the cell buffer of a frame of `cells` cells.
template <class T>
class CellPlan {
 public:
  CellPlan(const CellCapacity& cap, int cells) : capacity_(cap), cells_(cells) {
    const std::size_t n = std::size_t(cells), subs = n * kSubcellsPerCell;
    perturbationsAt_ = layout_.Add<Perturbation<T>>(n * std::size_t(cap.perturbations));
    objectsAt_ = layout_.Add<PrunedObject<FreeFormView<T>, T>>(n * std::size_t(cap.objects));
    morphsAt_ = layout_.Add<PrunedObject<MorphView<T>, T>>(n * std::size_t(cap.morphs));
    treesAt_ = layout_.Add<PrunedObject<TreeView<T>, T>>(n * std::size_t(cap.trees));
    nodesAt_ = layout_.Add<TreeNode<T>>(n * std::size_t(cap.treeNodes));
    leavesAt_ = layout_.Add<FreeFormView<T>>(n * std::size_t(cap.treeLeaves));
    subObjectsAt_ = layout_.Add<FreeFormView<T>>(subs * std::size_t(cap.objects));
    subMorphsAt_ = layout_.Add<MorphView<T>>(subs * std::size_t(cap.morphs));
    subTreesAt_ = layout_.Add<TreeView<T>>(subs * std::size_t(cap.trees));
    subViewsAt_ = layout_.Add<SceneView<T>>(subs);
  }

  std::size_t Bytes() const { return layout_.Size(); }

  // The arena in the cell buffer at `base`; `kept` (one int per subcell) lies elsewhere.
  CellArena<T> Carve(char* base, int* kept, int cellsX) const {
    const CellStore<T> first{At<Perturbation<T>>(base, perturbationsAt_),
                             At<PrunedObject<FreeFormView<T>, T>>(base, objectsAt_),
                             At<PrunedObject<MorphView<T>, T>>(base, morphsAt_),
                             At<PrunedObject<TreeView<T>, T>>(base, treesAt_),
                             At<TreeNode<T>>(base, nodesAt_),
                             At<FreeFormView<T>>(base, leavesAt_)};
    const SubcellStore<T> firstSub{At<FreeFormView<T>>(base, subObjectsAt_),
                                   At<MorphView<T>>(base, subMorphsAt_),
                                   At<TreeView<T>>(base, subTreesAt_)};
    return {first, firstSub, At<SceneView<T>>(base, subViewsAt_), kept, capacity_, cellsX, cells_};
  }

 private:
  CellCapacity capacity_;
  int cells_;
  Layout layout_;
  std::size_t perturbationsAt_, objectsAt_, morphsAt_, treesAt_, nodesAt_, leavesAt_, subObjectsAt_,
      subMorphsAt_, subTreesAt_, subViewsAt_;
};

// The outputs the pixel threads write, in the image buffer.
struct DeviceImage {
  float* rgba;
  float* depth;   // null unless asked for or the scene is textured
  float* normal;  // null unless asked for or the scene is textured
  int* object;    // null unless asked for or the scene is textured
  int width, height;
};

// One frame's size, cells, pixel grid and image buffer: what Submit lays out and Wait reads.
struct FramePlan {
  int width = 0, height = 0, cellsX = 0, cellsY = 0;
  bool prune = false;
  bool textured = false;
  bool depth = false, normal = false, object = false;  // the buffers coming back
  double perturbations = 0;                            // in the whole scene
  std::size_t rgbaAt = 0, depthAt = 0, normalAt = 0, objectAt = 0, keptAt = 0, imageBytes = 0;

  FramePlan() = default;
  // `scene` at the frame's size (SizedScene). A textured scene brings back depth, normal and
  // object ids for the texture pass whatever the settings ask.
  FramePlan(const SceneData& scene, const RenderSettings& settings, std::size_t perturbations);

  int Cells() const { return cellsX * cellsY; }
  std::size_t Pixels() const { return std::size_t(width) * std::size_t(height); }
  // Pixel blocks are kSubcellSize squares, so that a block's threads share one subcell's view.
  int BlocksX() const { return cellsX * (kCellSize / kSubcellSize); }
  int BlocksY() const { return cellsY * (kCellSize / kSubcellSize); }
  DeviceImage Image(char* base) const;
  int* Kept(char* base) const { return At<int>(base, keptAt); }

  // A run of the image buffer's bytes.
  struct Span {
    std::size_t at, bytes;
  };
  // What comes back to the host, each array written in full by the launches: rgba, the AOVs
  // coming back, and when pruning the perturbations each subcell kept. Nothing else of the image
  // buffer (the padding between arrays, `kept` unpruned) is copied or read.
  std::vector<Span> ComingBack() const;
};

// Device thread c of the pruning launch: the loop body of the CPU renderer's Prune.
template <class T>
FM_CPU_GPU inline void PruneCellThread(const PruneInput<T>& in, const CellArena<T>& arena, int c) {
  if (c >= arena.cells) return;
  const PixelRect cell =
      CellRect(c % arena.cellsX, c / arena.cellsX, in.scene.camera.width, in.scene.camera.height);
  PruneCell(in, cell, arena.Cell(c));
}

// Device thread s of the selection launch, after every cell is pruned.
template <class T>
FM_CPU_GPU inline void SelectSubcellThread(const PruneInput<T>& in, const CellArena<T>& arena,
                                           int s) {
  if (s >= arena.cells * kSubcellsPerCell) return;
  const int c = s / kSubcellsPerCell;
  const PixelRect cell =
      CellRect(c % arena.cellsX, c / arena.cellsX, in.scene.camera.width, in.scene.camera.height);
  const PixelRect sub = SubcellRect(cell, s % kSubcellsPerCell);
  if (sub.x0 >= sub.x1 || sub.y0 >= sub.y1) {  // beyond a partial cell's edge: no pixels
    arena.kept[s] = 0;
    return;
  }
  int kept = 0;
  arena.subViews[s] = SelectSubcell(in, arena.Cell(c), sub, arena.Subcell(s), kept);
  arena.kept[s] = kept;
}

// The device thread of pixel (i, j), in block (i, j) / kSubcellSize: renders the pixel with its
// subcell's view, or without pruning (`subViews` null) with the whole scene.
template <class T>
FM_CPU_GPU inline void PixelThread(const SceneView<T>& scene, const SceneView<T>* subViews,
                                   int cellsX, const TraceSettings& trace, const DeviceImage& out,
                                   int i, int j) {
  if (i >= out.width || j >= out.height) return;
  constexpr int perRow = kCellSize / kSubcellSize;
  const int c = j / kCellSize * cellsX + i / kCellSize;
  const int s = j % kCellSize / kSubcellSize * perRow + i % kCellSize / kSubcellSize;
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

// The frame from its image buffer as it came back (`image`, plan.imageBytes of it): the buffers
// asked for, textured on the host as RenderFrame's pass would (`scene` is the frame's sized
// scene), and the frame's statistics into `stats` when given. Throws what ApplyTextures throws.
FrameBuffers CollectFrame(const FramePlan& plan, const char* image, const SceneData& scene,
                          const RenderSettings& settings, RenderStats* stats);

}  // namespace fm
