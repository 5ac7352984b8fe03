// The CUDA renderer beside the CPU renderer on the same machine: every method and precision, at
// each size, the first frame of each clip. Prints one table row per configuration, then a table
// of the device's frames overlapping a host step that stands for the encoder.
// Usage: gpu_bench [--sizes WxH,...] [--repeat N] [--cpu-repeat N] [--no-cpu] CLIP...
// Each configuration is rendered once on each backend to warm up, then N times; medians are
// reported. Exit status 3 when no CUDA device can render (the message says why).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "anim/clip.h"
#include "core/error.h"
#include "render_cpu/renderer.h"
#include "render_cuda/cuda_renderer.h"

namespace {

struct Size {
  int width, height;
};

struct Options {
  std::vector<Size> sizes = {{1920, 1080}, {3840, 2160}};
  int repeat = 10, cpuRepeat = 2;
  bool cpu = true;
  std::vector<std::string> clips;
};

int Usage() {
  std::fprintf(stderr,
               "usage: gpu_bench [--sizes WxH,...] [--repeat N] [--cpu-repeat N] [--no-cpu] "
               "CLIP...\n");
  return 2;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

const char* MethodName(fm::Method m) {
  return m == fm::Method::Exact ? "exact" : m == fm::Method::March ? "march" : "interval";
}

struct GpuTimes {
  double kernelMs, frameMs, pipelinedMs;
};

// kernel: pruning and pixels on the device; frame: one Submit + Wait (upload, kernels, copy back
// to pinned memory, copy into FrameBuffers); pipelined: per frame with two frames in flight.
GpuTimes TimeGpu(const fm::SceneData& scene, const fm::RenderSettings& s, int repeat) {
  fm::CudaSequence seq(s);
  seq.Submit(scene);
  seq.Wait();  // warm-up: buffers grow to this size once
  std::vector<double> kernel, frame;
  for (int r = 0; r < repeat; ++r) {
    double k = 0;
    const auto t0 = std::chrono::steady_clock::now();
    seq.Submit(scene);
    seq.Wait(nullptr, &k);
    frame.push_back(Ms(t0, std::chrono::steady_clock::now()));
    kernel.push_back(k);
  }
  const auto t0 = std::chrono::steady_clock::now();
  seq.Submit(scene);
  for (int r = 0; r < repeat; ++r) {
    if (r + 1 < repeat) seq.Submit(scene);
    seq.Wait();
  }
  const double pipelined = Ms(t0, std::chrono::steady_clock::now()) / repeat;
  return {Median(kernel), Median(frame), pipelined};
}

// Per frame with a host step of `hostMs` after each Wait, the CPU kept busy as an encoder keeps
// it: one frame at a time (Submit, Wait, step), and with the next frame queued before the step,
// as the command line's frame source does. With the overlap the second is near the larger of the
// step and the device's frame, not their sum.
struct OverlapTimes {
  double serialMs, queuedMs;
};

OverlapTimes TimeOverlap(const fm::SceneData& scene, const fm::RenderSettings& s, double hostMs,
                         int frames) {
  fm::CudaSequence seq(s);
  seq.Submit(scene);
  seq.Wait();
  auto step = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    while (Ms(t0, std::chrono::steady_clock::now()) < hostMs) {
    }
  };
  auto t0 = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    seq.Submit(scene);
    seq.Wait();
    step();
  }
  const double serial = Ms(t0, std::chrono::steady_clock::now()) / frames;
  t0 = std::chrono::steady_clock::now();
  seq.Submit(scene);
  for (int f = 0; f < frames; ++f) {
    if (f + 1 < frames) seq.Submit(scene);
    seq.Wait();
    step();
  }
  return {serial, Ms(t0, std::chrono::steady_clock::now()) / frames};
}

