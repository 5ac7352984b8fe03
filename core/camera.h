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

// The camera's coordinates of pixel (i, j)'s centre: u = (2(i+½)/W − 1)·(W/H), v = 1 − 2(j+½)/H.
template <class T> FM_CPU_GPU inline void PixelUv(const CameraView<T>& cam, int i, int j, T& u, T& v) {
  const T w = T(cam.width), h = T(cam.height);
  u = (T(2) * (T(i) + T(0.5)) / w - T(1)) * (w / h);
  v = T(1) - T(2) * (T(j) + T(0.5)) / h;
}

// A perspective camera's direction through pixel (i, j)'s centre before it is normalised: forward
// plus the pixel's offset in the image plane at distance 1.
template <class T> FM_CPU_GPU inline Vec3<T> CameraDirection(const CameraView<T>& cam, int i, int j) {
  T u, v;
  PixelUv(cam, i, j, u, v);
  return cam.forward + (u * cam.tanHalfFovY) * cam.right + (v * cam.tanHalfFovY) * cam.up;
}

// What one pixel to the right and one down add to CameraDirection on a perspective camera, or to
// the ray's origin on an orthographic one: the same over the whole image (u grows by 2/H a
// column, v falls by 2/H a row).
template <class T> FM_CPU_GPU inline void PixelSteps(const CameraView<T>& cam, Vec3<T>& across,
                                                     Vec3<T>& down) {
  const T step = T(2) / T(cam.height) * (cam.orthographic ? cam.halfHeight : cam.tanHalfFovY);
  across = step * cam.right;
  down = -step * cam.up;
}

template <class T> FM_CPU_GPU inline Ray<T> CameraRay(const CameraView<T>& cam, int i, int j) {
  if (cam.orthographic) {
    T u, v;
    PixelUv(cam, i, j, u, v);
    return {cam.position + (u * cam.halfHeight) * cam.right + (v * cam.halfHeight) * cam.up,
            cam.forward};
  }
  return {cam.position, glm::normalize(CameraDirection(cam, i, j))};
}

// CameraRay's inverse: the continuous pixel coordinates (i, j) whose ray passes through p, pixel
// centres at half-integers minus ½ (the centre of pixel (i, j) maps to (i, j)). False for a point
// behind a perspective camera.
template <class T>
FM_CPU_GPU inline bool ProjectToPixel(const CameraView<T>& cam, Vec3<T> p, T& i, T& j) {
  const T w = T(cam.width), h = T(cam.height);
  const Vec3<T> v = p - cam.position;
  T u, s;  // the camera's u and v of the point
  if (cam.orthographic) {
    u = glm::dot(v, cam.right) / cam.halfHeight;
    s = glm::dot(v, cam.up) / cam.halfHeight;
  } else {
    const T z = glm::dot(v, cam.forward);
    if (!(z > T(0))) return false;
    u = glm::dot(v, cam.right) / (z * cam.tanHalfFovY);
    s = glm::dot(v, cam.up) / (z * cam.tanHalfFovY);
  }
  // u = (2(i+½)/W − 1)·(W/H), v = 1 − 2(j+½)/H, solved for the pixel coordinates.
  i = (u * (h / w) + T(1)) * T(0.5) * w - T(0.5);
  j = (T(1) - s) * T(0.5) * h - T(0.5);
  return true;
}

// The pixel-coordinate hull of the projections of the box's eight corners (ProjectToPixel), which
// contains the projection of the whole box. False when a corner is infinite or behind a
// perspective camera: then no finite hull bounds it.
template <class T>
FM_CPU_GPU inline bool ProjectBox(const CameraView<T>& cam, Vec3<T> lo, Vec3<T> hi, T& iLo, T& iHi,
                                  T& jLo, T& jHi) {
  iLo = jLo = Infinity<T>();
  iHi = jHi = -Infinity<T>();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3<T> p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                    (corner & 4) ? hi.z : lo.z);
    if (!(IsFinite(p.x) && IsFinite(p.y) && IsFinite(p.z))) return false;
    T i, j;
    if (!ProjectToPixel(cam, p, i, j)) return false;
    iLo = Min(iLo, i);
    iHi = Max(iHi, i);
    jLo = Min(jLo, j);
    jHi = Max(jHi, j);
  }
  return true;
}

}  // namespace fm
