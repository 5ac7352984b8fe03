#pragma once
// A whole free form as a keyframe value (a coefficient morph, MATH.md §4): its numbers in one fixed
// order, so that two states with the same structure interpolate number by number, and the
// matching that gives two states the same structure.
#include <string>
#include <vector>

#include "anim/scene_desc.h"

namespace fm {

// How one number of a keyframed value is interpolated.
enum class Channel : unsigned char {
  Number,   // on its own curve
  Held,     // an integer (degree, sheets): the value of the key that starts the segment
  Rotation  // one of three Euler angles, interpolated together as a rotation
};

// Base, then degree, then each perturbation (shape parameters, transform, factor); a shape's
// parameters are those of its kind, then translate, rotate, scale.
std::vector<double> FlattenFreeForm(const FreeFormDesc& freeform);
std::vector<Channel> FreeFormChannels(const FreeFormDesc& freeform);
// Writes `values`, flattened from a free form of the same structure, into `freeform`.
void WriteFreeForm(FreeFormDesc& freeform, const std::vector<double>& values);

struct StateProblem {
  enum class Where { State, Base, Perturbation } where = Where::State;
  std::size_t perturbation = 0;  // Where::Perturbation: its index in `state` as given
  std::string message;
};

// Puts `state`'s perturbations in the order of `reference`'s: named ones by name, unnamed ones by
// their position in the list. Returns the problems, empty when the two have the same structure
// (the same kind of base, the same perturbations, each of the same kind). `state` is left as it
// was when there are problems.
std::vector<StateProblem> MatchState(const FreeFormDesc& reference, FreeFormDesc& state);

}  // namespace fm
