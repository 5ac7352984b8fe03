#include "anim/blend_table.h"

#include <algorithm>

namespace fm {
namespace {

bool Positive(double x) { return x > 0.0; }
bool NonNegative(double x) { return x >= 0.0; }
bool RvachevAlpha(double x) { return x > -1.0 && x <= 1.0; }
bool AtLeastOne(double x) { return x >= 1.0; }
bool LimingU(double x) { return x > 0.0 && x < 0.5; }

// The parameters of a union and of its intersection are the same (MATH.md §5).
std::vector<BlendParamInfo> ParamsOf(std::string_view family) {
  if (family == "r") return {{"alpha", 0.0, false, RvachevAlpha, "alpha must be in (-1, 1]"}};
  if (family == "r0m") return {{"m", 1.0, false, NonNegative, "m must be >= 0"}};
  if (family == "ricci") return {{"p", 2.0, false, Positive, "p must be > 0"}};
  if (family == "pasko")
    return {{"a0", 0.0, true, nullptr, ""},
            {"a1", 1.0, false, Positive, "a1 must be > 0"},
            {"a2", 1.0, false, Positive, "a2 must be > 0"}};
  if (family == "superelliptic")
    return {{"r_a", 1.0, false, Positive, "r_a must be > 0"},
            {"r_b", 1.0, false, Positive, "r_b must be > 0"},
            {"w", 2.0, false, AtLeastOne, "w must be >= 1"}};
  if (family == "liming")
    return {{"r_a", 1.0, false, Positive, "r_a must be > 0"},
            {"r_b", 1.0, false, Positive, "r_b must be > 0"},
            {"u", 0.25, false, LimingU, "u must be in (0, 0.5)"}};
  return {{"k", 0.0, true, Positive, "k must be > 0"}};  // smooth
}

}  // namespace

const std::vector<BlendInfo>& Blends() {
  static const std::vector<BlendInfo> blends = {
      {"r_union", "an r_union blend", NodeOp::RUnion, ParamsOf("r")},
      {"r_intersection", "an r_intersection blend", NodeOp::RIntersection, ParamsOf("r")},
      {"r0m_union", "an r0m_union blend", NodeOp::R0mUnion, ParamsOf("r0m")},
      {"r0m_intersection", "an r0m_intersection blend", NodeOp::R0mIntersection, ParamsOf("r0m")},
      {"ricci_union", "a ricci_union blend", NodeOp::RicciUnion, ParamsOf("ricci")},
      {"ricci_intersection", "a ricci_intersection blend", NodeOp::RicciIntersection,
       ParamsOf("ricci")},
      {"pasko_union", "a pasko_union blend", NodeOp::PaskoUnion, ParamsOf("pasko")},
      {"pasko_intersection", "a pasko_intersection blend", NodeOp::PaskoIntersection,
       ParamsOf("pasko")},
      {"superelliptic_union", "a superelliptic_union blend", NodeOp::SuperellipticUnion,
       ParamsOf("superelliptic")},
      {"superelliptic_intersection", "a superelliptic_intersection blend",
       NodeOp::SuperellipticIntersection, ParamsOf("superelliptic")},
      {"liming_union", "a liming_union blend", NodeOp::LimingUnion, ParamsOf("liming")},
      {"liming_intersection", "a liming_intersection blend", NodeOp::LimingIntersection,
       ParamsOf("liming")},
      {"smooth_union", "a smooth_union blend", NodeOp::SmoothUnion, ParamsOf("smooth")},
      {"smooth_intersection", "a smooth_intersection blend", NodeOp::SmoothIntersection,
       ParamsOf("smooth")},
  };
  return blends;
}

const BlendInfo* BlendInfoOf(NodeOp op) {
  for (const BlendInfo& b : Blends())
    if (b.op == op) return &b;
  return nullptr;
}

const BlendInfo* BlendInfoNamed(std::string_view name) {
  for (const BlendInfo& b : Blends())
    if (b.name == name) return &b;
  return nullptr;
}

Names BlendNames() {
  Names names;
  for (const BlendInfo& b : Blends()) names.push_back(b.name);
  return names;
}

Names AllBlendParams() {
  Names all;
  for (const BlendInfo& b : Blends())
    for (const BlendParamInfo& p : b.params)
      if (std::find(all.begin(), all.end(), p.name) == all.end()) all.push_back(p.name);
  return all;
}

}  // namespace fm
