#pragma once
// The names the command line, its reports and the benchmarks give methods and precisions: one
// table each, so that every place spells them alike.
#include <array>

#include "render_cpu/renderer.h"

namespace fm::cli {

template <class E> struct Named {
  const char* name;
  E value;
};

inline constexpr std::array<Named<Method>, 3> kMethodNames = {
    {{"exact", Method::Exact}, {"march", Method::March}, {"interval", Method::Interval}}};
inline constexpr std::array<Named<Precision>, 2> kPrecisionNames = {
    {{"double", Precision::Double}, {"float", Precision::Float}}};

// The name of `value` in `names`; "?" for a value the table lacks.
template <class E, std::size_t N>
constexpr const char* NameOf(const std::array<Named<E>, N>& names, E value) {
  for (const Named<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

constexpr const char* MethodName(Method m) { return NameOf(kMethodNames, m); }
constexpr const char* PrecisionName(Precision p) { return NameOf(kPrecisionNames, p); }

}  // namespace fm::cli
