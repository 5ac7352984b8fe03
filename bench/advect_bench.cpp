// Advects texture samples over a free form (an ellipsoid with 8 moving perturbations) with the
// Stick and Jitter fields, and prints the time per frame.
// Usage: advect_bench [--frames N] [--threads N] [--samples N] [--amplitude A] [--scale S]
// The spacing is chosen so that about N samples (default 100000) are seeded; each of the frames
// (default 50) is timed, and the median is reported. The jitter moves samples by up to about
// A spacings per frame (default 0.1) with features S object units across (default 0.3).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "anim/advection.h"
#include "bench/bench_args.h"
#include "core/error.h"
#include "core/shapes.h"

namespace {

using V = fm::Vec3<double>;

struct Options {
  int frames = 50, threads = 0, samples = 100000;
  double amplitude = 0.1, scale = 0.3;
};

int Usage() {
  std::fprintf(stderr,
               "usage: advect_bench [--frames N] [--threads N] [--samples N] [--amplitude A] "
               "[--scale S]\n");
  return 2;
}

// The ellipsoid (1, 0.8, 0.6) with 4 bumps and 4 dents on its surface, each circling its own
// centre, 0.05 away, once per 100 frames.
fm::AdvectionFrame Frame(int frame, double jitterAmplitude, double jitterScale) {
  const fm::Quadric<double> unit = fm::SphereQuadric(V(0.0), 1.0);
  const V radii(1.0, 0.8, 0.6);
  fm::AdvectionFrame f;
  f.degree = 3;
  f.placements.push_back(fm::AffineFromTrs(V(0.0), V(0.0), radii));
  for (int i = 0; i < 8; ++i) {
    const double polar = 0.4 + 2.4 * i / 7.0, azimuth = 2.3 * i;
    const V onUnit(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                   std::cos(polar));
    const double phase = fm::kTwoPi * frame / 100.0 + i;
    const V center = radii * onUnit + 0.05 * V(std::cos(phase), std::sin(phase), 0.0);
    f.placements.push_back(fm::AffineFromTrs(center, V(0.0), V(0.25 + 0.02 * i)));
  }
  f.base = fm::ToWorld(unit, f.placements[0]);
  for (int i = 0; i < 8; ++i)
    f.perturbations.push_back({fm::ToWorld(unit, f.placements[size_t(i) + 1]), i % 2 ? -1.5 : 2.0});
  // The ellipsoid's box grown by the largest perturbation's radius (0.39) and its circle (0.05):
  // the seeding grid covers no more than the solid needs.
  f.bounds = {-(radii + V(0.45)), radii + V(0.45)};
  fm::FieldParams stick;
  stick.kind = fm::FieldKind::Stick;
  fm::FieldParams jitter;
  jitter.kind = fm::FieldKind::Jitter;
  jitter.amplitude = jitterAmplitude;
  jitter.scale = jitterScale;
  jitter.seed = 1;
  f.fields = {stick, jitter};
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  const std::vector<fm::bench::Flag> flags = {
      fm::bench::IntFlag("--frames", opt.frames, 1),
      fm::bench::IntFlag("--threads", opt.threads, 0),
      fm::bench::IntFlag("--samples", opt.samples, 100),
      fm::bench::NumberFlag("--amplitude", opt.amplitude, [](double x) { return x >= 0.0; }),
      fm::bench::NumberFlag("--scale", opt.scale, [](double x) { return x > 0.0; })};
  if (!fm::bench::ReadArgs(argc, argv, flags)) return Usage();
  fm::AdvectionSettings settings;
  settings.threads = opt.threads;
  const fm::ChartSpec spec;
  try {
    // The count goes as spacing⁻²: one coarse seeding tells the spacing for the target.
    settings.spacing = 0.05;
    const double coarse =
        double(fm::Advection(Frame(0, 0.0, opt.scale), spec, settings).Samples().positions.size());
    settings.spacing *= std::sqrt(coarse / opt.samples);
    const double amplitude = opt.amplitude * settings.spacing;
    fm::Advection adv(Frame(0, amplitude, opt.scale), spec, settings);
    const size_t seeded = adv.Samples().positions.size();
    std::vector<fm::AdvectionFrame> frames;
    for (int f = 1; f <= opt.frames; ++f) frames.push_back(Frame(f, amplitude, opt.scale));
    std::vector<double> ms;
    fm::MeshEdits edits;
    // Processor time of all threads, and of the calling thread alone, which a loaded machine
    // inflates far less than wall time. The calling thread takes the first share of every
    // parallel part and all of the rest, so its time is about the frame time on idle cores.
    const auto ThreadMs = [] {
      timespec ts;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
    };
    const std::clock_t cpu0 = std::clock();
    const double thread0 = ThreadMs();
    for (const fm::AdvectionFrame& f : frames) {
      const auto t0 = std::chrono::steady_clock::now();
      adv.Step(f);
      const auto t1 = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      const fm::MeshEdits& e = adv.LastEdits();
      edits.splits += e.splits;
      edits.tears += e.tears;
      edits.flips += e.flips;
      edits.merges += e.merges;
      edits.dropped += e.dropped;
    }
    const double cpuMs = 1e3 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / opt.frames;
    const double threadMs = (ThreadMs() - thread0) / opt.frames;
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const unsigned threads =
        opt.threads > 0 ? unsigned(opt.threads) : std::max(1u, std::thread::hardware_concurrency());
    const double n = opt.frames;
    std::printf(
        "| spacing | samples (seeded → last) | splits/flips/merges per frame | frames | threads | "
        "ms/frame (median) | ms/frame (max) | cpu ms/frame, all threads | cpu ms/frame, calling "
        "thread |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    std::printf("| %.4f | %zu → %zu | %.0f / %.0f / %.0f | %d | %u | %.2f | %.2f | %.2f | %.2f |\n",
                settings.spacing, seeded, adv.Samples().positions.size(), edits.splits / n,
                edits.flips / n, edits.merges / n, opt.frames, threads, sorted[sorted.size() / 2],
                sorted.back(), cpuMs, threadMs);
  } catch (const fm::ValueError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  }
  return 0;
}
