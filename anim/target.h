#pragma once
// A track's target: a dotted path to one numeric value of a scene description
// (docs/CLIP_FORMAT.md, "Targets"), resolved to the numbers it names, the shape a key's value
// must have and the rule that value obeys.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/scene_desc.h"

namespace fm {

enum class ValueKind {
  Number,        // one number
  Integer,       // one integer, held from key to key
  Vector,        // three numbers, each interpolated on its own
  Rotation,      // three Euler angles in degrees, interpolated as a rotation
  Coefficients,  // the ten coefficients of a quadric
  FreeForm       // a whole free-form state: base, degree and perturbations
};

// What each key's value must satisfy: the rule that the same value obeys in a scene file, with the
// same message.
struct ValueRule {
  ValueRule() = default;
  ValueRule(bool (*check)(double), std::string rule) : ok(check), message(std::move(rule)) {}

  bool (*ok)(double) = nullptr;  // every number; null: any finite number
  std::string message;           // "radius must be > 0"
  std::string nonZeroName;       // a vector that must be nonzero: "axis", "up", ...
  int lo = 0, hi = 0;            // Integer: the accepted range
  bool uniform = false;          // a single number stands for three equal components (scale)
};

// The values a target path names in one particular SceneDesc. The pointers point into it.
struct TargetSlot {
  ValueKind kind = ValueKind::Number;
  std::string canonical;  // the path with objects, lights and perturbations by index
  ValueRule rule;
  std::vector<double*> numbers;      // Number 1, Vector and Rotation 3, Coefficients 10
  int* integer = nullptr;            // Integer
  FreeFormDesc* freeform = nullptr;  // FreeForm
  ObjectDesc* object = nullptr;      // the object holding the value, if any
  bool clampToUnit = false;          // a morph's s: interpolated values are clamped to [0, 1]

  // Number of interpolated components: 1, 3 or 10; 0 for Integer and FreeForm.
  std::size_t Components() const { return numbers.size(); }
};

struct TargetResult {
  std::optional<TargetSlot> slot;
  std::string message;  // why there is no slot: the path's first segment that does not exist
};

// Objects by name (`objects.drop`) or index (`objects[0]`), lights by index, materials by name,
// perturbations by name or index. Resolving never changes `scene`.
TargetResult ResolveTarget(SceneDesc& scene, std::string_view path);

// True when a track on `a` and one on `b` would write the same number: one canonical path is the
// other or lies inside it.
bool TargetsOverlap(std::string_view a, std::string_view b);

}  // namespace fm
