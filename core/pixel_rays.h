#pragma once
// CameraRay and CameraDirection for the pixels of one camera from terms per column and per row,
// worked out once: bit for bit the same rays without PixelUv's divisions at every pixel. Host
// code, for passes that visit many pixels of a frame.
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

 private:
  CameraView<double> camera_{};
  int x0_ = 0, y0_ = 0;
  std::vector<double> acrossScale_, downScale_;
  std::vector<Vec3<double>> across_, down_;
};

}  // namespace fm
