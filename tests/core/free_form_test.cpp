#include "core/free_form.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/affine.h"
#include "core/bounds.h"
#include "core/shapes.h"

namespace fm {
namespace {

struct TestForm {
  Quadric<double> base;
  std::vector<Perturbation<double>> perturbations;
  int degree;

  FreeFormView<double> View() const {
    return {base, perturbations.data(), int(perturbations.size()), degree, {}, 0};
  }
};

TestForm SeedFigure2(int degree) {
  // The seed's Fig. 2 object: an ellipsoid with one positive and one negative perturbation.
  return {EllipsoidQuadric({0, 0, 0}, {1.0, 0.8, 0.6}),
          {{SphereQuadric({0.8, 0.0, 0.0}, 0.5), 3.0}, {SphereQuadric({-0.2, 0.5, 0.4}, 0.4), -2.0}},
          degree};
}

TEST(FreeForm, ValueAddsPowersOfPositivePartsOnly) {
  const TestForm f = SeedFigure2(3);
  const FreeFormView<double> v = f.View();
  const Vec3<double> p(0.9, 0.1, 0.0);
  const double q0 = f.perturbations[0].quadric.Value(p);
  const double q1 = f.perturbations[1].quadric.Value(p);
  ASSERT_GT(q0, 0);
  ASSERT_LT(q1, 0);
  EXPECT_DOUBLE_EQ(FreeFormValue(v, p), f.base.Value(p) + 3.0 * q0 * q0 * q0);
}

TEST(FreeForm, GradientMatchesFiniteDifferencesForEveryDegree) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int degree = 1; degree <= kMaxDegree; ++degree) {
    const TestForm f = SeedFigure2(degree);
    const FreeFormView<double> v = f.View();
    for (int n = 0; n < 300; ++n) {
      const Vec3<double> p(u(rng), u(rng), u(rng));
      // Central differences are only valid away from a perturbation's edge for k = 1.
      bool nearEdge = false;
      for (const auto& q : f.perturbations) nearEdge |= std::abs(q.quadric.Value(p)) < 1e-3;
      if (nearEdge) continue;
      const Vec3<double> g = FreeFormGradient(v, p);
      const double h = 1e-6;
      for (int axis = 0; axis < 3; ++axis) {
        Vec3<double> e(0.0);
        e[axis] = h;
        const double fd = (FreeFormValue(v, p + e) - FreeFormValue(v, p - e)) / (2 * h);
        EXPECT_NEAR(g[axis], fd, 1e-6 * (1 + std::abs(fd))) << "degree " << degree;
      }
    }
  }
}

TEST(FreeForm, OutwardNormalPointsOutOfTheSolid) {
  const TestForm f = SeedFigure2(3);
  const FreeFormView<double> v = f.View();
  const Vec3<double> p(0, 0.8, 0);  // on the base ellipsoid, away from both perturbations
  ASSERT_NEAR(FreeFormValue(v, p), 0.0, 1e-12);
  const Vec3<double> n = OutwardNormal(v, p);
  EXPECT_NEAR(n.y, 1.0, 1e-12);
  EXPECT_LT(FreeFormValue(v, p + 1e-3 * n), 0.0);
  EXPECT_GT(FreeFormValue(v, p - 1e-3 * n), 0.0);
}

TEST(FreeForm, DegreeTwoNormalIsContinuousButItsDerivativeBreaks) {
  // Across the edge of a perturbation Q = 0 the second derivative of Q^k jumps for k = 2 and is
  // continuous for k = 3: the seed's broken highlight. Measured as the jump of the gradient's
  // directional derivative across the edge.
  for (int degree : {2, 3}) {
    TestForm f{EllipsoidQuadric({0, 0, 0}, {1, 1, 1}), {{SphereQuadric({1, 0, 0}, 0.5), 1.0}}, degree};
    const FreeFormView<double> v = f.View();
    const double h = 1e-6;
    auto gx = [&](double x) { return FreeFormGradient(v, Vec3<double>(x, 0, 0)).x; };
    const double edge = 0.5;  // Q = 0 at x = 0.5 along the x axis
    const double slopeIn = (gx(edge + 2 * h) - gx(edge + h)) / h;
    const double slopeOut = (gx(edge - h) - gx(edge - 2 * h)) / h;
    const double jump = std::abs(slopeIn - slopeOut);
    if (degree == 2) EXPECT_GT(jump, 1.0);
    else EXPECT_LT(jump, 1e-2);
  }
}

