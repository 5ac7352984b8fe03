#include "render_cpu/renderer.h"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/render_pixel.h"
#include "core/tile_cull.h"

namespace fm {
namespace {

struct Tiling {
  int width, height, tileSize, columns, rows;

  int Count() const { return columns * rows; }
};

// The scene as one tile sees it: each object keeps only the perturbations whose support the
// tile's rays can meet. Storage is per worker and sized once, so pruning allocates nothing per
// tile.
template <class T> class TileScene {
 public:
  explicit TileScene(const FlatScene<T>& flat) : flat_(flat) {
    const SceneView<T>& v = flat.View();
    perturbations_.resize(flat.PerturbationCount());
    objects_.resize(std::size_t(v.objectCount));
    morphs_.resize(std::size_t(v.morphCount));
  }

  // Perturbations kept by the last Prune, over all objects.
  std::size_t Kept() const { return kept_; }

  const SceneView<T>& Prune(PixelRect rect) {
    view_ = flat_.View();
    std::size_t used = 0;
    auto prune = [&](const FreeFormView<T>& ff) {
      FreeFormView<T> out = ff;
      out.perturbations = perturbations_.data() + used;
      out.perturbationCount = 0;
      for (int i = 0; i < ff.perturbationCount; ++i) {
        const Perturbation<T>& p = ff.perturbations[i];
        if (BoxMayCoverPixels(view_.camera, flat_.SupportOf(&p), rect)) {
          perturbations_[used++] = p;
          ++out.perturbationCount;
        }
      }
      return out;
    };
    for (int k = 0; k < view_.objectCount; ++k) objects_[std::size_t(k)] = prune(view_.objects[k]);
    for (int k = 0; k < view_.morphCount; ++k) {
      MorphView<T> m = view_.morphs[k];
      m.from = prune(m.from);
      m.to = prune(m.to);
      morphs_[std::size_t(k)] = m;
    }
    view_.objects = objects_.data();
    view_.morphs = morphs_.data();
    kept_ = used;
    return view_;
  }

 private:
  const FlatScene<T>& flat_;
  std::vector<Perturbation<T>> perturbations_;
  std::vector<FreeFormView<T>> objects_;
  std::vector<MorphView<T>> morphs_;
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
void RenderTile(const SceneView<T>& scene, const TraceSettings& trace, const Tiling& tiling,
                PixelRect r, FrameBuffers& out) {
  for (int j = r.y0; j < r.y1; ++j) {
    for (int i = r.x0; i < r.x1; ++i) {
      const PixelResult<T> px = RenderPixel(scene, trace, i, j);
      const std::size_t idx = std::size_t(j) * std::size_t(tiling.width) + std::size_t(i);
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
    TileScene<T> tileScene(flat);
    for (;;) {
      if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const int tile = next.fetch_add(1);
      if (tile >= tiling.Count()) return;
      const PixelRect rect = TileRect(tiling, tile);
      const SceneView<T>& tileView = settings.prune ? tileScene.Prune(rect) : view;
      const std::uint64_t kept = settings.prune ? tileScene.Kept() : flat.PerturbationCount();
      activeSum += kept * std::uint64_t(rect.x1 - rect.x0) * std::uint64_t(rect.y1 - rect.y0);
      RenderTile(tileView, settings.trace, tiling, rect, out);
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
