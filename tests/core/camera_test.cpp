#include "core/camera.h"
#include "core/pixel_rays.h"

#include <gtest/gtest.h>

#include <utility>

namespace fm {
namespace {

TEST(Camera, PerspectiveRayThroughPixelCentreFollowsTheDocumentedFormula) {
  const CameraView<double> cam = MakeCamera({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, false, 90.0, 2.0, 4, 2);
  // Pixel (3, 0): u = (2·3.5/4 − 1)·2 = 1.5, v = 1 − 2·0.5/2 = 0.5, tan(45°) = 1.
  // forward = -z, right = forward × up = +x, up' = +y: d = normalize(1.5, 0.5, -1).
  const Ray<double> r = CameraRay(cam, 3, 0);
  const Vec3<double> e = glm::normalize(Vec3<double>(1.5, 0.5, -1));
  EXPECT_NEAR(r.direction.x, e.x, 1e-15);
  EXPECT_NEAR(r.direction.y, e.y, 1e-15);
  EXPECT_NEAR(r.direction.z, e.z, 1e-15);
  EXPECT_EQ(r.origin, Vec3<double>(0, 0, 4));
}

TEST(Camera, OrthographicRaysStartOnTheImagePlane) {
  const CameraView<double> cam = MakeCamera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, true, 40.0, 4.0, 8, 4);
  // Pixel (0, 3): u = (2·0.5/8 − 1)·2 = −1.75, v = 1 − 2·3.5/4 = −0.75, half height 2.
  const Ray<double> r = CameraRay(cam, 0, 3);
  EXPECT_NEAR(r.origin.x, -3.5, 1e-15);
  EXPECT_NEAR(r.origin.y, -1.5, 1e-15);
  EXPECT_NEAR(r.origin.z, 5.0, 1e-15);
  EXPECT_EQ(r.direction, Vec3<double>(0, 0, -1));
}

// The neighbours' rays by PixelSteps: the same lines as CameraRay's one pixel across and down.
TEST(Camera, PixelStepsReachTheNeighbouringPixelsRays) {
  // Perspective, the camera of the first test: a step of 2/H · tan 45° = 1 along +x and −y.
  const CameraView<double> cam = MakeCamera({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, false, 90.0, 2.0, 4, 2);
  Vec3<double> across, down;
  PixelSteps(cam, across, down);
  EXPECT_NEAR(glm::length(across - Vec3<double>(1, 0, 0)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(down - Vec3<double>(0, -1, 0)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(CameraDirection(cam, 3, 0) - Vec3<double>(1.5, 0.5, -1)), 0.0, 1e-15);
  EXPECT_EQ(glm::normalize(CameraDirection(cam, 3, 0)), CameraRay(cam, 3, 0).direction);
  const CameraView<double> tilted =
      MakeCamera({1, 2, 6}, {0.2, 0, -0.5}, {0, 1, 0}, false, 45.0, 3.0, 97, 61);
  PixelSteps(tilted, across, down);
  for (const auto& [i, j] : {std::pair{0, 0}, std::pair{40, 17}, std::pair{95, 59}}) {
    const Vec3<double> d = CameraDirection(tilted, i, j);
    EXPECT_NEAR(glm::length(d + across - CameraDirection(tilted, i + 1, j)), 0.0, 1e-14);
    EXPECT_NEAR(glm::length(d + down - CameraDirection(tilted, i, j + 1)), 0.0, 1e-14);
  }
  // Orthographic: the origins step, 2/H · half height = 1 on the 8 × 4 image 4 high.
  const CameraView<double> flat = MakeCamera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, true, 40.0, 4.0, 8, 4);
  PixelSteps(flat, across, down);
  const Vec3<double> origin = CameraRay(flat, 2, 1).origin;
  EXPECT_NEAR(glm::length(origin + across - CameraRay(flat, 3, 1).origin), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(origin + down - CameraRay(flat, 2, 2).origin), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(across), 1.0, 1e-15);
}

TEST(Camera, RightHandedBasis) {
  const CameraView<double> cam = MakeCamera({3, 2, 1}, {0, 0, 0}, {0, 0, 1}, false, 40, 2, 10, 10);
  EXPECT_NEAR(glm::dot(cam.forward, cam.right), 0, 1e-15);
  EXPECT_NEAR(glm::dot(cam.forward, cam.up), 0, 1e-15);
  EXPECT_NEAR(glm::length(cam.up), 1, 1e-15);
  EXPECT_GT(cam.up.z, 0);  // up' leans toward the requested up
}

}  // namespace
}  // namespace fm

namespace fm {
namespace {

TEST(Camera, ProjectToPixelInvertsCameraRay) {
  for (bool ortho : {false, true}) {
    const CameraView<double> cam =
        MakeCamera({1, 2, 6}, {0.2, 0, -0.5}, {0, 1, 0}, ortho, 45.0, 3.0, 97, 61);
    for (int j = 0; j < 61; j += 6) {
      for (int i = 0; i < 97; i += 8) {
        const Ray<double> r = CameraRay(cam, i, j);
        for (double t : {0.5, 3.0, 11.0}) {
          double pi = -1, pj = -1;
          ASSERT_TRUE(ProjectToPixel(cam, r.origin + t * r.direction, pi, pj));
          EXPECT_NEAR(pi, i, 1e-9);
          EXPECT_NEAR(pj, j, 1e-9);
        }
      }
    }
  }
  const CameraView<double> cam = MakeCamera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, false, 40, 2, 64, 48);
  double i, j;
  EXPECT_FALSE(ProjectToPixel(cam, {0, 0, 6}, i, j));  // behind the camera
}

// PixelRays' tables give CameraRay's and CameraDirection's bits at every pixel of their rectangle.
TEST(Camera, PixelRaysAreCameraRaysBitForBit) {
  const CameraView<double> cameras[2] = {
      MakeCamera({0.3, -2.7, 1.1}, {0.1, 0.2, 0}, {0, 0, 1}, false, 37.0, 0.0, 61, 43),
      MakeCamera({2.5, 1.0, -0.7}, {0, 0, 0}, {0, 1, 0}, true, 0.0, 3.3, 61, 43)};
  for (const CameraView<double>& cam : cameras) {
    const PixelRays rays(cam, 5, 3, 50, 40);
    for (int j = 3; j < 40; ++j)
      for (int i = 5; i < 50; ++i) {
        const Ray<double> expected = CameraRay(cam, i, j);
        const Ray<double> r = rays.RayOf(i, j);
        ASSERT_EQ(r.origin, expected.origin) << i << ", " << j;
        ASSERT_EQ(r.direction, expected.direction) << i << ", " << j;
        Vec3<double> origin, direction;
        rays.Unnormalised(i, j, origin, direction);
        if (cam.orthographic) {
          EXPECT_EQ(direction, cam.forward);
        } else {
          EXPECT_EQ(direction, CameraDirection(cam, i, j));
        }
        // The scales are the pixel's image coordinates times tan(fov/2), or the half height.
        double u, v;
        PixelUv(cam, i, j, u, v);
        const double scale = cam.orthographic ? cam.halfHeight : cam.tanHalfFovY;
        EXPECT_EQ(rays.AcrossScale(i), u * scale);
        EXPECT_EQ(rays.DownScale(j), v * scale);
      }
  }
}

// The footprint: where the rays of the pixels across and down (CameraRay of (i + 1, j) and
// (i, j + 1), found on their own) meet the tangent plane at a point of the pixel's ray, less
// that point; none for rays along the plane or meeting it behind them.
TEST(Camera, PixelFootprintIsWhereTheNextPixelsRaysMeetTheTangentPlane) {
  const CameraView<double> cameras[2] = {
      MakeCamera({0.3, -2.7, 1.1}, {0.1, 0.2, 0}, {0, 0, 1}, false, 37.0, 0.0, 61, 43),
      MakeCamera({2.5, 1.0, -0.7}, {0, 0, 0}, {0, 1, 0}, true, 0.0, 3.3, 61, 43)};
  // The point where a ray meets the plane through p with normal n, less p.
  auto meet = [](const Ray<double>& ray, Vec3<double> p, Vec3<double> n) {
    const double t = glm::dot(p - ray.origin, n) / glm::dot(ray.direction, n);
    return ray.origin + t * ray.direction - p;
  };
  for (const CameraView<double>& cam : cameras) {
    const PixelRays rays(cam, 0, 0, 61, 43);
    for (const int i : {0, 17, 59})
      for (const int j : {0, 22, 41}) {
        const Ray<double> ray = CameraRay(cam, i, j);
        const Vec3<double> p = ray.origin + 3.1 * ray.direction;
        // Tilted from facing the ray by about 40°.
        const Vec3<double> n = glm::normalize(-ray.direction + 0.8 * cam.right + 0.2 * cam.up);
        Vec3<double> origin, direction, dPdx, dPdy;
        rays.Unnormalised(i, j, origin, direction);
        rays.Footprint(origin, direction, p, n, dPdx, dPdy);
        const Vec3<double> wantX = meet(CameraRay(cam, i + 1, j), p, n);
        const Vec3<double> wantY = meet(CameraRay(cam, i, j + 1), p, n);
        ASSERT_GT(glm::length(wantX), 1e-3);
        EXPECT_LT(glm::length(dPdx - wantX), 1e-12 * 3.1) << i << ", " << j;
        EXPECT_LT(glm::length(dPdy - wantY), 1e-12 * 3.1) << i << ", " << j;
        // The steps lie in the plane.
        EXPECT_NEAR(glm::dot(dPdx, n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(dPdy, n), 0.0, 1e-12);
        // On an orthographic camera every ray is parallel to a plane along the pixel's ray: no
        // footprint.
        if (cam.orthographic) {
          const Vec3<double> along = glm::normalize(glm::cross(ray.direction, cam.up));
          rays.Footprint(origin, direction, p, along, dPdx, dPdy);
          EXPECT_EQ(dPdx, Vec3<double>(0.0));
          EXPECT_EQ(dPdy, Vec3<double>(0.0));
        }
        // A point behind the ray's origin gives none.
        rays.Footprint(origin, direction, ray.origin - 2.0 * ray.direction, -ray.direction, dPdx,
                       dPdy);
        EXPECT_EQ(dPdx, Vec3<double>(0.0));
        EXPECT_EQ(dPdy, Vec3<double>(0.0));
      }
  }
}

}  // namespace
}  // namespace fm
