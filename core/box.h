#pragma once
#include "fm_base.h"

namespace fm {

template <class T> struct Box {
  Vec3<T> lo, hi;

  FM_CPU_GPU bool Empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }

  template <class U> FM_CPU_GPU Box<U> Cast() const { return {Vec3<U>(lo), Vec3<U>(hi)}; }
};

// Clips [tMin, tMax] to the part of the ray o + t d inside the box (slab method). Returns false
// when nothing is left. Division by a zero direction component gives ±inf, which the slab
// comparisons handle; a ray lying in a slab's face plane (0·inf = NaN) is kept conservatively.
template <class T>
FM_CPU_GPU inline bool ClipRayToBox(const Box<T>& box, Vec3<T> o, Vec3<T> d, T& tMin, T& tMax) {
  if (box.Empty()) return false;
  for (int axis = 0; axis < 3; ++axis) {
    const T inv = T(1) / d[axis];
    T t0 = (box.lo[axis] - o[axis]) * inv;
    T t1 = (box.hi[axis] - o[axis]) * inv;
    if (t1 < t0) Swap(t0, t1);
    if (t0 > tMin) tMin = t0;  // NaN compares false: keeps tMin
    if (t1 < tMax) tMax = t1;
  }
  return tMin <= tMax;
}

}  // namespace fm
