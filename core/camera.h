#pragma once
// The camera model, fixed exactly so that anyone can check a pixel: column i left to right,
// row j top to bottom, one ray through each pixel centre.
#include "fm_base.h"

namespace fm {

template <class T> struct Ray {
  Vec3<T> origin;
  Vec3<T> direction;  // unit length, so the ray parameter t is a distance
};

template <class T> struct CameraView {
  Vec3<T> position, forward, right, up;
  T tanHalfFovY;  // perspective
  T halfHeight;   // orthographic: half the world height seen
  int width, height;
  bool orthographic;

  template <class U> CameraView<U> Cast() const {
    return {Vec3<U>(position), Vec3<U>(forward), Vec3<U>(right), Vec3<U>(up), U(tanHalfFovY),
            U(halfHeight), width, height, orthographic};
  }
};

// forward = normalize(look_at - position), right = normalize(forward × up), up' = right × forward.
inline CameraView<double> MakeCamera(Vec3<double> position, Vec3<double> lookAt, Vec3<double> up,
                                     bool orthographic, double fovYDegrees, double height,
                                     int width, int imageHeight) {
  const Vec3<double> forward = glm::normalize(lookAt - position);
  const Vec3<double> right = glm::normalize(glm::cross(forward, up));
  return {position,
          forward,
          right,
          glm::cross(right, forward),
          std::tan(glm::radians(fovYDegrees) * 0.5),
          0.5 * height,
          width,
          imageHeight,
          orthographic};
}

// u = (2(i+½)/W − 1)·(W/H), v = 1 − 2(j+½)/H.
template <class T> FM_CPU_GPU inline Ray<T> CameraRay(const CameraView<T>& cam, int i, int j) {
  const T w = T(cam.width), h = T(cam.height);
  const T u = (T(2) * (T(i) + T(0.5)) / w - T(1)) * (w / h);
  const T v = T(1) - T(2) * (T(j) + T(0.5)) / h;
  if (cam.orthographic) {
    return {cam.position + (u * cam.halfHeight) * cam.right + (v * cam.halfHeight) * cam.up,
            cam.forward};
  }
  const Vec3<T> d =
      cam.forward + (u * cam.tanHalfFovY) * cam.right + (v * cam.tanHalfFovY) * cam.up;
  return {cam.position, glm::normalize(d)};
}

}  // namespace fm
