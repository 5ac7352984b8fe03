#include "anim/shape_table.h"

#include <algorithm>

namespace fm {

const std::vector<ShapeInfo>& Shapes() {
  static const std::vector<ShapeInfo> shapes = {
      {"sphere", "a sphere", ShapeKind::Sphere, {"center", "radius"}, {"radius"}},
      {"ellipsoid", "an ellipsoid", ShapeKind::Ellipsoid, {"center", "radii"}, {"radii"}},
      {"plane", "a plane", ShapeKind::Plane, {"normal", "offset"}, {"normal"}},
      {"cylinder", "a cylinder", ShapeKind::Cylinder, {"center", "axis", "radius"}, {"radius"}},
      {"cone", "a cone", ShapeKind::Cone, {"apex", "axis", "angle"}, {"angle"}},
      {"paraboloid",
       "a paraboloid",
       ShapeKind::Paraboloid,
       {"vertex", "axis", "radius"},
       {"radius"}},
      {"hyperboloid",
       "a hyperboloid",
       ShapeKind::Hyperboloid,
       {"center", "axis", "radius", "height", "sheets"},
       {"radius", "height"}},
  };
  return shapes;
}

const ShapeInfo* ShapeInfoOf(ShapeKind kind) {
  for (const ShapeInfo& s : Shapes())
    if (s.kind == kind) return &s;
  return nullptr;
}

Names AllShapeParams() {
  Names all;
  for (const ShapeInfo& s : Shapes())
    for (std::string_view p : s.params)
      if (std::find(all.begin(), all.end(), p) == all.end()) all.push_back(p);
  return all;
}

}  // namespace fm
