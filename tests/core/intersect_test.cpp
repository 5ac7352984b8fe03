#include "core/intersect.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/bounds.h"
#include "core/shapes.h"

namespace fm {
namespace {

struct TestForm {
  Quadric<double> base;
  std::vector<Perturbation<double>> perturbations;
  int degree = 3;
  Box<double> bounds;

  static TestForm Make(Quadric<double> base, std::vector<Perturbation<double>> ps, int degree = 3) {
    TestForm f{base, std::move(ps), degree, {}};
    f.bounds = AutomaticBounds(f.base, f.perturbations).value();
    return f;
  }
  FreeFormView<double> View() const {
    return {base, perturbations.data(), int(perturbations.size()), degree, bounds, 0};
  }
  std::vector<Perturbation<float>> floatPerturbations() const {
    std::vector<Perturbation<float>> out;
    for (const auto& p : perturbations) out.push_back(p.Cast<float>());
    return out;
  }
};

TraceSettings Marching(const MarchSettings& march) {
  TraceSettings ts;
  ts.method = Method::March;
  ts.march = march;
  return ts;
}

Vec3<double> RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(Vec3<double>(n(rng), n(rng), n(rng)));
}

// Rays from a sphere of radius 5 around the origin toward random points of the unit cube.
struct RaySample {
  Vec3<double> o, d;
};
std::vector<RaySample> RandomRays(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<RaySample> rays;
  for (int i = 0; i < count; ++i) {
    const Vec3<double> o = 5.0 * RandomUnit(rng);
    const Vec3<double> target(u(rng), u(rng), u(rng));
    rays.push_back({o, glm::normalize(target - o)});
  }
  return rays;
}

TEST(IntersectExact, MatchesAnalyticSphere) {
  const TestForm f = TestForm::Make(SphereQuadric({0.1, -0.2, 0.3}, 0.9), {});
  int hits = 0;
  for (const RaySample& r : RandomRays(5000, 1)) {
    // Analytic: |o + t d − c|² = R², first root.
    const Vec3<double> oc = r.o - Vec3<double>(0.1, -0.2, 0.3);
    const double b = glm::dot(oc, r.d), c = glm::dot(oc, oc) - 0.81;
    const double disc = b * b - c;
    double t;
    const bool hit = Intersect(f.View(), TraceSettings{}, r.o, r.d, 0.0, Infinity<double>(), t);
    if (disc <= 1e-12) {
      if (disc < -1e-12) {
        EXPECT_FALSE(hit);
      }
      continue;
    }
    ASSERT_TRUE(hit);
    ++hits;
    const double q = -b - std::sqrt(disc);
    const double expected = c / (-b + std::sqrt(disc)) < q ? c / (-b + std::sqrt(disc)) : q;
    EXPECT_LE(std::abs(t - expected), 1e-9 * expected);
  }
  EXPECT_GT(hits, 1000);
}

TEST(IntersectExact, MatchesAnalyticEllipsoidInDoubleAndFloat) {
  const Vec3<double> radii(1.0, 0.8, 0.6);
  const TestForm f = TestForm::Make(EllipsoidQuadric({0, 0, 0}, radii), {});
  FreeFormView<float> vf{f.base.Cast<float>(), nullptr, 0, 3, f.bounds.Cast<float>(), 0};
  int hits = 0;
  for (const RaySample& r : RandomRays(5000, 2)) {
    // Scale space so the ellipsoid is the unit sphere; t is unchanged by the scaling.
    const Vec3<double> o = r.o / radii, d = r.d / radii;
    const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1;
    const double disc = b * b - a * c;
    double t;
    const bool hit = Intersect(f.View(), TraceSettings{}, r.o, r.d, 0.0, Infinity<double>(), t);
    if (std::abs(disc) < 1e-10) continue;
    ASSERT_EQ(hit, disc > 0);
    if (!hit) continue;
    ++hits;
    const double expected = c / (-b + std::sqrt(disc));  // the near root, cancellation-free
    EXPECT_LE(std::abs(t - expected), 1e-9 * expected);
    float tf;
    ASSERT_TRUE(Intersect(vf, TraceSettings{}, Vec3<float>(r.o), Vec3<float>(r.d), 0.0f,
                          Infinity<float>(), tf));
    EXPECT_LE(std::abs(tf - expected), 1e-4 * expected);
  }
  EXPECT_GT(hits, 1000);
}

TEST(IntersectExact, GrazingAndTangentRays) {
  const TestForm f = TestForm::Make(SphereQuadric({0, 0, 0}, 1.0), {});
  double t;
  // Exactly tangent: touches at x = 0.
  ASSERT_TRUE(
      Intersect(f.View(), TraceSettings{}, {-5, 1, 0}, {1, 0, 0}, 0.0, Infinity<double>(), t));
  EXPECT_NEAR(t, 5.0, 1e-12);
  // Grazing by 1e-12 inside: a chord of length 2·sqrt(2e-12) ≈ 2.8e-6.
  ASSERT_TRUE(Intersect(f.View(), TraceSettings{}, {-5, 1 - 1e-12, 0}, {1, 0, 0}, 0.0,
                        Infinity<double>(), t));
  EXPECT_NEAR(t, 5.0 - std::sqrt(2e-12), 1e-9);
  // Missing by 1e-12: no hit.
  EXPECT_FALSE(Intersect(f.View(), TraceSettings{}, {-5, 1 + 1e-12, 0}, {1, 0, 0}, 0.0,
                         Infinity<double>(), t));
}

TEST(IntersectExact, StartsInsideReturnsTheRayStart) {
  const TestForm f = TestForm::Make(SphereQuadric({0, 0, 0}, 1.0), {});
  double t;
  ASSERT_TRUE(
      Intersect(f.View(), TraceSettings{}, {0.2, 0, 0}, {1, 0, 0}, 0.0, Infinity<double>(), t));
  EXPECT_EQ(t, 0.0);
}

// Dense sampling of F' along a ray: the first sample index where F' >= 0, with its t.
struct Sampled {
  bool hit;
  double t;
  double peak;  // largest sampled F'
};
Sampled BruteForce(const FreeFormView<double>& v, Vec3<double> o, Vec3<double> d, double t0,
                   double t1, int samples) {
  Sampled s{false, 0, -Infinity<double>()};
  for (int i = 0; i <= samples; ++i) {
    const double t = t0 + (t1 - t0) * i / samples;
    const double f = FreeFormValue(v, o + t * d);
    s.peak = std::max(s.peak, f);
    if (f >= 0 && !s.hit) {
      s.hit = true;
      s.t = t;
    }
  }
  return s;
}

TEST(IntersectExact, AgreesWithDenseSamplingOnPerturbedForms) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int degree : {1, 2, 3, 5, 8}) {
    std::vector<Perturbation<double>> ps;
    for (int i = 0; i < 8; ++i) {
      const Vec3<double> c = 0.8 * RandomUnit(rng);
      ps.push_back({SphereQuadric(c, 0.3 + 0.2 * std::abs(u(rng))), i % 3 == 2 ? -1.5 : 1.0});
    }
    const TestForm f = TestForm::Make(EllipsoidQuadric({0, 0, 0}, {1, 0.8, 0.6}), ps, degree);
    int disagreements = 0, hits = 0;
    for (const RaySample& r : RandomRays(1500, 100 + degree)) {
      double t0 = 0, t1 = Infinity<double>();
      if (!ClipRayToBox(f.bounds, r.o, r.d, t0, t1)) continue;
      const Sampled s = BruteForce(f.View(), r.o, r.d, t0, t1, 20000);
      double t;
      const bool hit = Intersect(f.View(), TraceSettings{}, r.o, r.d, 0.0, Infinity<double>(), t);
      hits += hit;
      // Rays whose peak is within rounding of 0 graze a silhouette the sampling cannot resolve.
      if (std::abs(s.peak) < 1e-9) continue;
      const double step = (t1 - t0) / 20000;
      if (hit != s.hit) {
        // Exact may find a crossing narrower than the sample spacing; sampling never finds one
        // exact misses.
        EXPECT_TRUE(hit) << "degree " << degree << ": sampling hit at t=" << s.t;
        if (!hit) ++disagreements;
        continue;
      }
      if (hit) {
        EXPECT_LE(t, s.t + 1e-12);         // never after the first positive sample
        EXPECT_GE(t, s.t - step - 1e-12);  // and after the last negative one
        EXPECT_NEAR(FreeFormValue(f.View(), r.o + t * r.d), 0.0, 1e-9);
      }
    }
    EXPECT_EQ(disagreements, 0);
    EXPECT_GT(hits, 200);
  }
}

