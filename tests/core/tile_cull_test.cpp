#include "core/tile_cull.h"

#include <gtest/gtest.h>

#include <random>

namespace fm {
namespace {

// Whether any pixel centre ray of the rect meets the box: the brute-force reference.
bool AnyRayMeets(const CameraView<double>& cam, const Box<double>& box, PixelRect r) {
  for (int j = r.y0; j < r.y1; ++j)
    for (int i = r.x0; i < r.x1; ++i) {
      const Ray<double> ray = CameraRay(cam, i, j);
      double t0 = 0, t1 = Infinity<double>();
      if (ClipRayToBox(box, ray.origin, ray.direction, t0, t1)) return true;
    }
  return false;
}

TEST(TileCull, NeverDropsABoxThatARayOfTheTileMeets) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-2.5, 2.5), size(0.02, 0.8);
  for (bool ortho : {false, true}) {
    const CameraView<double> cam =
        MakeCamera({0.3, 0.5, 4}, {0, 0, 0}, {0, 1, 0}, ortho, 40, 3, 64, 48);
    int dropped = 0, kept = 0;
    for (int n = 0; n < 3000; ++n) {
      const Vec3<double> c(u(rng), u(rng), u(rng));
      const Vec3<double> half(size(rng), size(rng), size(rng));
      const Box<double> box{c - half, c + half};
      std::uniform_int_distribution<int> x(0, 56), y(0, 40), w(1, 8);
      const int x0 = x(rng), y0 = y(rng);
      const PixelRect rect{x0, y0, std::min(64, x0 + w(rng)), std::min(48, y0 + w(rng))};
      const bool may = BoxMayCoverPixels(cam, box, rect);
      if (!may) {
        ++dropped;
        ASSERT_FALSE(AnyRayMeets(cam, box, rect)) << "dropped a box a ray meets";
      } else {
        ++kept;
      }
    }
    EXPECT_GT(dropped, 1000);  // the test prunes, it does not just keep everything
    EXPECT_GT(kept, 100);
  }
}

TEST(TileCull, ConservativeCases) {
  const CameraView<double> cam = MakeCamera({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, false, 40, 2, 64, 48);
  const PixelRect corner{0, 0, 4, 4};
  // Reaching behind the camera, or infinite: kept.
  EXPECT_TRUE(BoxMayCoverPixels(cam, Box<double>{{-1, -1, 3}, {1, 1, 5}}, corner));
  const double inf = Infinity<double>();
  EXPECT_TRUE(BoxMayCoverPixels(cam, Box<double>{{-inf, -inf, -inf}, {inf, inf, inf}}, corner));
  // Empty: dropped everywhere.
  EXPECT_FALSE(BoxMayCoverPixels(cam, Box<double>{{inf, inf, inf}, {-inf, -inf, -inf}}, corner));
  // A small box at the centre of view is not seen by the top-left tile, and is by the centre one.
  const Box<double> centre{{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}};
  EXPECT_FALSE(BoxMayCoverPixels(cam, centre, corner));
  EXPECT_TRUE(BoxMayCoverPixels(cam, centre, PixelRect{30, 22, 34, 26}));
}

}  // namespace
}  // namespace fm
