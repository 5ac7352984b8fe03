#pragma once
// --quality: presets that choose the method, the precision and the method's settings together.
#include <array>

#include "render_cpu/renderer.h"

namespace fm::cli {

struct QualityPreset {
  const char* name;
  Method method;
  Precision precision;
  MarchSettings march;        // used when method is March
  IntervalSettings interval;  // used when method is Interval
};

// Chosen from `freemorph tradeoff` on clips/ellipsoid_32_perturbations.yaml and clips/default.yaml
// at 480x270 on 2 threads (docs/PERFORMANCE.md, "Speed–accuracy trade", 2026-12-15):
// - draft: march, float, 32 steps, 8 bisections. On default.yaml's Pareto front at 0.88x the time
//   of exact float (21.4 ms against 24.2), with 0.01-0.02% of the pixels wrong on both clips.
//   16 steps save 5% more and miss three times as many pixels.
// - default: exact, float. On both fronts: no pixel wrong, mean depth error 1e-6 of the mean
//   depth, normals within 0.16 degrees, 0.81x the time of exact double.
// - exact: exact, double: the reference.
// No preset uses interval: on these piecewise polynomial scenes it took 2.2 to 5.3 times as long
// as exact double, and exact float beat it in time at every tolerance.
inline constexpr std::array<QualityPreset, 3> kQualityPresets = {{
    {"draft", Method::March, Precision::Float, {32, 8}, {}},
    {"default", Method::Exact, Precision::Float, {}, {}},
    {"exact", Method::Exact, Precision::Double, {}, {}},
}};

// The settings the command line gave by their own flags. They win over the preset whether they
// come before or after --quality: the preset fills in only what was not said.
struct ExplicitSettings {
  bool method = false, precision = false, steps = false, bisections = false, tolerance = false;
};

void ApplyQualityPreset(const QualityPreset& preset, const ExplicitSettings& given,
                        RenderSettings& settings);

}  // namespace fm::cli
