#include "render_cpu/renderer.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "core/cell_scene.h"
#include "core/error.h"
#include "core/render_pixel.h"
#include "render_cpu/texture_pass.h"

namespace fm {
namespace {

struct Tiling {
  int width, height, tileSize, columns, rows;

  int Count() const { return columns * rows; }
};

PixelRect Intersection(PixelRect a, PixelRect b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

bool Empty(PixelRect r) { return r.x0 >= r.x1 || r.y0 >= r.y1; }

// The storage core/cell_scene.h prunes into, for one cell and one subcell at a time. It is per
// worker and sized once, so pruning allocates nothing per cell.
template <class T> class CellScene {
 public:
  explicit CellScene(const FlatScene<T>& flat) {
    const SceneView<T>& v = flat.View();
    const CellCapacity c = CapacityOf(v);
    // FlatScene appends every perturbation in view order, so the first view that has any
    // starts the array that SupportOf indexes.
    const Perturbation<T>* first = nullptr;
    auto find = [&](const FreeFormView<T>& ff) {
      if (!first && ff.perturbationCount) first = ff.perturbations;
    };
    for (int k = 0; k < v.objectCount; ++k) find(v.objects[k]);
    for (int k = 0; k < v.morphCount; ++k) {
      find(v.morphs[k].from);
      find(v.morphs[k].to);
    }
    for (int k = 0; k < v.treeCount; ++k)
      for (int i = 0; i < v.trees[k].leafCount; ++i) find(v.trees[k].leaves[i]);
    input_ = {v, first, first ? &flat.SupportOf(first) : nullptr, nullptr};
    for (int k = 0; k < v.treeCount; ++k)
      for (int i = 0; i < v.trees[k].leafCount; ++i)
        leafSupports_.push_back(SupportsOf(input_, v.trees[k].leaves[i]));
    input_.leafSupports = leafSupports_.data();
    perturbations_.resize(std::size_t(c.perturbations));
    objects_.resize(std::size_t(c.objects));
    morphs_.resize(std::size_t(c.morphs));
    trees_.resize(std::size_t(c.trees));
    treeNodes_.resize(std::size_t(c.treeNodes));
    treeLeaves_.resize(std::size_t(c.treeLeaves));
    subObjects_.resize(objects_.size());
    subMorphs_.resize(morphs_.size());
    subTrees_.resize(trees_.size());
    cell_ = {perturbations_.data(), objects_.data(), morphs_.data(),
             trees_.data(),         treeNodes_.data(), treeLeaves_.data()};
    sub_ = {subObjects_.data(), subMorphs_.data(), subTrees_.data()};
  }

  void Prune(PixelRect cell) { PruneCell(input_, cell, cell_); }

  // The cell's scene restricted to the objects the subcell's rays may meet, in scene order.
  const SceneView<T>& Subcell(PixelRect sub) {
    int kept = 0;
    view_ = SelectSubcell(input_, cell_, sub, sub_, kept);
    kept_ = std::size_t(kept);
    return view_;
  }

  // Perturbations the last Subcell's objects keep.
  std::size_t Kept() const { return kept_; }

 private:
  PruneInput<T> input_;
  std::vector<const Box<T>*> leafSupports_;  // per tree leaf: its perturbations' supports
  std::vector<Perturbation<T>> perturbations_;
  std::vector<PrunedObject<FreeFormView<T>, T>> objects_;
  std::vector<PrunedObject<MorphView<T>, T>> morphs_;
  std::vector<PrunedObject<TreeView<T>, T>> trees_;
  std::vector<TreeNode<T>> treeNodes_;
  std::vector<FreeFormView<T>> treeLeaves_;
  std::vector<FreeFormView<T>> subObjects_;
  std::vector<MorphView<T>> subMorphs_;
  std::vector<TreeView<T>> subTrees_;
  CellStore<T> cell_;
  SubcellStore<T> sub_;
  SceneView<T> view_;
  std::size_t kept_ = 0;
};

PixelRect TileRect(const Tiling& tiling, int tile) {
  const int x0 = (tile % tiling.columns) * tiling.tileSize;
  const int y0 = (tile / tiling.columns) * tiling.tileSize;
  return {x0, y0, std::min(x0 + tiling.tileSize, tiling.width),
          std::min(y0 + tiling.tileSize, tiling.height)};
}

// The texture pass a worker hands the pixels of textured objects to (TexturedHit), when the
// scene has any: a tile's are kept in `pending` as it renders and coloured when its geometry is
// done, so that the tracing and the pass each run on their own, with their code and data in the
// cache, rather than in turns at every pixel; those the pass leaves go to `left`, for its end.
// While the pass's lookups are being built (on one of the workers, as the others trace), the
// hits wait in `pending`.
struct HitSink {
  const TexturePass* pass = nullptr;
  std::vector<TexturedHit>* pending = nullptr;
  std::vector<TexturedHit>* left = nullptr;

  // With `wait`, waits for the lookups first; else leaves the hits pending until they are built.
  void ColourPending(bool wait = false) const {
    if (!pass || pending->empty()) return;
    if (!pass->Ready() && !wait) return;
    if (pass->WaitReady())
      for (const TexturedHit& hit : *pending)
        if (!pass->Colour(hit)) left->push_back(hit);
    pending->clear();
  }
};

template <class T>
void RenderRect(const SceneView<T>& scene, const TraceSettings& trace, int width, PixelRect r,
                const HitSink& sink, FrameBuffers& out) {
  for (int j = r.y0; j < r.y1; ++j) {
    for (int i = r.x0; i < r.x1; ++i) {
      Ray<T> ray;
      MaterialView<T> material;
      PixelResult<T> px = TracePixel(scene, trace, i, j, ray, material);
      const std::size_t idx = std::size_t(j) * std::size_t(width) + std::size_t(i);
      bool textured = false;
      TexturedHit hit;
      if (sink.pass && sink.pass->Textures(px.object)) {
        hit.pixel = std::uint32_t(idx);
        hit.object = px.object;
        hit.depth = float(px.depth);
        for (int c = 0; c < 3; ++c) hit.normal[c] = float(px.normal[c]);
        // The pass shades the pixel with its texture's colour: shading it here would be lost.
        textured = Colourable(hit);
      }
      if (px.object >= 0 && !textured) px.color = ShadePixel(scene, ray, px, material);
      float* rgba = &out.rgba[idx * 4];
      rgba[0] = float(px.color.x);
      rgba[1] = float(px.color.y);
      rgba[2] = float(px.color.z);
      rgba[3] = float(px.alpha);
      if (out.HasDepth()) out.depth[idx] = float(px.depth);
      if (!out.object.empty()) out.object[idx] = px.object;
      if (out.HasNormal()) {
        float* n = &out.normal[idx * 3];
        n[0] = float(px.normal.x);
        n[1] = float(px.normal.y);
        n[2] = float(px.normal.z);
      }
      if (textured) sink.pending->push_back(hit);
    }
  }
}

// A tile through the cells and subcells it overlaps; returns Σ kept perturbations × pixels.
template <class T>
std::uint64_t RenderPrunedTile(CellScene<T>& cells, const TraceSettings& trace, int width,
                               int height, PixelRect tile, const HitSink& sink,
                               FrameBuffers& out) {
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
          RenderRect(view, trace, width, pixels, sink, out);
        }
      }
    }
  }
  return active;
}

