#include "anim/curve.h"

#include <algorithm>
#include <cmath>

namespace fm {
namespace {

double Secant(const CurveKey& a, const CurveKey& b) {
  return (b.value - a.value) / (b.frame - a.frame);
}

double Lerp(double a, double b, double t) { return a + (b - a) * t; }

// The slope with which a segment of mode `m` leaves or reaches its end key, for linear
// extrapolation: none for a step, the handle for a Bézier, the secant otherwise.
double EndSlope(InterpolationMode m, const Handle& handle, const CurveKey& a, const CurveKey& b) {
  switch (m) {
    case InterpolationMode::Constant:
      return 0.0;
    case InterpolationMode::Bezier:
      return handle.frames != 0.0 ? handle.value / handle.frames : 0.0;
    default:
      return Secant(a, b);
  }
}

}  // namespace

double AutoClampedSlope(const std::vector<CurveKey>& keys, std::size_t i,
                        Extrapolation extrapolate) {
  const std::size_t n = keys.size();
  if (n < 2) return 0.0;
  if (i == 0 || i + 1 == n) {
    if (extrapolate == Extrapolation::Constant) return 0.0;
    return i == 0 ? Secant(keys[0], keys[1]) : Secant(keys[n - 2], keys[n - 1]);
  }
  const double left = Secant(keys[i - 1], keys[i]);
  const double right = Secant(keys[i], keys[i + 1]);
  if (!(left * right > 0.0)) return 0.0;
  const double through =
      (keys[i + 1].value - keys[i - 1].value) / (keys[i + 1].frame - keys[i - 1].frame);
  const double limit = 3.0 * std::min(std::fabs(left), std::fabs(right));
  return std::clamp(through, -limit, limit);
}

std::size_t SegmentIndex(const std::vector<double>& frames, double frame) {
  if (frames.size() < 2) return 0;
  const auto it = std::upper_bound(frames.begin(), frames.end(), frame);
  const std::size_t after = std::size_t(it - frames.begin());
  return std::clamp<std::size_t>(after == 0 ? 0 : after - 1, 0, frames.size() - 2);
}

Curve::Curve(std::vector<CurveKey> keys, Extrapolation extrapolate)
    : keys_(std::move(keys)), extrapolate_(extrapolate) {
  const std::size_t n = keys_.size();
  for (std::size_t i = 0; i < n; ++i) {
    CurveKey& k = keys_[i];
    const double slope = AutoClampedSlope(keys_, i, extrapolate);
    // A third of the adjacent interval, as Blender; the end keys mirror their one interval.
    const double before =
        i > 0 ? k.frame - keys_[i - 1].frame : (n > 1 ? keys_[1].frame - k.frame : 1.0);
    const double after = i + 1 < n ? keys_[i + 1].frame - k.frame : before;
    if (!k.in) k.in = Handle{-before / 3.0, -slope * before / 3.0};
    if (!k.out) k.out = Handle{after / 3.0, slope * after / 3.0};
  }
}

double Curve::SlopeBefore() const {
  if (keys_.size() < 2) return 0.0;
  return EndSlope(keys_[0].interpolation.mode, *keys_[0].in, keys_[0], keys_[1]);
}

double Curve::SlopeAfter() const {
  const std::size_t n = keys_.size();
  if (n < 2) return 0.0;
  return EndSlope(keys_[n - 2].interpolation.mode, *keys_[n - 1].out, keys_[n - 2], keys_[n - 1]);
}

double Curve::ValueAt(double frame) const {
  const std::size_t n = keys_.size();
  if (n == 0) return 0.0;
  const CurveKey& first = keys_.front();
  const CurveKey& last = keys_.back();
  if (n == 1) return first.value;
  if (frame <= first.frame) {
    if (frame == first.frame || extrapolate_ == Extrapolation::Constant) return first.value;
    return first.value + SlopeBefore() * (frame - first.frame);
  }
  if (frame >= last.frame) {
    if (frame == last.frame || extrapolate_ == Extrapolation::Constant) return last.value;
    return last.value + SlopeAfter() * (frame - last.frame);
  }
  const auto next = std::upper_bound(keys_.begin(), keys_.end(), frame,
                                     [](double f, const CurveKey& k) { return f < k.frame; });
  const CurveKey& b = *next;
  const CurveKey& a = *(next - 1);
  if (frame == a.frame) return a.value;
  const double t = (frame - a.frame) / (b.frame - a.frame);
  switch (a.interpolation.mode) {
    case InterpolationMode::Constant:
      return a.value;
    case InterpolationMode::Linear:
      return Lerp(a.value, b.value, t);
    case InterpolationMode::Ease:
      return Lerp(a.value, b.value, SegmentFraction(a.interpolation, t));
    case InterpolationMode::Bezier:
      return BezierSegment{a.frame, a.value, a.out->frames, a.out->value,
                           b.frame, b.value, b.in->frames,  b.in->value}
          .ValueAt(frame);
  }
  return a.value;
}

}  // namespace fm
