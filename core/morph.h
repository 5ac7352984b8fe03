#pragma once
// Function morphs (seed §7, MATH.md §4): M(p) = (1 − s)·F_from(p) + s·F_to(p), s in [0, 1].
// `from` and `to` may differ in base and in number of perturbations. At s = 0 and s = 1 every
// function here returns exactly what the end alone gives.
#include "free_form.h"
#include "shading.h"

namespace fm {

template <class T> struct MorphView {
  FreeFormView<T> from, to;
  T s;
  Box<T> bounds;  // contains both ends' boxes: M >= 0 needs F_from >= 0 or F_to >= 0
  int id = -1;    // as FreeFormView::id
};

template <class T> FM_CPU_GPU inline T MorphValue(const MorphView<T>& m, Vec3<T> p) {
  if (m.s == T(0)) return FreeFormValue(m.from, p);
  if (m.s == T(1)) return FreeFormValue(m.to, p);
  return (T(1) - m.s) * FreeFormValue(m.from, p) + m.s * FreeFormValue(m.to, p);
}

template <class T> FM_CPU_GPU inline Vec3<T> OutwardNormal(const MorphView<T>& m, Vec3<T> p) {
  if (m.s == T(0)) return OutwardNormal(m.from, p);
  if (m.s == T(1)) return OutwardNormal(m.to, p);
  const Vec3<T> g = (T(1) - m.s) * FreeFormGradient(m.from, p) + m.s * FreeFormGradient(m.to, p);
  const T len = glm::length(g);
  if (!(len > T(0))) return Vec3<T>(T(0));
  return -g / len;
}

// The ends' materials blended with the morph's weight.
template <class T>
FM_CPU_GPU inline MaterialView<T> MorphMaterial(const MorphView<T>& m,
                                                const MaterialView<T>* materials) {
  const MaterialView<T>& a = materials[m.from.material];
  const MaterialView<T>& b = materials[m.to.material];
  if (m.s == T(0)) return a;
  if (m.s == T(1)) return b;
  const T u = T(1) - m.s, v = m.s;
  return {u * a.color + v * b.color, u * a.ambient + v * b.ambient, u * a.diffuse + v * b.diffuse,
          u * a.specular + v * b.specular, u * a.shininess + v * b.shininess};
}

}  // namespace fm
