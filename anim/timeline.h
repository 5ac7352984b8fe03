#pragma once
// Tracks: keyframed values of a scene (docs/CLIP_FORMAT.md). A track names one target (target.h)
// and holds keys; numbers interpolate on their own curves (curve.h), rotations as rotations
// (rotation.h), whole free-form states number by number (freeform_state.h), integers are held.
#include <optional>
#include <string>
#include <vector>

#include "anim/curve.h"
#include "anim/freeform_state.h"
#include "anim/interpolation.h"
#include "anim/rotation.h"
#include "anim/scene_desc.h"
#include "anim/target.h"

namespace fm {

// A Bézier handle of a key as the file gives it: the frame offset, and one value offset per
// curve of the track (one per number; one per rotation, in degrees turned).
struct KeyHandle {
  double frames = 0.0;
  std::vector<double> values;
};

struct TrackKey {
  double frame = 0.0;
  std::vector<double> value;         // the target's numbers in order (FlattenFreeForm for a state)
  Interpolation interpolation;       // of the segment that starts at this key
  std::optional<KeyHandle> in, out;  // omitted: automatic clamped handles
  SourceLocation where;
};

// The number of curves a value with these channels has: one per Number channel and one per
// rotation; held integers have none.
std::size_t CurveCount(const std::vector<Channel>& channels);

struct Track {
  std::string target;     // as the file writes it
  std::string canonical;  // TargetSlot::canonical
  ValueKind kind = ValueKind::Number;
  bool clampToUnit = false;           // TargetSlot::clampToUnit
  std::vector<Channel> channels;      // one per number of the value
  std::vector<TrackKey> keys;         // at least one, in increasing frame order
  std::optional<FreeFormDesc> state;  // FreeForm: the structure values are written into
  Extrapolation extrapolate = Extrapolation::Constant;
  SourceLocation where;

  // Builds the curves from the keys; call once the keys are final.
  void Prepare();

  // The value at `frame`. At a key's frame it is that key's value, bit for bit; before the first
  // and after the last key it is held or continued (`extrapolate`); a single key holds.
  std::vector<double> ValueAt(double frame) const;

  // Writes ValueAt(frame) into the target's numbers in `scene`, which has the structure the track
  // was loaded against.
  void ApplyTo(SceneDesc& scene, double frame) const;

 private:
  std::vector<double> frames_;
  std::vector<Curve> curves_;
  // Per rotation, per key: the key's rotation, and the angle turned from the first key to it.
  std::vector<std::vector<Quaternion>> turns_;
  std::vector<std::vector<double>> turned_;
};

}  // namespace fm
