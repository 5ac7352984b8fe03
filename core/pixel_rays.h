#pragma once
// CameraRay and CameraDirection for the pixels of one camera from terms per column and per row,
// worked out once: bit for bit the same rays without PixelUv's divisions at every pixel, and the
// pixel's footprint on a surface from them. Host code, for passes that visit many pixels of a
// frame.
#include <cmath>
#include <cstddef>
#include <vector>

#include "camera.h"

namespace fm {

class PixelRays {
 public:
  PixelRays() = default;
  // For the columns [x0, x1) and rows [y0, y1) of `camera`.
  PixelRays(const CameraView<double>& camera, int x0, int y0, int x1, int y1)
      : camera_(camera), x0_(x0), y0_(y0) {
    PixelSteps(camera, stepAcross_, stepDown_);
    // CameraDirection is forward + (u·tan)·right + (v·tan)·up and an orthographic origin
    // position + (u·h)·right + (v·h)·up, summed left to right: the second term is the column's,
    // the third the row's.
    const double scale = camera.orthographic ? camera.halfHeight : camera.tanHalfFovY;
    for (int i = x0; i < x1; ++i) {
      double u, v;
      PixelUv(camera, i, 0, u, v);
      acrossScale_.push_back(u * scale);
      across_.push_back(acrossScale_.back() * camera.right);
    }
    for (int j = y0; j < y1; ++j) {
      double u, v;
      PixelUv(camera, 0, j, u, v);
      downScale_.push_back(v * scale);
      down_.push_back(downScale_.back() * camera.up);
    }
  }

  // The column's and the row's terms are these multiples of the camera's right and up.
  double AcrossScale(int i) const { return acrossScale_[std::size_t(i - x0_)]; }
  double DownScale(int j) const { return downScale_[std::size_t(j - y0_)]; }

  // Pixel (i, j)'s ray before it is normalised: from `origin` along `direction`, which is
  // CameraDirection on a perspective camera (from its position), the camera's forward on an
  // orthographic one (from CameraRay's origin).
  void Unnormalised(int i, int j, Vec3<double>& origin, Vec3<double>& direction) const {
    const Vec3<double> sum = (camera_.orthographic ? camera_.position : camera_.forward) +
                             across_[std::size_t(i - x0_)] + down_[std::size_t(j - y0_)];
    origin = camera_.orthographic ? sum : camera_.position;
    direction = camera_.orthographic ? camera_.forward : sum;
  }

  // CameraRay(camera, i, j).
  Ray<double> RayOf(int i, int j) const {
    Vec3<double> origin, direction;
    Unnormalised(i, j, origin, direction);
    return Normalised(origin, direction);
  }
  // The same from what Unnormalised gave for the pixel.
  Ray<double> Normalised(Vec3<double> origin, Vec3<double> direction) const {
    return {origin, camera_.orthographic ? direction : glm::normalize(direction)};
  }

  // Pixel (i, j)'s footprint on a surface at p with unit normal n, from what Unnormalised gave
  // for the pixel: where the rays of the pixels across and down from it meet the tangent plane
  // at p, less p (0 for a ray that runs along the plane or meets it behind its origin). Those
  // rays differ from the pixel's by the camera's PixelSteps, so they need not be normalised or
  // worked out afresh.
  void Footprint(Vec3<double> origin, Vec3<double> direction, Vec3<double> p, Vec3<double> n,
                 Vec3<double>& dPdx, Vec3<double>& dPdy) const {
    if (camera_.orthographic) {
      const Vec3<double> x = origin + stepAcross_, y = origin + stepDown_;
      dPdx = OnTangentPlane(x, direction, p, n, glm::dot(p - x, n));
      dPdy = OnTangentPlane(y, direction, p, n, glm::dot(p - y, n));
    } else {
      const double height = glm::dot(p - origin, n);  // the same for both rays
      dPdx = OnTangentPlane(origin, direction + stepAcross_, p, n, height);
      dPdy = OnTangentPlane(origin, direction + stepDown_, p, n, height);
    }
  }

 private:
  // Where the line from `origin` along `direction` (of length at least 1) meets the plane through
  // p with normal n, less p, given height = dot(p − origin, n); 0 when it runs along the plane or
  // meets it behind its origin.
  static Vec3<double> OnTangentPlane(Vec3<double> origin, Vec3<double> direction, Vec3<double> p,
                                     Vec3<double> n, double height) {
    const double along = glm::dot(direction, n);
    if (!(std::fabs(along) > 1e-12)) return Vec3<double>(0.0);
    const double t = height / along;
    if (!(t > 0.0) || !IsFinite(t)) return Vec3<double>(0.0);
    return origin + t * direction - p;
  }

  CameraView<double> camera_{};
  Vec3<double> stepAcross_{0.0}, stepDown_{0.0};  // PixelSteps
  int x0_ = 0, y0_ = 0;
  std::vector<double> acrossScale_, downScale_;
  std::vector<Vec3<double>> across_, down_;
};

}  // namespace fm
