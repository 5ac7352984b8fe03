// Numerical stability at the extremes of scale, position, degree and precision: concrete expected
// values from analytic solutions or a long double reference.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/bounds.h"
#include "core/render_pixel.h"
#include "core/scene.h"
#include "core/shapes.h"

namespace fm {
namespace {

// One free form seen by a 65×65 camera at `eye` looking at `target`; the centre pixel's ray is
// exactly the view axis.
SceneData OneObject(Quadric<double> base, std::vector<Perturbation<double>> ps, int degree,
                    Vec3<double> eye, Vec3<double> target) {
  SceneData s;
  s.width = s.height = 65;
  s.camera = MakeCamera(eye, target, {0, 1, 0}, false, 30.0, 2.0, 65, 65);
  s.materials = {MaterialView<double>{Vec3<double>(0.8), 0.1, 0.8, 0.4, 32.0}};
  FreeFormData ff;
  ff.base = base;
  ff.perturbations = std::move(ps);
  ff.degree = degree;
  ff.bounds = AutomaticBounds(ff.base, ff.perturbations).value();
  s.objects.push_back(ff);
  return s;
}

template <class T> double CentreDepth(const SceneData& s, Method method = Method::Exact) {
  const FlatScene<T> flat(s);
  TraceSettings ts;
  ts.method = method;
  return double(RenderPixel(flat.View(), ts, 32, 32).depth);
}

TEST(Stability, ObjectFarFromTheOriginIsHitAccuratelyInBothPrecisions) {
  // A unit sphere 3.7e4 from the origin, seen from 10 away: its world coefficients cancel (q0 is
  // −1.4e9 + 1), so it is evaluated about its own centre.
  const Vec3<double> c(1e4, -2e4, 3e4);
  const SceneData s = OneObject(SphereQuadric(c, 1.0), {}, 3, c + Vec3<double>(0, 0, 10), c);
  EXPECT_NEAR(CentreDepth<double>(s), 9.0, 1e-9);
  EXPECT_NEAR(CentreDepth<float>(s), 9.0, 2e-3);  // float resolution at 3.7e4 is 2e-3
  EXPECT_NEAR(CentreDepth<double>(s, Method::Interval), 9.0, 1e-4);
  EXPECT_NEAR(CentreDepth<float>(s, Method::March), 9.0, 2e-3);
}

TEST(Stability, TinyAndHugeObjectsAreHitAtTheirScale) {
  for (double scale : {1e-3, 1e3}) {
    const Vec3<double> c(0.5 * scale, 0.25 * scale, 0);
    const SceneData s = OneObject(EllipsoidQuadric(c, Vec3<double>(scale, 0.5 * scale, 2 * scale)),
                                  {}, 3, c + Vec3<double>(0, 0, 10 * scale), c);
    // The view axis meets the ellipsoid's z radius, 2·scale, at depth 8·scale.
    EXPECT_NEAR(CentreDepth<double>(s) / scale, 8.0, 1e-12) << scale;
    EXPECT_NEAR(CentreDepth<float>(s) / scale, 8.0, 1e-5) << scale;
    EXPECT_NEAR(CentreDepth<double>(s, Method::Interval) / scale, 8.0, 1e-4) << scale;
  }
}

TEST(Stability, FreeFormNearOneE18IsEvaluatedToFullPrecision) {
  // F' = (1 − r²) + 1·max(r², 0)³ at r = 1e3: 1e18 − 1e6 + 1, gradient (6r⁵ − 2r)·p/r.
  Quadric<double> r2;
  r2.c[kXX] = r2.c[kYY] = r2.c[kZZ] = 1.0;
  const std::vector<Perturbation<double>> ps = {{r2, 1.0}};
  const Box<double> box{Vec3<double>(-2e3), Vec3<double>(2e3)};
  const FreeFormView<double> ff{SphereQuadric({0, 0, 0}, 1.0), ps.data(), 1, 3, box, 0};
  const Vec3<double> p(600.0, 0.0, 800.0);  // r = 1000
  const double value = FreeFormValue(ff, p);
  EXPECT_NEAR(value, 1e18 - 1e6 + 1.0, 1e18 * 4e-16);
  const Vec3<double> g = FreeFormGradient(ff, p);
  const double dr = 6e15 - 2e3;
  EXPECT_NEAR(g.x, dr * 0.6, dr * 1e-15);
  EXPECT_NEAR(g.z, dr * 0.8, dr * 1e-15);
  EXPECT_EQ(g.y, 0.0);
  const Interval<double> range = FreeFormRange(ff, Box<double>{p - 1.0, p + 1.0});
  EXPECT_TRUE(range.Contains(value));
  EXPECT_FALSE(range.maybeNaN);
}

// F'(t) along the ray, in long double, for the reference root.
long double ReferenceValue(const Quadric<double>& base, const std::vector<Perturbation<double>>& ps,
                           int degree, Vec3<double> o, Vec3<double> d, long double t) {
  auto q = [&](const Quadric<double>& qq) {
    const long double x = o.x + t * d.x, y = o.y + t * d.y, z = o.z + t * d.z;
    const double* c = qq.c;
    return c[kXX] * x * x + c[kYY] * y * y + c[kZZ] * z * z + c[kXY] * x * y + c[kXZ] * x * z +
           c[kYZ] * y * z + c[kX] * x + c[kY] * y + c[kZ] * z + (long double)c[k0];
  };
  long double v = q(base);
  for (const auto& p : ps) {
    const long double qi = q(p.quadric);
    if (qi > 0) {
      long double pw = 1;
      for (int k = 0; k < degree; ++k) pw *= qi;
      v += p.factor * pw;
    }
  }
  return v;
}

TEST(Stability, EveryDegreeFromOneToEightHitsTheReferenceRoot) {
  // A sphere with a bump; the ray along −z through the bump's flank. The reference is bisection
  // of the long double function between the last negative and first positive of a fine scan.
  const Quadric<double> base = SphereQuadric({0, 0, 0}, 1.0);
  const std::vector<Perturbation<double>> ps = {{SphereQuadric({0.3, 0.2, 0.9}, 0.5), 3.0}};
  const Vec3<double> o(0.35, 0.25, 4.0), d(0, 0, -1);
  for (int degree = 1; degree <= 8; ++degree) {
    long double lo = 0, hi = 0;
    for (int i = 0; i <= 400000; ++i) {
      const long double t = 4.0L * i / 400000;
      if (ReferenceValue(base, ps, degree, o, d, t) >= 0) {
        hi = t;
        break;
      }
      lo = t;
    }
    ASSERT_GT(hi, 0) << degree;
    for (int k = 0; k < 80; ++k) {
      const long double m = 0.5L * (lo + hi);
      (ReferenceValue(base, ps, degree, o, d, m) >= 0 ? hi : lo) = m;
    }
    const Box<double> box = AutomaticBounds(base, ps).value();
    const FreeFormView<double> ff{base, ps.data(), 1, degree, box, 0};
    double t = 0;
    ASSERT_TRUE(Intersect(ff, TraceSettings{}, o, d, 0.0, Infinity<double>(), t)) << degree;
    EXPECT_NEAR(t, double(hi), 1e-10) << degree;
    std::vector<Perturbation<float>> pf = {ps[0].Cast<float>()};
    const FreeFormView<float> f{base.Cast<float>(), pf.data(), 1, degree, box.Cast<float>(), 0};
    float tf = 0;
    ASSERT_TRUE(Intersect(f, TraceSettings{}, Vec3<float>(o), Vec3<float>(d), 0.0f,
                          Infinity<float>(), tf))
        << degree;
    EXPECT_NEAR(tf, double(hi), 2e-5) << degree;
  }
}

TEST(Stability, TwoSpheresJustTouchingAreHitAtTheContact) {
  // Unit spheres at x = ±1 meet at the origin. A ray along y through the origin touches both
  // there, tangentially, and nowhere else.
  std::vector<TreeNode<double>> nodes = {{BlendOp<double>{NodeOp::Leaf, {}}, 0},
                                         {BlendOp<double>{NodeOp::Leaf, {}}, 1},
                                         {BlendOp<double>{NodeOp::Union, {}}, -1}};
  const Box<double> box{{-2, -1, -1}, {2, 1, 1}};
  std::vector<FreeFormView<double>> leaves = {
      {SphereQuadric({-1, 0, 0}, 1.0), nullptr, 0, 3, box, 0},
      {SphereQuadric({1, 0, 0}, 1.0), nullptr, 0, 3, box, 0}};
  const TreeView<double> tree{nodes.data(), 3, leaves.data(), 2, box, 0};
  for (Method m : {Method::Exact, Method::Interval}) {
    TraceSettings ts;
    ts.method = m;
    double t = 0;
    ASSERT_TRUE(Intersect(tree, ts, {0, -3, 0}, {0, 1, 0}, 0.0, Infinity<double>(), t));
    EXPECT_NEAR(t, 3.0, 1e-4);
    // Just beside the contact the ray misses both.
    EXPECT_FALSE(Intersect(tree, ts, {0, -3, 0.01}, {0, 1, 0}, 0.0, Infinity<double>(), t));
  }
}

TEST(Stability, FloatAgreesWithDoubleAwayFromTangents) {
  const Quadric<double> base = EllipsoidQuadric({0, 0, 0}, {1.0, 0.8, 0.6});
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Perturbation<double>> ps;
  for (int i = 0; i < 6; ++i)
    ps.push_back({SphereQuadric({u(rng), u(rng) * 0.8, u(rng) * 0.6}, 0.35), i % 2 ? 5.0 : -2.0});
  const Box<double> box = AutomaticBounds(base, ps).value();
  const FreeFormView<double> fd{base, ps.data(), int(ps.size()), 3, box, 0};
  std::vector<Perturbation<float>> pf;
  for (const auto& p : ps) pf.push_back(p.Cast<float>());
  const FreeFormView<float> ff{base.Cast<float>(), pf.data(), int(pf.size()), 3, box.Cast<float>(),
                               0};
  int compared = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3<double> o(u(rng) * 1.2, u(rng) * 1.2, 4.0);
    const Vec3<double> d = glm::normalize(Vec3<double>(u(rng), u(rng), 0) - o);
    double td = 0;
    float tf = 0;
    const bool hd = Intersect(fd, TraceSettings{}, o, d, 0.0, Infinity<double>(), td);
    const bool hf =
        Intersect(ff, TraceSettings{}, Vec3<float>(o), Vec3<float>(d), 0.0f, Infinity<float>(), tf);
    if (hd != hf) {
      // Only a ray that grazes the surface may disagree: the double function gets within float
      // resolution of 0 on it.
      const double t = hd ? td : double(tf);
      EXPECT_LT(std::abs(FreeFormValue(fd, o + t * d)), 1e-3) << i;
      continue;
    }
    if (!hd) continue;
    ++compared;
    EXPECT_NEAR(tf, td, 1e-4) << i;
  }
  EXPECT_GT(compared, 1500);
}

}  // namespace
}  // namespace fm