TEST(IntersectExact, FindsAThinShellThatMarchingSkips) {
  // A unit sphere hollowed by a strongly negative perturbation: a shell about 1e-3 thick.
  const TestForm f = TestForm::Make(SphereQuadric({0, 0, 0}, 1.0),
                                    {{SphereQuadric({0, 0, 0}, 0.999), -1e7}});
  MarchSettings coarse;
  coarse.steps = 64;
  int exactHits = 0, marchHits = 0, rays = 0;
  for (int i = 0; i < 200; ++i) {
    const double y = -0.95 + 1.9 * i / 199.0;
    const Vec3<double> o(-3, y, 0.01), d(1, 0, 0);
    ++rays;
    double t;
    if (Intersect(f.View(), TraceSettings{}, o, d, 0.0, Infinity<double>(), t)) {
      ++exactHits;
      const double expected = 3 - std::sqrt(1 - y * y - 1e-4);
      EXPECT_NEAR(t, expected, 1e-9);
    }
    marchHits += Intersect(f.View(), Marching(coarse), o, d, 0.0, Infinity<double>(), t);
  }
  EXPECT_EQ(exactHits, rays);
  EXPECT_LT(marchHits, rays);  // the trade marching makes, counted
}

TEST(IntersectExact, FindsATinyBumpOffTheSurface) {
  // A separate droplet of radius 0.01 floating above a sphere, between two march samples.
  const TestForm f = TestForm::Make(SphereQuadric({0, 0, 0}, 1.0),
                                    {{SphereQuadric({0.03, 1.5, 0}, 0.01), 1e6}});
  const Vec3<double> o(-3, 1.5, 0), d(1, 0, 0);
  double t;
  ASSERT_TRUE(Intersect(f.View(), TraceSettings{}, o, d, 0.0, Infinity<double>(), t));
  EXPECT_GT(t, 3.02);
  EXPECT_LT(t, 3.03);
  EXPECT_NEAR(FreeFormValue(f.View(), o + t * d), 0.0, 1e-9);
  MarchSettings coarse;
  coarse.steps = 32;  // samples at x = -1 + k/16 straddle the droplet
  EXPECT_FALSE(Intersect(f.View(), Marching(coarse), o, d, 0.0, Infinity<double>(), t));
}

TEST(IntersectMarch, AgreesWithExactWhereStepsResolveTheSurface) {
  const TestForm f = TestForm::Make(EllipsoidQuadric({0, 0, 0}, {1, 0.8, 0.6}),
                                    {{SphereQuadric({0.8, 0, 0}, 0.5), 3.0}});
  MarchSettings s;
  for (const RaySample& r : RandomRays(2000, 8)) {
    double te, tm;
    const bool he = Intersect(f.View(), TraceSettings{}, r.o, r.d, 0.0, Infinity<double>(), te);
    const bool hm = Intersect(f.View(), Marching(s), r.o, r.d, 0.0, Infinity<double>(), tm);
    if (he && hm) {
      EXPECT_NEAR(tm, te, 1e-6);
    }
    if (hm) {
      EXPECT_TRUE(he);  // marching finds only crossings that exist
    }
  }
}

}  // namespace
}  // namespace fm
