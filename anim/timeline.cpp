#include "anim/timeline.h"

#include <algorithm>

namespace fm {

std::size_t CurveCount(const std::vector<Channel>& channels) {
  std::size_t n = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c] == Channel::Number) ++n;
    if (channels[c] == Channel::Rotation) {
      ++n;
      c += 2;
    }
  }
  return n;
}

void Track::Prepare() {
  frames_.clear();
  curves_.clear();
  turns_.clear();
  turned_.clear();
  for (const TrackKey& k : keys) frames_.push_back(k.frame);
  std::size_t curve = 0;
  auto keyOf = [&](const TrackKey& k, double value) {
    CurveKey ck{k.frame, value, k.interpolation, std::nullopt, std::nullopt};
    if (k.in) ck.in = Handle{k.in->frames, k.in->values[curve]};
    if (k.out) ck.out = Handle{k.out->frames, k.out->values[curve]};
    return ck;
  };
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c] == Channel::Held) continue;
    std::vector<CurveKey> curveKeys;
    if (channels[c] == Channel::Number) {
      for (const TrackKey& k : keys) curveKeys.push_back(keyOf(k, k.value[c]));
    } else {
      std::vector<Quaternion> q;
      std::vector<double> turned;
      for (const TrackKey& k : keys) {
        q.push_back(QuaternionFromEuler({k.value[c], k.value[c + 1], k.value[c + 2]}));
        turned.push_back(
            q.size() == 1 ? 0.0 : turned.back() + AngleBetweenDegrees(q[q.size() - 2], q.back()));
        curveKeys.push_back(keyOf(k, turned.back()));
      }
      turns_.push_back(std::move(q));
      turned_.push_back(std::move(turned));
      c += 2;
    }
    curves_.emplace_back(std::move(curveKeys), extrapolate);
    ++curve;
  }
}

std::vector<double> Track::ValueAt(double frame) const {
  const std::size_t n = keys.size();
  if (n == 1) return keys[0].value;
  const auto at = std::lower_bound(frames_.begin(), frames_.end(), frame);
  if (at != frames_.end() && *at == frame) return keys[std::size_t(at - frames_.begin())].value;
  const bool before = frame<frames_.front(), after = frame> frames_.back();
  if ((before || after) && extrapolate == Extrapolation::Constant)
    return before ? keys.front().value : keys.back().value;
  const std::size_t seg = SegmentIndex(frames_, frame);
  if (!before && !after && keys[seg].interpolation.mode == InterpolationMode::Constant)
    return keys[seg].value;
  // Held numbers take the value of the key that starts the segment (the end ones beyond).
  const TrackKey& holder = before ? keys.front() : after ? keys.back() : keys[seg];

  std::vector<double> value(channels.size());
  std::size_t curve = 0, rotation = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    switch (channels[c]) {
      case Channel::Held:
        value[c] = holder.value[c];
        break;
      case Channel::Number:
        value[c] = curves_[curve++].ValueAt(frame);
        break;
      case Channel::Rotation: {
        // The angle turned so far, located on the segment's arc between its two keys.
        const double turned = curves_[curve++].ValueAt(frame);
        const std::vector<double>& t = turned_[rotation];
        const double span = t[seg + 1] - t[seg];
        const double u = span > 0.0 ? (turned - t[seg]) / span : 0.0;
        const Quaternion q = Slerp(turns_[rotation][seg], turns_[rotation][seg + 1], u);
        const TrackKey& near = after ? keys[seg + 1] : keys[seg];
        const Vec3<double> e =
            EulerFromQuaternion(q, {near.value[c], near.value[c + 1], near.value[c + 2]});
        value[c] = e.x;
        value[c + 1] = e.y;
        value[c + 2] = e.z;
        ++rotation;
        c += 2;
        break;
      }
    }
  }
  return value;
}

void Track::ApplyTo(SceneDesc& scene, double frame) const {
  std::vector<double> value = ValueAt(frame);
  TargetResult r = ResolveTarget(scene, canonical);
  if (!r.slot) throw ValueError("track '" + target + "': " + r.message);
  TargetSlot& slot = *r.slot;
  switch (kind) {
    case ValueKind::Integer:
      *slot.integer = int(value[0]);
      break;
    case ValueKind::FreeForm: {
      FreeFormDesc ff = *state;
      WriteFreeForm(ff, value);
      *slot.freeform = std::move(ff);
      break;
    }
    default:
      for (std::size_t i = 0; i < slot.numbers.size(); ++i)
        *slot.numbers[i] = clampToUnit ? std::clamp(value[i], 0.0, 1.0) : value[i];
      break;
  }
}

}  // namespace fm
