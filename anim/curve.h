#pragma once
// One keyframed number over time: keys at frames, each segment interpolated by the mode of the
// key that starts it, held or continued in a straight line beyond the ends (docs/CLIP_FORMAT.md).
#include <optional>
#include <vector>

#include "anim/interpolation.h"

namespace fm {

enum class Extrapolation { Constant, Linear };

// A Bézier handle as an offset from its key: `frames` > 0 for an out handle, < 0 for an in one.
struct Handle {
  double frames = 0.0;
  double value = 0.0;
};

struct CurveKey {
  double frame = 0.0;
  double value = 0.0;
  Interpolation interpolation;    // of the segment that starts at this key
  std::optional<Handle> in, out;  // omitted: automatic clamped handles
};

class Curve {
 public:
  Curve() = default;
  // Keys in strictly increasing frame order, at least one. Fills in the automatic handles.
  Curve(std::vector<CurveKey> keys, Extrapolation extrapolate);

  // At a key's frame, exactly that key's value.
  double ValueAt(double frame) const;

  // After construction every key has both handles.
  const std::vector<CurveKey>& Keys() const { return keys_; }
  Extrapolation Extrapolate() const { return extrapolate_; }

  // The slope (value per frame) with which linear extrapolation leaves the first key backwards
  // and the last key forwards.
  double SlopeBefore() const;
  double SlopeAfter() const;

 private:
  std::vector<CurveKey> keys_;
  Extrapolation extrapolate_ = Extrapolation::Constant;
};

// The automatic clamped slope at key i (Blender's "auto clamped" handles): zero at a local
// extremum and where neighbouring values are equal, otherwise the slope through the two
// neighbours, limited to three times the smaller adjacent secant so that the handles stay within
// the adjacent keys' values (no overshoot; the cubic between two keys stays monotonic). At the
// first and last key: zero when the curve is held beyond them, else the adjacent secant.
double AutoClampedSlope(const std::vector<CurveKey>& keys, std::size_t i,
                        Extrapolation extrapolate);

// The index i of the segment [keys[i].frame, keys[i + 1].frame) that holds `frame`, clamped to
// the first and last segment; 0 for a single key.
std::size_t SegmentIndex(const std::vector<double>& frames, double frame);

}  // namespace fm
