// exact against dense brute-force sampling, pixel by pixel, on every example clip: no pixel where
// sampling finds a surface and exact does not, and where both do, exact's depth lies between the
// last negative and the first non-negative sample. Rays whose largest sampled F' is within
// rounding of 0 graze a silhouette the sampling cannot resolve and are skipped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/render_pixel.h"
#include "render_test_util.h"

namespace fm {
namespace {

constexpr int kSamples = 10000;

struct Sampled {
  bool hit = false;
  double t = Infinity<double>();
  double tBefore = 0;  // the last sample before t, where F' < 0
  double peak = -Infinity<double>();
};

double Value(const FreeFormView<double>& ff, Vec3<double> p) { return FreeFormValue(ff, p); }
double Value(const MorphView<double>& m, Vec3<double> p) { return MorphValue(m, p); }
double Value(const TreeView<double>& t, Vec3<double> p) { return TreeValue(t, p); }

// Free forms, morphs and trees alike: sample inside the object's box.
template <class Object> Sampled SampleObject(const Object& object, const Ray<double>& ray) {
  Sampled s;
  double t0 = 0, t1 = Infinity<double>();
  if (!ClipRayToBox(object.bounds, ray.origin, ray.direction, t0, t1)) return s;
  double prev = t0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = t0 + (t1 - t0) * i / kSamples;
    const double f = Value(object, ray.origin + t * ray.direction);
    s.peak = std::max(s.peak, f);
    if (f >= 0 && !s.hit) {
      s.hit = true;
      s.t = t;
      s.tBefore = prev;
    }
    prev = t;
  }
  return s;
}

TEST(ExactAgainstSampling, NoPixelWhereSamplingFindsASurfaceThatExactMisses) {
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    const std::string clip = cf.Name();
    SceneData scene = cf.scene;
    scene.camera.width = 48;
    scene.camera.height = 36;
    const FlatScene<double> flat(scene);
    const SceneView<double>& view = flat.View();
    int compared = 0, exactOnly = 0;
    for (int j = 0; j < 36; ++j) {
      for (int i = 0; i < 48; ++i) {
        const Ray<double> ray = CameraRay(view.camera, i, j);
        auto compare = [&](const auto& object, int k) {
          const Sampled s = SampleObject(object, ray);
          double t;
          const bool hit = Intersect(object, TraceSettings{}, ray.origin, ray.direction, 0.0,
                                     Infinity<double>(), t);
          if (std::abs(s.peak) < 1e-9) return;
          ++compared;
          if (s.hit) {
            ASSERT_TRUE(hit) << clip << " pixel (" << i << ", " << j << ") object " << k
                             << ": sampling finds F' >= 0 at t = " << s.t;
            EXPECT_LE(t, s.t + 1e-12) << clip << " pixel (" << i << ", " << j << ")";
            EXPECT_GE(t, s.tBefore - 1e-12) << clip << " pixel (" << i << ", " << j << ")";
          } else if (hit) {
            ++exactOnly;  // a crossing narrower than the sample spacing
          }
        };
        for (int k = 0; k < view.objectCount; ++k) compare(view.objects[k], k);
        for (int k = 0; k < view.morphCount; ++k) compare(view.morphs[k], view.objectCount + k);
        for (int k = 0; k < view.treeCount; ++k)
          compare(view.trees[k], view.objectCount + view.morphCount + k);
      }
    }
    std::printf("%s: %d rays compared, %d found only by exact\n", clip.c_str(), compared,
                exactOnly);
    EXPECT_GT(compared, 48 * 36 / 2);
  }
}

}  // namespace
}  // namespace fm
