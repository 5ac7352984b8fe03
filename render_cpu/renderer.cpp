#include "render_cpu/renderer.h"

#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/render_pixel.h"

namespace fm {
namespace {

struct Tiling {
  int width, height, tileSize, columns, rows;

  int Count() const { return columns * rows; }
};

template <class T>
void RenderTile(const SceneView<T>& scene, const TraceSettings& trace, const Tiling& tiling,
                int tile, FrameBuffers& out) {
  const int x0 = (tile % tiling.columns) * tiling.tileSize;
  const int y0 = (tile / tiling.columns) * tiling.tileSize;
  const int x1 = std::min(x0 + tiling.tileSize, tiling.width);
  const int y1 = std::min(y0 + tiling.tileSize, tiling.height);
  for (int j = y0; j < y1; ++j) {
    for (int i = x0; i < x1; ++i) {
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
  std::atomic<bool> stopped{false};
  std::mutex progressMutex;
  auto worker = [&] {
    for (;;) {
      if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const int tile = next.fetch_add(1);
      if (tile >= tiling.Count()) return;
      RenderTile(view, settings.trace, tiling, tile, out);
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
