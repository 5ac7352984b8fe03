#include "anim/freeform_state.h"

#include <algorithm>
#include <type_traits>

#include "anim/shape_table.h"

namespace fm {
namespace {

template <class V>
void Vec(V& v, Channel c, auto&& f) {
  f(v.x, c);
  f(v.y, c);
  f(v.z, c);
}

// Calls f(number, channel) on every number of the shape, in the flattened order.
template <class S>
void VisitShape(S& s, auto&& f) {
  switch (s.kind) {
    case ShapeKind::Quadric:
      for (auto& c : s.coefficients) f(c, Channel::Number);
      break;
    case ShapeKind::Sphere:
      Vec(s.center, Channel::Number, f);
      f(s.radius, Channel::Number);
      break;
    case ShapeKind::Ellipsoid:
      Vec(s.center, Channel::Number, f);
      Vec(s.radii, Channel::Number, f);
      break;
    case ShapeKind::Plane:
      Vec(s.normal, Channel::Number, f);
      f(s.offset, Channel::Number);
      break;
    case ShapeKind::Cylinder:
      Vec(s.center, Channel::Number, f);
      Vec(s.axis, Channel::Number, f);
      f(s.radius, Channel::Number);
      break;
    case ShapeKind::Cone:
      Vec(s.apex, Channel::Number, f);
      Vec(s.axis, Channel::Number, f);
      f(s.angleDegrees, Channel::Number);
      break;
    case ShapeKind::Paraboloid:
      Vec(s.vertex, Channel::Number, f);
      Vec(s.axis, Channel::Number, f);
      f(s.radius, Channel::Number);
      break;
    case ShapeKind::Hyperboloid:
      Vec(s.center, Channel::Number, f);
      Vec(s.axis, Channel::Number, f);
      f(s.radius, Channel::Number);
      f(s.height, Channel::Number);
      f(s.sheets, Channel::Held);
      break;
  }
  Vec(s.transform.translate, Channel::Number, f);
  Vec(s.transform.rotateDegrees, Channel::Rotation, f);
  Vec(s.transform.scale, Channel::Number, f);
}

template <class F>
void VisitFreeForm(F& ff, auto&& f) {
  VisitShape(ff.base, f);
  f(ff.degree, Channel::Held);
  for (auto& p : ff.perturbations) {
    VisitShape(p.shape, f);
    f(p.factor, Channel::Number);
  }
}

std::string KindName(ShapeKind kind) {
  const ShapeInfo* info = ShapeInfoOf(kind);
  return info ? std::string(info->withArticle) : "a quadric given by coefficients";
}

std::string Identity(const PerturbationDesc& p, std::size_t index) {
  if (!p.name.empty()) return "'" + p.name + "'";
  std::string s(1, '[');  // not "[" + std::string: GCC 12 misreads it as an overlapping copy
  s += std::to_string(index);
  s += ']';
  return s;
}

}  // namespace

std::vector<double> FlattenFreeForm(const FreeFormDesc& freeform) {
  std::vector<double> values;
  VisitFreeForm(freeform, [&](const auto& v, Channel) { values.push_back(double(v)); });
  return values;
}

std::vector<Channel> FreeFormChannels(const FreeFormDesc& freeform) {
  std::vector<Channel> channels;
  VisitFreeForm(freeform, [&](const auto&, Channel c) { channels.push_back(c); });
  return channels;
}

void WriteFreeForm(FreeFormDesc& freeform, const std::vector<double>& values) {
  std::size_t i = 0;
  VisitFreeForm(freeform, [&](auto& v, Channel) {
    using T = std::remove_reference_t<decltype(v)>;
    v = T(values[i++]);
  });
}

std::vector<StateProblem> MatchState(const FreeFormDesc& reference, FreeFormDesc& state) {
  using Where = StateProblem::Where;
  std::vector<StateProblem> problems;
  const std::string rule = " (states interpolate number by number, so every state needs the same";
  if (state.base.kind != reference.base.kind)
    problems.push_back({Where::Base, 0,
                        "the base is " + KindName(state.base.kind) + " here but " +
                            KindName(reference.base.kind) + " in the first key's state" + rule +
                            " kind of base)"});
  std::vector<std::string> wanted, given;
  for (std::size_t i = 0; i < reference.perturbations.size(); ++i)
    wanted.push_back(Identity(reference.perturbations[i], i));
  for (std::size_t i = 0; i < state.perturbations.size(); ++i)
    given.push_back(Identity(state.perturbations[i], i));
  const std::string hint =
      " (every state lists the same perturbations, named ones matched by name and unnamed ones by "
      "position; give one a factor of 0 to hide it)";
  auto describe = [](const std::string& identity) {
    return identity[0] == '[' ? "unnamed perturbation " + identity : "perturbation " + identity;
  };
  std::vector<PerturbationDesc> ordered;
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const auto it = std::find(given.begin(), given.end(), wanted[i]);
    if (it == given.end()) {
      problems.push_back(
          {Where::State, 0, "the first key's " + describe(wanted[i]) + " is missing here" + hint});
      continue;
    }
    const std::size_t j = std::size_t(it - given.begin());
    const PerturbationDesc& p = state.perturbations[j];
    if (p.shape.kind != reference.perturbations[i].shape.kind)
      problems.push_back({Where::Perturbation, j,
                          describe(wanted[i]) + " is " + KindName(p.shape.kind) + " here but " +
                              KindName(reference.perturbations[i].shape.kind) +
                              " in the first key's state" + rule + " kind of shape)"});
    ordered.push_back(p);
  }
  for (std::size_t j = 0; j < given.size(); ++j)
    if (std::find(wanted.begin(), wanted.end(), given[j]) == wanted.end())
      problems.push_back(
          {Where::Perturbation, j, describe(given[j]) + " is not in the first key's state" + hint});
  if (problems.empty()) state.perturbations = std::move(ordered);
  return problems;
}

}  // namespace fm