TEST(Bounds, EllipsoidBoxIsTheAnalyticBox) {
  const QuadricSetBounds b = BoundsOfQuadricSet(EllipsoidQuadric({1, -2, 3}, {0.5, 2, 4}));
  ASSERT_EQ(b.kind, QuadricSetKind::Bounded);
  EXPECT_NEAR(b.box.lo.x, 0.5, 1e-9);
  EXPECT_NEAR(b.box.hi.x, 1.5, 1e-9);
  EXPECT_NEAR(b.box.lo.y, -4, 1e-9);
  EXPECT_NEAR(b.box.hi.y, 0, 1e-9);
  EXPECT_NEAR(b.box.lo.z, -1, 1e-9);
  EXPECT_NEAR(b.box.hi.z, 7, 1e-9);
}

TEST(Bounds, KindsOfQuadricSets) {
  EXPECT_EQ(BoundsOfQuadricSet(PlaneQuadric({0, 0, 1}, 0)).kind, QuadricSetKind::Unbounded);
  EXPECT_EQ(BoundsOfQuadricSet(CylinderQuadric({0, 0, 0}, {0, 0, 1}, 1)).kind,
            QuadricSetKind::Unbounded);
  Quadric<double> empty = SphereQuadric({0, 0, 0}, 1);
  empty.c[k0] = -1;  // -|p|² - 1 < 0 everywhere
  EXPECT_EQ(BoundsOfQuadricSet(empty).kind, QuadricSetKind::Empty);
}

TEST(Bounds, RotatedSlabsAndCylindersStayUnbounded) {
  // Rotation leaves rounding-size minors in a rank-deficient A; their sign must not make a slab
  // or a cylinder look bounded.
  Quadric<double> slab;  // 1 − y² >= 0
  slab.c[kYY] = -1;
  slab.c[k0] = 1;
  const Affine worldFromObject = AffineFromTrs({0.3, -0.2, 0.1}, {30, 40, 0}, Vec3<double>(1.0));
  EXPECT_EQ(BoundsOfQuadricSet(ToWorld(slab, worldFromObject)).kind, QuadricSetKind::Unbounded);
  const Quadric<double> cylinder = CylinderQuadric({0, 0, 0}, {0, 0, 1}, 1);
  for (const Vec3<double> angles : {Vec3<double>(30, 40, 0), Vec3<double>(17, -63, 81)}) {
    const Affine a = AffineFromTrs({1, 2, 3}, angles, Vec3<double>(1.0));
    EXPECT_EQ(BoundsOfQuadricSet(ToWorld(cylinder, a)).kind, QuadricSetKind::Unbounded);
    // A rotated ellipsoid stays bounded.
    EXPECT_EQ(BoundsOfQuadricSet(ToWorld(EllipsoidQuadric({0, 0, 0}, {1, 0.1, 3}), a)).kind,
              QuadricSetKind::Bounded);
  }
}

TEST(Bounds, PositivePerturbationsExtendTheBoxNegativeOnesDoNot) {
  const Quadric<double> base = SphereQuadric({0, 0, 0}, 1);
  const std::vector<Perturbation<double>> ps = {{SphereQuadric({1.2, 0, 0}, 0.5), 2.0},
                                                {SphereQuadric({0, -1.5, 0}, 1.0), -2.0}};
  const auto box = AutomaticBounds(base, ps);
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR(box->hi.x, 1.7, 1e-9);
  EXPECT_NEAR(box->lo.y, -1.0, 1e-9);
  const std::vector<Perturbation<double>> unbounded = {{PlaneQuadric({0, 1, 0}, 0), 1.0}};
  EXPECT_FALSE(AutomaticBounds(base, unbounded).has_value());
}

TEST(Bounds, EverySolidSampleLiesInsideTheBox) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3, 3);
  const TestForm f = SeedFigure2(3);
  const auto box = AutomaticBounds(f.base, f.perturbations);
  ASSERT_TRUE(box.has_value());
  int inside = 0;
  for (int n = 0; n < 200000; ++n) {
    const Vec3<double> p(u(rng), u(rng), u(rng));
    if (FreeFormValue(f.View(), p) < 0) continue;
    ++inside;
    EXPECT_TRUE(glm::all(glm::lessThanEqual(box->lo, p)) && glm::all(glm::lessThanEqual(p, box->hi)));
  }
  EXPECT_GT(inside, 1000);
}

}  // namespace
}  // namespace fm
