// Renders scenes with every method (exact; march and interval at their default settings) and
// precision, and prints time per frame and throughput.
// Usage: render_bench [--size WxH] [--repeat N] [--threads N] [--steps N] [--no-prune] SCENE...
// Each configuration is rendered once to warm up, then N times; the median is reported.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "anim/scene_build.h"
#include "bench/bench_args.h"
#include "anim/scene_loader.h"
#include "core/error.h"
#include "render_cpu/renderer.h"
#include "tools/freemorph/setting_names.h"

namespace {

struct Options {
  int width = 1920, height = 1080, repeat = 3, threads = 0, steps = 0;
  bool prune = true;
  std::vector<std::string> scenes;
};

int Usage() {
  std::fprintf(stderr,
               "usage: render_bench [--size WxH] [--repeat N] [--threads N] [--steps N] [--no-prune] "
               "SCENE...\n");
  return 2;
}

// The median time of `repeat` renders after a warm-up; `hits` and `stats` from the warm-up.
double RenderMs(const fm::SceneData& scene, const fm::RenderSettings& settings, int repeat,
                std::size_t& hits, fm::RenderStats& stats) {
  fm::RenderControl control;
  control.stats = &stats;
  const fm::FrameBuffers frame = fm::RenderFrame(scene, settings, control);
  hits = 0;
  for (std::size_t p = 3; p < frame.rgba.size(); p += 4) hits += frame.rgba[p] > 0.5f;
  // MedianMs warms up once more: the frame above is the one whose hits are counted.
  return fm::bench::MedianMs(repeat, [&] { (void)fm::RenderFrame(scene, settings, control); });
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  const std::vector<fm::bench::Flag> flags = {
      fm::bench::SizeFlag(opt.width, opt.height), fm::bench::IntFlag("--repeat", opt.repeat, 1),
      fm::bench::IntFlag("--threads", opt.threads, 0), fm::bench::IntFlag("--steps", opt.steps, 1),
      fm::bench::Switch("--no-prune", opt.prune, false)};
  if (!fm::bench::ReadArgs(argc, argv, flags, &opt.scenes)) return Usage();
  if (opt.scenes.empty()) return Usage();
  std::printf(
      "| scene | method | precision | ms/frame | Mpixel/s | hit pixels | perturbations/pixel |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|\n");
  for (const std::string& path : opt.scenes) {
    fm::SceneData scene;
    try {
      scene = fm::BuildScene(fm::LoadSceneFile(path));
    } catch (const fm::ConfigError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 3;
    }
    const char* name = std::strrchr(path.c_str(), '/');
    name = name ? name + 1 : path.c_str();
    for (fm::Method method : {fm::Method::Exact, fm::Method::March, fm::Method::Interval}) {
      for (fm::Precision precision : {fm::Precision::Double, fm::Precision::Float}) {
        fm::RenderSettings s;
        s.trace.method = method;
        if (opt.steps > 0) s.trace.march.steps = opt.steps;
        s.precision = precision;
        s.threads = opt.threads;
        s.prune = opt.prune;
        s.width = opt.width;
        s.height = opt.height;
        std::size_t hits = 0;
        fm::RenderStats stats;
        const double ms = RenderMs(scene, s, opt.repeat, hits, stats);
        std::printf("| %s | %s | %s | %.1f | %.2f | %zu | %.2f of %.0f |\n", name,
                    fm::cli::MethodName(method), fm::cli::PrecisionName(precision), ms,
                    double(opt.width) * opt.height / (ms * 1e3), hits,
                    stats.activePerturbationsPerPixel, stats.perturbationsPerPixel);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
