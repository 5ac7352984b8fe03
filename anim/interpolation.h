#pragma once
// How a keyframed value travels from one key to the next (docs/CLIP_FORMAT.md): constant, linear,
// a cubic Bézier in (frame, value), or one of Penner's easing curves, the ones Blender offers.
// Pure functions of a normalised time; curve.h puts them between keys.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fm {

enum class InterpolationMode { Constant, Linear, Bezier, Ease };

enum class Easing { Sine, Quad, Cubic, Quart, Quint, Expo, Circ, Back, Bounce, Elastic };

// Which end of the segment the easing slows: `_in` starts slowly, `_out` arrives slowly.
enum class EaseSide { In, Out, InOut };

struct Interpolation {
  InterpolationMode mode = InterpolationMode::Linear;
  Easing easing = Easing::Sine;  // read when mode == Ease
  EaseSide side = EaseSide::In;  // read when mode == Ease

  friend bool operator==(const Interpolation&, const Interpolation&) = default;
};

// Penner's back overshoot s, and the in_out variant's s · 1.525.
inline constexpr double kBackOvershoot = 1.70158;
// Penner's elastic period as a fraction of the segment (in_out: 0.3 · 1.5), amplitude 1.
inline constexpr double kElasticPeriod = 0.3;

// The easing curve at t in [0, 1]: 0 at t = 0, 1 at t = 1. Outside [0, 1] the formulas are
// continued as written; callers pass t within the segment.
double Ease(Easing easing, EaseSide side, double t);

// Fraction of the way from a segment's first value to its second at normalised time t, for every
// mode but Bezier (which needs the handles): constant 0, linear t, ease Ease(t).
double SegmentFraction(Interpolation interpolation, double t);

// Every accepted name, in documentation order: constant, linear, bezier, sine_in, sine_out,
// sine_in_out, quad_in, ... elastic_in_out.
const std::vector<std::string>& InterpolationNames();
std::optional<Interpolation> InterpolationFromName(std::string_view name);
std::string InterpolationName(Interpolation interpolation);

// A cubic Bézier segment in the (frame, value) plane, from (f0, v0) to (f1, v1), with control
// points (f0 + outFrames, v0 + outValue) and (f1 + inFrames, v1 + inValue); outFrames >= 0 and
// inFrames <= 0. When the two handles together reach further than the segment is long they are
// both shortened in proportion (as Blender does), so the frame is monotonic along the curve and
// each frame has one value.
struct BezierSegment {
  double f0, v0, outFrames, outValue;
  double f1, v1, inFrames, inValue;

  // The value at `frame` in [f0, f1].
  double ValueAt(double frame) const;
};

// The Bézier parameter u in [0, 1] at which the curve's frame is `frame`, for frame control
// points x0 <= x1, x2 <= x3 with x1 - x0 + x3 - x2 <= x3 - x0 (monotonic in u).
double BezierParameterAt(double x0, double x1, double x2, double x3, double frame);

// The cubic Bézier with control values p0..p3 at u, by de Casteljau (equal control values give
// that value exactly).
double BezierAt(double p0, double p1, double p2, double p3, double u);

}  // namespace fm
