#include "core/quadric.h"

#include <gtest/gtest.h>

#include <random>

#include "core/affine.h"
#include "core/shapes.h"

namespace fm {
namespace {

Quadric<double> RandomQuadric(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Quadric<double> q;
  for (double& c : q.c) c = u(rng);
  return q;
}

Vec3<double> RandomPoint(std::mt19937& rng, double r = 3.0) {
  std::uniform_real_distribution<double> u(-r, r);
  return {u(rng), u(rng), u(rng)};
}

TEST(Quadric, ValueFollowsSeedCoefficientOrder) {
  // Each coefficient alone, at p = (2, 3, 5).
  const Vec3<double> p(2, 3, 5);
  const double expected[kQuadricCoeffs] = {4, 9, 25, 6, 10, 15, 2, 3, 5, 1};
  for (int i = 0; i < kQuadricCoeffs; ++i) {
    Quadric<double> q{};
    q.c[i] = 1.0;
    EXPECT_EQ(q.Value(p), expected[i]) << "coefficient " << i;
  }
}

TEST(Quadric, GradientMatchesCentralDifferences) {
  std::mt19937 rng(7);
  for (int n = 0; n < 200; ++n) {
    const Quadric<double> q = RandomQuadric(rng);
    const Vec3<double> p = RandomPoint(rng);
    const Vec3<double> g = q.Gradient(p);
    const double h = 1e-5;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3<double> e(0.0);
      e[axis] = h;
      // A quadric's central difference is exact up to rounding.
      const double fd = (q.Value(p + e) - q.Value(p - e)) / (2 * h);
      EXPECT_NEAR(g[axis], fd, 1e-8 * (1 + std::abs(fd)));
    }
  }
}

TEST(Quadric, RayRestrictionEqualsValueAlongRay) {
  std::mt19937 rng(11);
  for (int n = 0; n < 200; ++n) {
    const Quadric<double> q = RandomQuadric(rng);
    const Vec3<double> o = RandomPoint(rng), d = glm::normalize(RandomPoint(rng));
    const Quadratic<double> r = q.OnRay(o, d);
    for (double t : {-2.0, 0.0, 0.7, 3.5}) {
      const double direct = q.Value(o + t * d);
      EXPECT_NEAR(r(t), direct, 1e-12 * (1 + std::abs(direct) + 40));
    }
  }
}

TEST(Quadric, SubstituteEqualsValueAtTransformedPoints) {
  std::mt19937 rng(3);
  for (int n = 0; n < 100; ++n) {
    const Quadric<double> q = RandomQuadric(rng);
    const Vec3<double> rot = RandomPoint(rng, 180.0), tr = RandomPoint(rng);
    std::uniform_real_distribution<double> s(0.3, 2.0);
    const Affine a = AffineFromTrs(tr, rot, {s(rng), s(rng), s(rng)});
    const Quadric<double> composed = Substitute(q, a);
    for (int k = 0; k < 10; ++k) {
      const Vec3<double> x = RandomPoint(rng);
      const double expected = q.Value(a(x));
      EXPECT_NEAR(composed.Value(x), expected, 1e-11 * (1 + std::abs(expected)) * 100);
    }
  }
}

TEST(Quadric, ToWorldMovesTheSurfaceWithTheObject) {
  const Affine worldFromObject = AffineFromTrs({10, -3, 2}, {30, 45, 60}, {2, 1, 0.5});
  const Quadric<double> object = SphereQuadric({0, 0, 0}, 1.0);
  const Quadric<double> world = ToWorld(object, worldFromObject);
  std::mt19937 rng(5);
  for (int k = 0; k < 50; ++k) {
    const Vec3<double> x = RandomPoint(rng, 1.5);
    EXPECT_NEAR(world.Value(worldFromObject(x)), object.Value(x), 1e-12);
  }
}

TEST(Quadric, AffineFromTrsRotatesAboutXThenYThenZ) {
  // 90° about x takes y to z; then 90° about z takes x to y.
  const Affine a = AffineFromTrs({0, 0, 0}, {90, 0, 90}, {1, 1, 1});
  const Vec3<double> y = a(Vec3<double>(0, 1, 0));
  EXPECT_NEAR(y.x, 0, 1e-15);
  EXPECT_NEAR(y.y, 0, 1e-15);
  EXPECT_NEAR(y.z, 1, 1e-15);
  const Vec3<double> x = a(Vec3<double>(1, 0, 0));
  EXPECT_NEAR(x.x, 0, 1e-15);
  EXPECT_NEAR(x.y, 1, 1e-15);
  EXPECT_NEAR(x.z, 0, 1e-15);
}

TEST(Quadratic, RootsAvoidCancellation) {
  // t² + 1e8 t + 1: the small root is -1e-8 (to 1e-16 relative); the textbook formula loses it.
  double r0, r1;
  ASSERT_EQ(SolveQuadratic(1.0, 1e8, 1.0, r0, r1), 2);
  EXPECT_NEAR(r1, -1.0000000000000000e-8, 1e-23);
  EXPECT_NEAR(r0, -1e8, 1e-7);
  ASSERT_EQ(SolveQuadratic(1.0, -1e8, 1.0, r0, r1), 2);
  EXPECT_NEAR(r0, 1e-8, 1e-23);
  // Float as well: the cancellation-free form keeps the small root to float precision.
  float f0, f1;
  ASSERT_EQ(SolveQuadratic(1.0f, 1e4f, 1.0f, f0, f1), 2);
  EXPECT_NEAR(f1, -1.0e-4f, 1e-11f);
}

TEST(Quadratic, DegenerateCases) {
  double r0, r1;
  EXPECT_EQ(SolveQuadratic(1.0, 0.0, 1.0, r0, r1), 0);  // no real root
  ASSERT_EQ(SolveQuadratic(0.0, 2.0, -4.0, r0, r1), 1);  // linear
  EXPECT_EQ(r0, 2.0);
  EXPECT_EQ(SolveQuadratic(0.0, 0.0, 1.0, r0, r1), 0);  // constant
  ASSERT_EQ(SolveQuadratic(1.0, 0.0, 0.0, r0, r1), 2);  // double root at 0
  EXPECT_EQ(r0, 0.0);
  EXPECT_EQ(r1, 0.0);
  ASSERT_EQ(SolveQuadratic(1.0, -2.0, 1.0, r0, r1), 2);  // double root at 1
  EXPECT_EQ(r0, 1.0);
  EXPECT_EQ(r1, 1.0);
}

TEST(Shapes, EllipsoidIsOneAtCentreAndZeroOnBoundary) {
  const Vec3<double> c(1, 2, 3), r(0.5, 2, 4);
  const Quadric<double> q = EllipsoidQuadric(c, r);
  EXPECT_DOUBLE_EQ(q.Value(c), 1.0);
  EXPECT_NEAR(q.Value(c + Vec3<double>(0.5, 0, 0)), 0.0, 1e-15);
  EXPECT_NEAR(q.Value(c + Vec3<double>(0, -2, 0)), 0.0, 1e-14);
  EXPECT_NEAR(q.Value(c + Vec3<double>(0, 0, 4)), 0.0, 1e-14);
  EXPECT_LT(q.Value(c + Vec3<double>(0, 0, 4.1)), 0.0);
}

TEST(Shapes, UnboundedShapesArePositiveInside) {
  EXPECT_GT(PlaneQuadric({0, 1, 0}, 1.0).Value({5, 0.5, -7}), 0.0);
  EXPECT_LT(PlaneQuadric({0, 1, 0}, 1.0).Value({5, 1.5, -7}), 0.0);
  EXPECT_NEAR(PlaneQuadric({0, 2, 0}, 1.0).Value({0, 1, 0}), 0.0, 1e-15);
  const Quadric<double> cyl = CylinderQuadric({1, 0, 0}, {0, 0, 1}, 0.5);
  EXPECT_DOUBLE_EQ(cyl.Value({1, 0, 100}), 1.0);
  EXPECT_NEAR(cyl.Value({1.5, 0, -30}), 0.0, 1e-13);
  const Quadric<double> cone = ConeQuadric({0, 0, 0}, {0, 0, 1}, 45.0);
  EXPECT_GT(cone.Value({0, 0, 2}), 0.0);
  EXPECT_NEAR(cone.Value({1, 0, 1}), 0.0, 1e-15);
  EXPECT_GT(cone.Value({0, 0.5, -2}), 0.0);  // both nappes
  const Quadric<double> par = ParaboloidQuadric({0, 0, 0}, {0, 1, 0}, 2.0);
  EXPECT_NEAR(par.Value({2, 1, 0}), 0.0, 1e-15);
  EXPECT_GT(par.Value({0, 1, 0}), 0.0);
  const Quadric<double> h1 = HyperboloidQuadric({0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 1);
  EXPECT_NEAR(h1.Value({1, 0, 0}), 0.0, 1e-15);
  EXPECT_NEAR(h1.Value({std::sqrt(2.0), 0, 1}), 0.0, 1e-15);
  const Quadric<double> h2 = HyperboloidQuadric({0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 2);
  EXPECT_LT(h2.Value({0, 0, 0}), 0.0);
  EXPECT_NEAR(h2.Value({0, 0, 1}), 0.0, 1e-15);
  EXPECT_GT(h2.Value({0, 0, 3}), 0.0);
}

}  // namespace
}  // namespace fm
