#pragma once
// The blends a tree node may name (docs/SCENE_FORMAT.md, "Blends") and their parameters, shared
// by the reader, the builder and track targets.
#include <string_view>
#include <vector>

#include "anim/suggest.h"
#include "core/blend.h"

namespace fm {

struct BlendParamInfo {
  std::string_view name;  // the key in the file: "alpha", "r_a", ...
  double byDefault;       // used when the file leaves it out; unused when `required`
  bool required;          // the file must give it
  bool (*ok)(double);     // the rule a value must obey; null: any finite number
  std::string_view rule;  // "k must be > 0"
};

struct BlendInfo {
  std::string_view name;         // "smooth_union"
  std::string_view withArticle;  // "a smooth_union blend", "an r_union blend"
  NodeOp op;
  std::vector<BlendParamInfo> params;  // in BlendOp::p order
};

const std::vector<BlendInfo>& Blends();
// The entry of a blend operator; null for the hard operators, Leaf, Negate and Morph.
const BlendInfo* BlendInfoOf(NodeOp op);
// The entry named `name`, or null.
const BlendInfo* BlendInfoNamed(std::string_view name);
Names BlendNames();
// Every parameter of every blend, once each.
Names AllBlendParams();

}  // namespace fm
