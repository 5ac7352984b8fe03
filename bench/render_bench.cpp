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

double MedianMs(const fm::SceneData& scene, const fm::RenderSettings& settings, int repeat,
                std::size_t& hits, fm::RenderStats& stats) {
  std::vector<double> ms;
  for (int r = 0; r <= repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    fm::RenderControl control;
    control.stats = &stats;
    const fm::FrameBuffers frame = fm::RenderFrame(scene, settings, control);
    const auto t1 = std::chrono::steady_clock::now();
    if (r == 0) {  // warm-up run
      hits = 0;
      for (std::size_t p = 3; p < frame.rgba.size(); p += 4) hits += frame.rgba[p] > 0.5f;
      continue;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--size") {
      const char* v = value();
      if (!v || std::sscanf(v, "%dx%d", &opt.width, &opt.height) != 2) return Usage();
    } else if (a == "--repeat") {
      const char* v = value();
      if (!v || (opt.repeat = std::atoi(v)) < 1) return Usage();
    } else if (a == "--threads") {
      const char* v = value();
      if (!v) return Usage();
      opt.threads = std::atoi(v);
    } else if (a == "--steps") {
      const char* v = value();
      if (!v) return Usage();
      opt.steps = std::atoi(v);
    } else if (a == "--no-prune") {
      opt.prune = false;
    } else if (a.rfind("--", 0) == 0) {
      return Usage();
    } else {
      opt.scenes.push_back(a);
    }
  }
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
        const double ms = MedianMs(scene, s, opt.repeat, hits, stats);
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
