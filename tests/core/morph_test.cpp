#include "core/morph.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/bounds.h"
#include "core/intersect.h"
#include "core/shapes.h"

namespace fm {
namespace {

struct Form {
  Quadric<double> base;
  std::vector<Perturbation<double>> perturbations;
  int degree = 3;

  FreeFormView<double> View() const {
    return {base, perturbations.data(), int(perturbations.size()), degree,
            AutomaticBounds(base, perturbations).value(), 0};
  }
};

MorphView<double> Morph(const Form& a, const Form& b, double s) {
  const FreeFormView<double> va = a.View(), vb = b.View();
  return {va, vb, s, {glm::min(va.bounds.lo, vb.bounds.lo), glm::max(va.bounds.hi, vb.bounds.hi)}};
}

Vec3<double> RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(Vec3<double>(n(rng), n(rng), n(rng)));
}

TEST(Morph, EndsTraceExactlyAsTheObjectsAlone) {
  const Form a{EllipsoidQuadric({0, 0, 0}, {1, 0.8, 0.6}), {{SphereQuadric({0.8, 0, 0}, 0.5), 3.0}}};
  const Form b{SphereQuadric({0.2, 0.1, 0}, 0.7),
               {{SphereQuadric({0, 0.6, 0}, 0.4), 2.0}, {SphereQuadric({0, -0.5, 0.3}, 0.3), -2.0}}};
  std::mt19937 rng(4);
  TraceSettings exact, march;
  march.method = Method::March;
  int hits = 0;
  for (int n = 0; n < 500; ++n) {
    const Vec3<double> o = 4.0 * RandomUnit(rng), d = glm::normalize(0.3 * RandomUnit(rng) - o);
    for (const TraceSettings& ts : {exact, march}) {
      for (double s : {0.0, 1.0}) {
        const MorphView<double> m = Morph(a, b, s);
        const FreeFormView<double>& end = s == 0.0 ? m.from : m.to;
        double tm = -1, te = -1;
        const bool hm = Intersect(m, ts, o, d, 0.0, Infinity<double>(), tm);
        const bool he = Intersect(end, ts, o, d, 0.0, Infinity<double>(), te);
        ASSERT_EQ(hm, he);
        hits += hm;
        if (hm) {
          EXPECT_EQ(tm, te);  // bit for bit
          const Vec3<double> p = o + tm * d;
          EXPECT_EQ(OutwardNormal(m, p), OutwardNormal(end, p));
          EXPECT_EQ(MorphValue(m, p), FreeFormValue(end, p));
        }
      }
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(Morph, BlendOfTwoSpheresIsTheAnalyticSphere) {
  // (1 − s)(1 − |p − c1|²/r²) + s(1 − |p − c2|²/r²) = 1 − (|p − c_s|² + s(1 − s)|c1 − c2|²)/r²:
  // a sphere around c_s = (1 − s)c1 + s c2 of radius² r² − s(1 − s)|c1 − c2|².
  const Vec3<double> c1(-0.5, 0, 0), c2(0.6, 0.2, -0.1);
  const double r = 0.9;
  const Form a{SphereQuadric(c1, r), {}}, b{SphereQuadric(c2, r), {}};
  std::mt19937 rng(6);
  for (double s : {0.1, 0.37, 0.5, 0.9}) {
    const MorphView<double> m = Morph(a, b, s);
    const Vec3<double> cs = (1 - s) * c1 + s * c2;
    const double r2 = r * r - s * (1 - s) * glm::dot(c1 - c2, c1 - c2);
    int hits = 0;
    for (int n = 0; n < 1000; ++n) {
      const Vec3<double> o = 5.0 * RandomUnit(rng);
      const Vec3<double> d = glm::normalize(cs + 0.8 * RandomUnit(rng) - o);
      const Vec3<double> oc = o - cs;
      const double bq = glm::dot(oc, d), cq = glm::dot(oc, oc) - r2, disc = bq * bq - cq;
      double t;
      const bool hit = Intersect(m, TraceSettings{}, o, d, 0.0, Infinity<double>(), t);
      if (std::abs(disc) < 1e-9) continue;
      ASSERT_EQ(hit, disc > 0) << "s=" << s;
      if (!hit) continue;
      ++hits;
      const double expected = cq / (-bq + std::sqrt(disc));
      EXPECT_LE(std::abs(t - expected), 1e-9 * expected);
      const Vec3<double> n0 = glm::normalize(o + t * d - cs), n1 = OutwardNormal(m, o + t * d);
      EXPECT_NEAR(glm::dot(n0, n1), 1.0, 1e-9);
    }
    EXPECT_GT(hits, 300);
  }
}

TEST(Morph, ExactNeverMissesWhatDenseSamplingFinds) {
  const Form a{EllipsoidQuadric({0, 0, 0}, {1, 0.8, 0.6}),
               {{SphereQuadric({0.8, 0, 0}, 0.5), 3.0}, {SphereQuadric({-0.3, 0.35, 0.45}, 0.4), -4.0}}};
  std::vector<Perturbation<double>> ps;
  std::mt19937 rng(8);
  for (int i = 0; i < 6; ++i) ps.push_back({SphereQuadric(0.7 * RandomUnit(rng), 0.35), i % 2 ? -2.0 : 2.0});
  const Form b{SphereQuadric({0, 0, 0.2}, 0.8), ps, 4};  // another degree, base and count
  for (double s : {0.25, 0.5, 0.75}) {
    const MorphView<double> m = Morph(a, b, s);
    int hits = 0;
    for (int n = 0; n < 400; ++n) {
      const Vec3<double> o = 4.0 * RandomUnit(rng), d = glm::normalize(0.5 * RandomUnit(rng) - o);
      double t0 = 0, t1 = Infinity<double>();
      double t;
      const bool hit = Intersect(m, TraceSettings{}, o, d, 0.0, Infinity<double>(), t);
      hits += hit;
      if (!ClipRayToBox(m.bounds, o, d, t0, t1)) {
        EXPECT_FALSE(hit);
        continue;
      }
      double first = Infinity<double>(), peak = -Infinity<double>();
      const int samples = 20000;
      for (int i = 0; i <= samples; ++i) {
        const double ts = t0 + (t1 - t0) * i / samples;
        const double f = MorphValue(m, o + ts * d);
        peak = std::max(peak, f);
        if (f >= 0 && first == Infinity<double>()) first = ts;
      }
      if (std::abs(peak) < 1e-9) continue;
      if (first < Infinity<double>()) {
        ASSERT_TRUE(hit) << "s=" << s << " sampling finds the morph at t=" << first;
        EXPECT_LE(t, first + 1e-12);
        EXPECT_NEAR(MorphValue(m, o + t * d), 0.0, 1e-9);
      }
    }
    EXPECT_GT(hits, 50);
  }
}

TEST(Morph, MarchAgreesWithExactOnASmoothBlend) {
  const Form a{SphereQuadric({-0.4, 0, 0}, 0.8), {{SphereQuadric({-0.4, 0.7, 0}, 0.3), 2.0}}};
  const Form b{EllipsoidQuadric({0.4, 0, 0}, {0.9, 0.6, 0.6}), {}};
  const MorphView<double> m = Morph(a, b, 0.4);
  TraceSettings march;
  march.method = Method::March;
  march.march.steps = 1024;
  std::mt19937 rng(10);
  for (int n = 0; n < 500; ++n) {
    const Vec3<double> o = 4.0 * RandomUnit(rng), d = glm::normalize(0.6 * RandomUnit(rng) - o);
    double te, tm;
    const bool he = Intersect(m, TraceSettings{}, o, d, 0.0, Infinity<double>(), te);
    const bool hm = Intersect(m, march, o, d, 0.0, Infinity<double>(), tm);
    if (hm) {
      ASSERT_TRUE(he);
      EXPECT_NEAR(tm, te, 1e-6);
    }
  }
}

TEST(Morph, MaterialBlendsWithTheEndsExact) {
  const MaterialView<double> materials[2] = {{{1, 0, 0}, 0.1, 0.8, 0.4, 32},
                                             {{0, 0, 1}, 0.3, 0.6, 0.0, 8}};
  MorphView<double> m{};
  m.from.material = 0;
  m.to.material = 1;
  m.s = 0.25;
  const MaterialView<double> mid = MorphMaterial(m, materials);
  EXPECT_DOUBLE_EQ(mid.color.x, 0.75);
  EXPECT_DOUBLE_EQ(mid.color.z, 0.25);
  EXPECT_DOUBLE_EQ(mid.shininess, 26);
  m.s = 0;
  EXPECT_EQ(MorphMaterial(m, materials).shininess, 32);
  m.s = 1;
  EXPECT_EQ(MorphMaterial(m, materials).ambient, 0.3);
}

}  // namespace
}  // namespace fm