template <class T>
void RenderAll(const SceneData& scene, const RenderSettings& settings, const Tiling& tiling,
               const RenderControl& control, TexturePass* pass, std::vector<TexturedHit>& left,
               FrameBuffers& out) {
  const FlatScene<T> flat(scene);
  const SceneView<T>& view = flat.View();
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<std::uint64_t> activeSum{0};  // Σ over tiles of kept perturbations × tile pixels
  std::atomic<bool> stopped{false};
  std::mutex progressMutex, leftMutex;
  // The calling thread builds the texture pass's lookups first, while the others trace: on its
  // own a build streams through the sample meshes and gains little from a second thread, which
  // the tracing uses fully.
  auto worker = [&](bool buildsPass) {
    if (buildsPass && pass) pass->BuildLookups();
    CellScene<T> cells(flat);
    std::vector<TexturedHit> workerPending;
    std::vector<TexturedHit> workerLeft;  // in no particular order: each pixel is independent
    const HitSink sink{pass, &workerPending, &workerLeft};
    auto keepLeft = [&] {
      const std::lock_guard<std::mutex> lock(leftMutex);
      left.insert(left.end(), workerLeft.begin(), workerLeft.end());
    };
    for (;;) {
      if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const int tile = next.fetch_add(1);
      if (tile >= tiling.Count()) {
        sink.ColourPending(/*wait=*/true);
        return keepLeft();
      }
      const PixelRect rect = TileRect(tiling, tile);
      if (settings.prune) {
        activeSum += RenderPrunedTile(cells, settings.trace, tiling.width, tiling.height, rect,
                                      sink, out);
      } else {
        activeSum += flat.PerturbationCount() * std::uint64_t(rect.x1 - rect.x0) *
                     std::uint64_t(rect.y1 - rect.y0);
        RenderRect(view, settings.trace, tiling.width, rect, sink, out);
      }
      sink.ColourPending();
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
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, false);
  // A failed build marks the pass's lookups failed, so that no worker waits for them.
  std::exception_ptr failure;
  try {
    worker(true);
  } catch (...) {
    failure = std::current_exception();
    stopped = true;
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (stopped) throw Cancelled();
  if (control.stats) {
    const double pixels = double(tiling.width) * double(tiling.height);
    control.stats->activePerturbationsPerPixel = double(activeSum.load()) / pixels;
    control.stats->perturbationsPerPixel = double(flat.PerturbationCount());
  }
}

}  // namespace

namespace {

// The frame's width and height: the settings' where they give both, else the scene's.
std::pair<int, int> FrameSize(const SceneData& scene, const RenderSettings& settings) {
  if (settings.width > 0 && settings.height > 0) return {settings.width, settings.height};
  return {scene.width, scene.height};
}

}  // namespace

SceneData SizedScene(const SceneData& sceneIn, const RenderSettings& settings) {
  SceneData scene = sceneIn;
  std::tie(scene.width, scene.height) = FrameSize(sceneIn, settings);
  scene.camera.width = scene.width;
  scene.camera.height = scene.height;
  return scene;
}

void CheckTraceSettings(const TraceSettings& trace) {
  if (trace.march.steps < 1) throw ValueError("march steps must be at least 1");
  if (trace.march.bisections < 0) throw ValueError("march bisections must not be negative");
}

FrameBuffers RenderFrame(const SceneData& sceneIn, const RenderSettings& settings,
                         const RenderControl& control) {
  if (settings.tileSize < 1) throw ValueError("tile size must be at least 1");
  if (settings.threads < 0) throw ValueError("thread count must not be negative");
  CheckTraceSettings(settings.trace);
  // The scene at the frame's size: copied only where the settings or its camera make it differ
  // (a copy of a textured scene copies its sample meshes, megabytes a frame).
  const auto [width, height] = FrameSize(sceneIn, settings);
  const bool sized = width == sceneIn.width && height == sceneIn.height &&
                     sceneIn.camera.width == width && sceneIn.camera.height == height;
  std::optional<SceneData> copy;
  if (!sized) copy = SizedScene(sceneIn, settings);
  const SceneData& scene = copy ? *copy : sceneIn;

  FrameBuffers out;
  out.width = scene.width;
  out.height = scene.height;
  const std::size_t pixels = std::size_t(scene.width) * std::size_t(scene.height);
  out.rgba.assign(pixels * 4, 0.0f);
  if (settings.depth) out.depth.assign(pixels, 0.0f);
  if (settings.normal) out.normal.assign(pixels * 3, 0.0f);
  if (settings.object) out.object.assign(pixels, -1);
  // The texture pass gets the pixels of textured objects tile by tile as the tiles render, and
  // at the end those it could not colour then.
  std::unique_ptr<TexturePass> pass;
  if (!scene.textured.empty())
    pass = std::make_unique<TexturePass>(scene, out, settings.threads, settings.uv,
                                         /*buildNow=*/false);
  std::vector<TexturedHit> left;

  const int tile = settings.tileSize;
  const Tiling tiling{scene.width, scene.height, tile, (scene.width + tile - 1) / tile,
                      (scene.height + tile - 1) / tile};
  if (settings.precision == Precision::Float)
    RenderAll<float>(scene, settings, tiling, control, pass.get(), left, out);
  else
    RenderAll<double>(scene, settings, tiling, control, pass.get(), left, out);
  if (pass) pass->Finish(left);
  pass.reset();
  return out;
}

}  // namespace fm
