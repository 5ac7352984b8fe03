#pragma once
// The CPU renderer: launches core's per-pixel kernel over tiles on a pool of threads. Every pixel
// is computed by the same code whatever thread or tile it falls in, so the output is bit-identical
// for any thread count and tile size.
#include <atomic>
#include <functional>

#include "core/intersect.h"
#include "core/scene.h"
#include "render_cpu/frame.h"

namespace fm {

enum class Precision { Float, Double };

struct RenderSettings {
  TraceSettings trace;
  Precision precision = Precision::Double;
  int threads = 0;     // 0: one per hardware thread
  int tileSize = 32;   // pixels per tile side
  int width = 0;       // 0: the scene's size
  int height = 0;
  bool prune = true;    // per image cell, evaluate only what its rays can meet (core/prune.h)
  bool depth = false;   // fill FrameBuffers::depth
  bool normal = false;  // fill FrameBuffers::normal
  bool object = false;  // fill FrameBuffers::object
  bool uv = false;      // fill FrameBuffers::uv (when the scene has a textured object)
};

// What a render evaluated, for benchmarks and `info`.
struct RenderStats {
  // Perturbations each pixel's rays had to consider, summed over objects (morphs count both
  // ends), averaged over the image: with pruning, only those whose support reaches the tile.
  double activePerturbationsPerPixel = 0;
  double perturbationsPerPixel = 0;  // the same without pruning: every perturbation
};

struct RenderControl {
  const std::atomic<bool>* cancel = nullptr;           // set to stop; the render throws Cancelled
  std::function<void(int tilesDone, int tiles)> progress;  // called from worker threads, serialised
  RenderStats* stats = nullptr;                        // filled when given
};

// The scene at the settings' size (the scene's own when width or height is 0), its camera sized
// to match: what every backend renders.
SceneData SizedScene(const SceneData& scene, const RenderSettings& settings);

// Throws ValueError for trace settings out of range (march steps and bisections), the checks every
// backend shares.
void CheckTraceSettings(const TraceSettings& trace);

// Throws ValueError for settings out of range, Cancelled when stopped.
FrameBuffers RenderFrame(const SceneData& scene, const RenderSettings& settings,
                         const RenderControl& control = {});

}  // namespace fm
