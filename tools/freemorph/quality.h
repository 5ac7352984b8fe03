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

// Chosen from `freemorph tradeoff` (docs/PERFORMANCE.md, "Speed–accuracy trade"): PENDING.
inline constexpr std::array<QualityPreset, 3> kQualityPresets = {{
    {"draft", Method::March, Precision::Float, {64, 8}, {}},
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