double TimeCpu(const fm::SceneData& scene, const fm::RenderSettings& s, int repeat) {
  std::vector<double> ms;
  for (int r = 0; r <= repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    fm::RenderFrame(scene, s);
    if (r > 0) ms.push_back(Ms(t0, std::chrono::steady_clock::now()));
  }
  return Median(ms);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> const char* { return a + 1 < argc ? argv[++a] : nullptr; };
    if (arg == "--sizes") {
      const char* v = value();
      if (!v) return Usage();
      o.sizes.clear();
      for (const char* p = v; *p;) {
        Size size;
        int used = 0;
        if (std::sscanf(p, "%dx%d%n", &size.width, &size.height, &used) != 2) return Usage();
        o.sizes.push_back(size);
        p += used;
        if (*p == ',') ++p;
      }
    } else if (arg == "--repeat" || arg == "--cpu-repeat") {
      const char* v = value();
      if (!v || std::atoi(v) < 1) return Usage();
      (arg == "--repeat" ? o.repeat : o.cpuRepeat) = std::atoi(v);
    } else if (arg == "--no-cpu") {
      o.cpu = false;
    } else if (arg.rfind("--", 0) == 0) {
      return Usage();
    } else {
      o.clips.push_back(arg);
    }
  }
  if (o.clips.empty()) return Usage();
  if (!fm::CudaAvailable()) {
    std::fprintf(stderr, "gpu_bench: %s\n", fm::CudaDeviceDescription().c_str());
    return 3;
  }
  try {
    std::printf("GPU: %s; CPU: %u hardware threads; medians of %d warm GPU runs and %d CPU runs\n\n",
                fm::CudaDeviceDescription().c_str(), std::thread::hardware_concurrency(), o.repeat,
                o.cpuRepeat);
    std::printf("| clip | size | method | precision | GPU kernel ms | GPU frame ms | "
                "GPU pipelined ms | CPU ms | CPU/GPU kernel |\n");
    std::printf("|---|---|---|---|---:|---:|---:|---:|---:|\n");
    // Each clip's first frame, named by its file.
    std::vector<std::pair<std::string, fm::SceneData>> scenes;
    for (const std::string& path : o.clips) {
      const fm::Clip clip = fm::LoadClipFile(path);
      scenes.emplace_back(path.substr(path.find_last_of('/') + 1),
                          clip.SceneAt(clip.Frames().first));
    }
    for (const auto& [name, scene] : scenes) {
      for (const Size& size : o.sizes) {
        for (fm::Method method : {fm::Method::Exact, fm::Method::March, fm::Method::Interval}) {
          for (fm::Precision precision : {fm::Precision::Double, fm::Precision::Float}) {
            fm::RenderSettings s;
            s.trace.method = method;
            s.precision = precision;
            s.width = size.width;
            s.height = size.height;
            const GpuTimes gpu = TimeGpu(scene, s, o.repeat);
            const double cpu = o.cpu ? TimeCpu(scene, s, o.cpuRepeat) : 0.0;
            char ratio[32] = "-";
            if (o.cpu && gpu.kernelMs > 0) std::snprintf(ratio, sizeof ratio, "%.0f×", cpu / gpu.kernelMs);
            std::printf("| %s | %dx%d | %s | %s | %.3f | %.2f | %.2f | %s | %s |\n", name.c_str(),
                        size.width, size.height, MethodName(method),
                        precision == fm::Precision::Float ? "float" : "double", gpu.kernelMs,
                        gpu.frameMs, gpu.pipelinedMs,
                        o.cpu ? std::to_string(int(cpu + 0.5)).c_str() : "-", ratio);
            std::fflush(stdout);
          }
        }
      }
    }
    // The device working while the host encodes: exact in double, a 30 ms host step (about what
    // libx264 takes per 1280x720 frame on two cores, docs/PERFORMANCE.md "Video").
    constexpr double kHostMs = 30.0;
    std::printf("\nOverlap: per frame with a %.0f ms host step after each frame, exact, double\n\n",
                kHostMs);
    std::printf("| clip | size | one at a time ms | next queued ms |\n|---|---|---:|---:|\n");
    for (const auto& [name, scene] : scenes) {
      for (const Size& size : o.sizes) {
        fm::RenderSettings s;
        s.trace.method = fm::Method::Exact;
        s.precision = fm::Precision::Double;
        s.width = size.width;
        s.height = size.height;
        const OverlapTimes t = TimeOverlap(scene, s, kHostMs, o.repeat);
        std::printf("| %s | %dx%d | %.2f | %.2f |\n", name.c_str(), size.width, size.height,
                    t.serialMs, t.queuedMs);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpu_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
