#include "tools/freemorph/quality.h"

namespace fm::cli {

void ApplyQualityPreset(const QualityPreset& preset, const ExplicitSettings& given,
                        RenderSettings& settings) {
  TraceSettings& trace = settings.trace;
  if (!given.method) trace.method = preset.method;
  if (!given.precision) settings.precision = preset.precision;
  if (!given.steps) trace.march.steps = preset.march.steps;
  if (!given.bisections) trace.march.bisections = preset.march.bisections;
  if (!given.tolerance) trace.interval.tolerance = preset.interval.tolerance;
}

}  // namespace fm::cli
