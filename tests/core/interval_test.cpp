#include "core/interval.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/shapes.h"

namespace fm {
namespace {

// A random interval and points sampled in it, ends included.
struct Sampled {
  Interval<double> iv;
  std::vector<double> xs;
};
Sampled RandomInterval(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3, 3), t(0, 1);
  double a = u(rng), b = u(rng);
  if (b < a) std::swap(a, b);
  Sampled s{{a, b, false}, {a, b}};
  for (int i = 0; i < 8; ++i) s.xs.push_back(a + (b - a) * t(rng));
  return s;
}

TEST(Interval, EveryOperatorContainsItsSampledValues) {
  std::mt19937 rng(31);
  int checked = 0;
  for (int n = 0; n < 10000; ++n) {
    const Sampled a = RandomInterval(rng), b = RandomInterval(rng);
    const Interval<double> sum = a.iv + b.iv, diff = a.iv - b.iv, prod = a.iv * b.iv;
    const Interval<double> sq = Square(a.iv), mn = Min(a.iv, b.iv), mx = Max(a.iv, b.iv);
    const Interval<double> cube = PowInt(a.iv, 3), fourth = PowInt(a.iv, 4), scaled = -2.5 * a.iv;
    const Interval<double> root = Sqrt(a.iv);
    for (double x : a.xs) {
      for (double y : b.xs) {
        ASSERT_TRUE(sum.Contains(x + y));
        ASSERT_TRUE(diff.Contains(x - y));
        ASSERT_TRUE(prod.Contains(x * y));
        ASSERT_TRUE(mn.Contains(std::min(x, y)));
        ASSERT_TRUE(mx.Contains(std::max(x, y)));
        ++checked;
      }
      ASSERT_TRUE(sq.Contains(x * x));
      ASSERT_TRUE(cube.Contains(x * x * x));
      ASSERT_TRUE(fourth.Contains(x * x * x * x));
      ASSERT_TRUE(scaled.Contains(-2.5 * x));
      if (x >= 0) {
        ASSERT_TRUE(root.Contains(std::sqrt(x)));
      }
    }
    EXPECT_EQ(root.maybeNaN, a.iv.lo < 0);
  }
  EXPECT_EQ(checked, 10000 * 100);
}

TEST(Interval, SquareIsTighterThanAProduct) {
  const Interval<double> x{-1, 2};
  const Interval<double> sq = Square(x), prod = x * x;
  EXPECT_EQ(sq.lo, 0.0);
  EXPECT_LE(sq.hi, std::nextafter(4.0, 5.0));
  EXPECT_LT(prod.lo, -1.9);  // the product cannot know both factors are x
  EXPECT_GE(PowInt(x, 4).lo, 0.0);
}

TEST(Interval, QuadricAndFreeFormRangesContainEverySampleOfTheBox) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> u(-1.5, 1.5), t(0, 1), f(-3, 3);
  const std::vector<Perturbation<double>> ps = {{SphereQuadric({0.8, 0, 0}, 0.5), 3.0},
                                                {SphereQuadric({-0.3, 0.35, 0.45}, 0.4), -4.0}};
  for (int degree : {1, 2, 3, 8}) {
    const FreeFormView<double> ff{EllipsoidQuadric({0, 0, 0}, {1, 0.8, 0.6}), ps.data(), 2,
                                  degree, {}, 0};
    for (int n = 0; n < 2500; ++n) {
      Vec3<double> a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
      const Box<double> box{glm::min(a, b), glm::max(a, b)};
      const Interval<double> qr = QuadricRange(ps[0].quadric, box), fr = FreeFormRange(ff, box);
      for (int k = 0; k < 10; ++k) {
        const Vec3<double> p = box.lo + Vec3<double>(t(rng), t(rng), t(rng)) * (box.hi - box.lo);
        ASSERT_TRUE(qr.Contains(ps[0].quadric.Value(p)));
        ASSERT_TRUE(fr.Contains(FreeFormValue(ff, p))) << "degree " << degree;
      }
    }
  }
}

}  // namespace
}  // namespace fm
