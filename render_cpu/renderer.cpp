#include "render_cpu/renderer.h"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/render_pixel.h"
#include "core/prune.h"

namespace fm {
namespace {

struct Tiling {
  int width, height, tileSize, columns, rows;

  int Count() const { return columns * rows; }
};

// Pruning regions are fixed squares of the image, not the tiles threads take: what a pixel
// evaluates then depends on its position alone, never on the tile size. Cells prune, subcells
// refine the test of which objects their rays can meet.
constexpr int kCellSize = 32;
constexpr int kSubcellSize = 8;

PixelRect Intersection(PixelRect a, PixelRect b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

bool Empty(PixelRect r) { return r.x0 >= r.x1 || r.y0 >= r.y1; }

// The scene as one cell's rays see it (core/prune.h), and per subcell the objects those rays can
// meet. Storage is per worker and sized once, so pruning allocates nothing per cell.
template <class T> class CellScene {
 public:
  explicit CellScene(const FlatScene<T>& flat) : flat_(flat) {
    const SceneView<T>& v = flat.View();
    perturbations_.resize(flat.PerturbationCount());
    objects_.resize(std::size_t(v.objectCount));
    morphs_.resize(std::size_t(v.morphCount));
    trees_.resize(std::size_t(v.treeCount));
    std::size_t nodes = 0, leaves = 0;
    for (int k = 0; k < v.treeCount; ++k) {
      nodes += std::size_t(v.trees[k].nodeCount);
      leaves += std::size_t(v.trees[k].leafCount);
    }
    treeNodes_.resize(nodes);
    treeLeaves_.resize(leaves);
    for (int k = 0; k < v.treeCount; ++k)
      for (int i = 0; i < v.trees[k].leafCount; ++i)
        leafSupports_.push_back(Supports(v.trees[k].leaves[i]));
    subObjects_.resize(objects_.size());
    subMorphs_.resize(morphs_.size());
    subTrees_.resize(trees_.size());
  }

  void Prune(PixelRect cell) {
    const SceneView<T>& v = flat_.View();
    const CameraView<T>& cam = v.camera;
    int used = 0;
    auto freeForm = [&](const FreeFormView<T>& ff, const Box<T>& slab) {
      const FreeFormView<T> r =
          PruneFreeForm(ff, Supports(ff), cam, cell, slab, perturbations_.data() + used);
      used += r.perturbationCount;
      return r;
    };
    for (int k = 0; k < v.objectCount; ++k) {
      Pruned<FreeFormView<T>>& o = objects_[std::size_t(k)];
      o.slabs = SlabsOf(cam, v.objects[k].bounds, cell);
      o.present = o.slabs.count > 0;
      if (!o.present) continue;
      o.view = freeForm(v.objects[k], o.slabs.whole);
      o.present = MayMeet(o.view, o.slabs);
    }
    for (int k = 0; k < v.morphCount; ++k) {
      Pruned<MorphView<T>>& o = morphs_[std::size_t(k)];
      o.slabs = SlabsOf(cam, v.morphs[k].bounds, cell);
      o.present = o.slabs.count > 0;
      if (!o.present) continue;
      o.view = v.morphs[k];
      o.view.from = freeForm(o.view.from, o.slabs.whole);
      o.view.to = freeForm(o.view.to, o.slabs.whole);
      o.present = MayMeet(o.view, o.slabs);
    }
    std::size_t nodes = 0, leaves = 0;
    for (int k = 0; k < v.treeCount; ++k) {
      const TreeView<T>& t = v.trees[k];
      Pruned<TreeView<T>>& o = trees_[std::size_t(k)];
      o.slabs = SlabsOf(cam, t.bounds, cell);
      o.present = o.slabs.count > 0;
      if (o.present) {
        o.view = PruneTree(t, leafSupports_.data() + leaves, cam, cell, o.slabs.whole,
                           treeNodes_.data() + nodes, treeLeaves_.data() + leaves,
                           perturbations_.data(), used);
        o.present = MayMeet(o.view, o.slabs);
      }
      nodes += std::size_t(t.nodeCount);
      leaves += std::size_t(t.leafCount);
    }
  }

  // The cell's scene restricted to the objects the subcell's rays may meet, in scene order.
  const SceneView<T>& Subcell(PixelRect sub) {
    view_ = flat_.View();
    const CameraView<T>& cam = view_.camera;
    kept_ = 0;
    auto select = [&](auto& pruned, auto& out, auto bounds, auto perturbationCount) {
      int count = 0;
      for (auto& o : pruned) {
        if (!o.present || !MayMeet(o.view, SlabsOf(cam, bounds(o.view), sub))) continue;
        out[std::size_t(count++)] = o.view;
        kept_ += perturbationCount(o.view);
      }
      return count;
    };
    auto boundsOf = [](const auto& view) { return view.bounds; };
    view_.objectCount = select(objects_, subObjects_, boundsOf,
                               [](const FreeFormView<T>& f) { return f.perturbationCount; });
    view_.morphCount = select(morphs_, subMorphs_, boundsOf, [](const MorphView<T>& m) {
      return m.from.perturbationCount + m.to.perturbationCount;
    });
    view_.treeCount = select(trees_, subTrees_, boundsOf, [](const TreeView<T>& t) {
      int n = 0;
      for (int i = 0; i < t.leafCount; ++i) n += t.leaves[i].perturbationCount;
      return n;
    });
    view_.objects = subObjects_.data();
    view_.morphs = subMorphs_.data();
    view_.trees = subTrees_.data();
    return view_;
  }

  // Perturbations the last Subcell's objects keep.
  std::size_t Kept() const { return kept_; }

 private:
  template <class View> struct Pruned {
    View view;
    CellSlabs<T> slabs;
    bool present = false;
  };

  const Box<T>* Supports(const FreeFormView<T>& ff) const {
    return ff.perturbationCount ? &flat_.SupportOf(ff.perturbations) : nullptr;
  }

  const FlatScene<T>& flat_;
  std::vector<Perturbation<T>> perturbations_;
  std::vector<Pruned<FreeFormView<T>>> objects_;
  std::vector<Pruned<MorphView<T>>> morphs_;
  std::vector<Pruned<TreeView<T>>> trees_;
  std::vector<TreeNode<T>> treeNodes_;
  std::vector<FreeFormView<T>> treeLeaves_;
  std::vector<const Box<T>*> leafSupports_;  // per tree leaf: its perturbations' supports
  std::vector<FreeFormView<T>> subObjects_;
  std::vector<MorphView<T>> subMorphs_;
  std::vector<TreeView<T>> subTrees_;
  SceneView<T> view_;
  std::size_t kept_ = 0;
};

PixelRect TileRect(const Tiling& tiling, int tile) {
  const int x0 = (tile % tiling.columns) * tiling.tileSize;
  const int y0 = (tile / tiling.columns) * tiling.tileSize;
  return {x0, y0, std::min(x0 + tiling.tileSize, tiling.width),
          std::min(y0 + tiling.tileSize, tiling.height)};
}

template <class T>
void RenderRect(const SceneView<T>& scene, const TraceSettings& trace, int width, PixelRect r,
                FrameBuffers& out) {
  for (int j = r.y0; j < r.y1; ++j) {
    for (int i = r.x0; i < r.x1; ++i) {
      const PixelResult<T> px = RenderPixel(scene, trace, i, j);
      const std::size_t idx = std::size_t(j) * std::size_t(width) + std::size_t(i);
      float* rgba = &out.rgba[idx * 4];
      rgba[0] = float(px.color.x);
      rgba[1] = float(px.color.y);
      rgba[2] = float(px.color.z);
      rgba[3] = float(px.alpha);
      if (out.HasDepth()) out.depth[idx] = float(px.depth);
      if (out.HasNormal()) {
        float* n = &out.normal[idx * 3];
        n[0] = float(px.normal.x);
        n[1] = float(px.normal.y);
        n[2] = float(px.normal.z);
      }
    }
  }
}

// A tile through the cells and subcells it overlaps; returns Σ kept perturbations × pixels.
template <class T>
std::uint64_t RenderPrunedTile(CellScene<T>& cells, const TraceSettings& trace, int width,
                               int height, PixelRect tile, FrameBuffers& out) {
  std::uint64_t active = 0;
  for (int cy = tile.y0 / kCellSize * kCellSize; cy < tile.y1; cy += kCellSize) {
    for (int cx = tile.x0 / kCellSize * kCellSize; cx < tile.x1; cx += kCellSize) {
      const PixelRect cell{cx, cy, std::min(cx + kCellSize, width),
                           std::min(cy + kCellSize, height)};
      const PixelRect part = Intersection(cell, tile);
      cells.Prune(cell);
      for (int sy = cy; sy < cell.y1; sy += kSubcellSize) {
        for (int sx = cx; sx < cell.x1; sx += kSubcellSize) {
          const PixelRect sub{sx, sy, std::min(sx + kSubcellSize, cell.x1),
                              std::min(sy + kSubcellSize, cell.y1)};
          const PixelRect pixels = Intersection(sub, part);
          if (Empty(pixels)) continue;
          const SceneView<T>& view = cells.Subcell(sub);
          active += cells.Kept() * std::uint64_t(pixels.x1 - pixels.x0) *
                    std::uint64_t(pixels.y1 - pixels.y0);
          RenderRect(view, trace, width, pixels, out);
        }
      }
    }
  }
  return active;
}

template <class T>
void RenderAll(const SceneData& scene, const RenderSettings& settings, const Tiling& tiling,
               const RenderControl& control, FrameBuffers& out) {
  const FlatScene<T> flat(scene);
  const SceneView<T>& view = flat.View();
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<std::uint64_t> activeSum{0};  // Σ over tiles of kept perturbations × tile pixels
  std::atomic<bool> stopped{false};
  std::mutex progressMutex;
  auto worker = [&] {
    CellScene<T> cells(flat);
    for (;;) {
      if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const int tile = next.fetch_add(1);
      if (tile >= tiling.Count()) return;
      const PixelRect rect = TileRect(tiling, tile);
      if (settings.prune) {
        activeSum += RenderPrunedTile(cells, settings.trace, tiling.width, tiling.height, rect, out);
      } else {
        activeSum += flat.PerturbationCount() * std::uint64_t(rect.x1 - rect.x0) *
                     std::uint64_t(rect.y1 - rect.y0);
        RenderRect(view, settings.trace, tiling.width, rect, out);
      }
      const int finished = done.fetch_add(1) + 1;
      if (control.progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        control.progress(finished, tiling.Count());
      }
    }
  };
  int threads = settings.threads > 0 ? settings.threads : int(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, tiling.Count()));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (stopped) throw Cancelled();
  if (control.stats) {
    const double pixels = double(tiling.width) * double(tiling.height);
    control.stats->activePerturbationsPerPixel = double(activeSum.load()) / pixels;
    control.stats->perturbationsPerPixel = double(flat.PerturbationCount());
  }
}

}  // namespace

FrameBuffers RenderFrame(const SceneData& sceneIn, const RenderSettings& settings,
                         const RenderControl& control) {
  if (settings.tileSize < 1) throw ValueError("tile size must be at least 1");
  if (settings.threads < 0) throw ValueError("thread count must not be negative");
  if (settings.trace.march.steps < 1) throw ValueError("march steps must be at least 1");
  if (settings.trace.march.bisections < 0) throw ValueError("march bisections must not be negative");
  SceneData scene = sceneIn;
  if (settings.width > 0 && settings.height > 0) {
    scene.width = settings.width;
    scene.height = settings.height;
  }
  scene.camera.width = scene.width;
  scene.camera.height = scene.height;

  FrameBuffers out;
  out.width = scene.width;
  out.height = scene.height;
  const std::size_t pixels = std::size_t(scene.width) * std::size_t(scene.height);
  out.rgba.assign(pixels * 4, 0.0f);
  if (settings.depth) out.depth.assign(pixels, 0.0f);
  if (settings.normal) out.normal.assign(pixels * 3, 0.0f);

  const int tile = settings.tileSize;
  const Tiling tiling{scene.width, scene.height, tile, (scene.width + tile - 1) / tile,
                      (scene.height + tile - 1) / tile};
  if (settings.precision == Precision::Float)
    RenderAll<float>(scene, settings, tiling, control, out);
  else
    RenderAll<double>(scene, settings, tiling, control, out);
  return out;
}

}  // namespace fm
