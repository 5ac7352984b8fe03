#pragma once
// Newton projection of a point onto F = 0 along the gradient (MATH.md §7): texture-advection
// samples return to the surface after each frame's motion, and mesh vertices are moved onto it
// from their interpolated positions.
#include "fm_base.h"

namespace fm {

// Steps p −= F ∇F / |∇F|², each clamped to `maxStepLength` so that a point where the linear model
// is poor cannot jump to another sheet. Stops once |F| / |∇F| (the first-order distance to the
// surface) is below `tolerance`. Returns the number of steps taken (maxSteps when it did not get
// there), or −1, leaving p where it was last, when |∇F| vanished: below 1e-12 absolutely or
// relative to |F|, where the step direction is noise.
template <class T, class Value, class Gradient>
inline int ProjectToSurface(const Value& value, const Gradient& gradient, Vec3<T>& p, int maxSteps,
                            T tolerance, T maxStepLength) {
  for (int step = 0;; ++step) {
    const T f = value(p);
    const Vec3<T> g = gradient(p);
    const T length = glm::length(g);
    if (!(length > T(1e-12) * Max(T(1), Abs(f)))) return -1;
    if (Abs(f) / length < tolerance) return step;
    if (step == maxSteps) return step;
    Vec3<T> delta = (f / (length * length)) * g;
    const T deltaLength = glm::length(delta);
    if (deltaLength > maxStepLength) delta *= maxStepLength / deltaLength;
    p -= delta;
  }
}

}  // namespace fm
