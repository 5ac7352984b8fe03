#pragma once
// Quadrics in the seed's coefficient order (eq. 3), which is also the scene file's order:
// Q = qxx x² + qyy y² + qzz z² + qxy xy + qxz xz + qyz yz + qx x + qy y + qz z + q0.
#include "fm_base.h"
#include "quadratic.h"

namespace fm {

enum QuadricCoeff { kXX, kYY, kZZ, kXY, kXZ, kYZ, kX, kY, kZ, k0, kQuadricCoeffs };

template <class T> struct Quadric {
  T c[kQuadricCoeffs];

  FM_CPU_GPU T Value(Vec3<T> p) const {
    return p.x * (c[kXX] * p.x + c[kXY] * p.y + c[kXZ] * p.z + c[kX]) +
           p.y * (c[kYY] * p.y + c[kYZ] * p.z + c[kY]) + p.z * (c[kZZ] * p.z + c[kZ]) + c[k0];
  }

  // 2 A p + L.
  FM_CPU_GPU Vec3<T> Gradient(Vec3<T> p) const {
    return Vec3<T>(T(2) * c[kXX] * p.x + c[kXY] * p.y + c[kXZ] * p.z + c[kX],
                   c[kXY] * p.x + T(2) * c[kYY] * p.y + c[kYZ] * p.z + c[kY],
                   c[kXZ] * p.x + c[kYZ] * p.y + T(2) * c[kZZ] * p.z + c[kZ]);
  }

  // A p (without the factor 2 of the gradient), used for the ray restriction.
  FM_CPU_GPU Vec3<T> HalfQuadraticPart(Vec3<T> p) const {
    const T h = T(0.5);
    return Vec3<T>(c[kXX] * p.x + h * c[kXY] * p.y + h * c[kXZ] * p.z,
                   h * c[kXY] * p.x + c[kYY] * p.y + h * c[kYZ] * p.z,
                   h * c[kXZ] * p.x + h * c[kYZ] * p.y + c[kZZ] * p.z);
  }

  // Q(o + t d) = a t² + b t + c with a = dᵀAd, b = 2 oᵀAd + L·d, c = Q(o).
  FM_CPU_GPU Quadratic<T> OnRay(Vec3<T> o, Vec3<T> d) const {
    const Vec3<T> ad = HalfQuadraticPart(d);
    const Vec3<T> l(c[kX], c[kY], c[kZ]);
    return {glm::dot(d, ad), T(2) * glm::dot(o, ad) + glm::dot(l, d), Value(o)};
  }

  template <class U> FM_CPU_GPU Quadric<U> Cast() const {
    Quadric<U> q;
    for (int i = 0; i < kQuadricCoeffs; ++i) q.c[i] = U(c[i]);
    return q;
  }
};

}  // namespace fm
