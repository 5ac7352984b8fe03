#pragma once
// Free forms (seed eq. 4–5, MATH.md §3): F'(p) = F(p) + Σ f_i · max(Q_i(p), 0)^k, solid where
// F' >= 0.
#include "box.h"
#include "quadric.h"

namespace fm {

// Limits that keep every per-ray array on the stack (no allocation per pixel, on CPU or GPU).
inline constexpr int kMaxDegree = 8;
inline constexpr int kMaxPerturbations = 64;

template <class T> struct Perturbation {
  Quadric<T> quadric;
  T factor;
  // Known to be positive wherever this copy is used (per-cell pruning proved it, with a margin of
  // many roundings, so Q as computed is positive too): its Q has no root to split a ray at. The
  // value keeps its max(·, 0) test, which then always passes: testing the flag instead costs more
  // than the comparison it saves (march at 1920×1080: 752 against 500 ms per frame).
  bool positive = false;

  template <class U> FM_CPU_GPU Perturbation<U> Cast() const {
    return {quadric.template Cast<U>(), U(factor), positive};
  }
};

// A free form in world coordinates as a flat view: plain data that crosses to a device as is.
template <class T> struct FreeFormView {
  Quadric<T> base;
  const Perturbation<T>* perturbations;
  int perturbationCount;
  int degree;
  Box<T> bounds;  // world box containing the whole solid
  int material;
  // The coefficients are in coordinates p − origin: an object far from the world origin is
  // evaluated near its own, where the terms of Q do not cancel.
  Vec3<T> origin{T(0)};
  // The scene's index of the object this view draws (PixelResult::object), kept through pruning;
  // −1 for a morph's end, a tree's leaf or a view built by hand.
  int id = -1;
};

template <class T> FM_CPU_GPU inline T PowInt(T x, int k) {
  T r = T(1);
  for (int i = 0; i < k; ++i) r *= x;
  return r;
}

template <class T> FM_CPU_GPU inline T FreeFormValue(const FreeFormView<T>& ff, Vec3<T> world) {
  const Vec3<T> p = world - ff.origin;
  T value = ff.base.Value(p);
  for (int i = 0; i < ff.perturbationCount; ++i) {
    const Perturbation<T>& pi = ff.perturbations[i];
    const T q = pi.quadric.Value(p);
    if (q > T(0)) value += pi.factor * PowInt(q, ff.degree);
  }
  return value;
}

// ∇F + Σ f_i k Q_i^(k-1) ∇Q_i over the i with Q_i > 0.
template <class T>
FM_CPU_GPU inline Vec3<T> FreeFormGradient(const FreeFormView<T>& ff, Vec3<T> world) {
  const Vec3<T> p = world - ff.origin;
  Vec3<T> g = ff.base.Gradient(p);
  for (int i = 0; i < ff.perturbationCount; ++i) {
    const Quadric<T>& q = ff.perturbations[i].quadric;
    const T v = q.Value(p);
    if (v > T(0)) {
      const T w = ff.perturbations[i].factor * T(ff.degree) * PowInt(v, ff.degree - 1);
      g += w * q.Gradient(p);
    }
  }
  return g;
}

// -∇F'/|∇F'|; zero where the gradient vanishes (a flat point has no normal).
template <class T> FM_CPU_GPU inline Vec3<T> OutwardNormal(const FreeFormView<T>& ff, Vec3<T> p) {
  const Vec3<T> g = FreeFormGradient(ff, p);
  const T len = glm::length(g);
  if (!(len > T(0))) return Vec3<T>(T(0));
  return -g / len;
}

}  // namespace fm
