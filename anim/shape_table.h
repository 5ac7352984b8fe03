#pragma once
// The named shapes of the scene format and their parameters, shared by the reader and by track
// targets.
#include <string_view>
#include <vector>

#include "anim/scene_desc.h"
#include "anim/suggest.h"

namespace fm {

struct ShapeInfo {
  std::string_view name;         // "sphere"
  std::string_view withArticle;  // "a sphere"
  ShapeKind kind;
  Names params;    // in documentation order
  Names required;  // of `params`
};

const std::vector<ShapeInfo>& Shapes();
// The entry of a named kind; null for ShapeKind::Quadric.
const ShapeInfo* ShapeInfoOf(ShapeKind kind);
// Every parameter of every shape, once each.
Names AllShapeParams();

}  // namespace fm
