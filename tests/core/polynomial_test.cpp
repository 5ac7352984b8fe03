#include "core/polynomial.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace fm {
namespace {

// ∏ (u − r_i) · lead, in the power basis.
Poly<double> FromRoots(const std::vector<double>& roots, double lead = 1.0) {
  Poly<double> p{};
  p.c[0] = lead;
  p.degree = 0;
  for (double r : roots) {
    for (int i = p.degree + 1; i >= 0; --i) p.c[i] = (i > 0 ? p.c[i - 1] : 0.0) - r * p.c[i];
    ++p.degree;
  }
  return p;
}

double BernsteinValue(const double* b, int n, double u) {
  double w[kMaxPolyDegree + 1];
  for (int i = 0; i <= n; ++i) w[i] = b[i];
  for (int r = 1; r <= n; ++r)
    for (int i = 0; i <= n - r; ++i) w[i] = (1 - u) * w[i] + u * w[i + 1];
  return w[0];
}

TEST(Polynomial, QuadraticPowerMatchesDirectEvaluation) {
  for (int k = 1; k <= kMaxDegree; ++k) {
    Poly<double> p = MakePoly(0.5, -1.0, 2.0);
    AddScaledQuadraticPower(p, 0.3, 0.7, -1.1, k, -2.5);
    ASSERT_EQ(p.degree, 2 * k);
    for (double u : {-1.0, 0.0, 0.25, 0.9, 1.3}) {
      const double q = 0.3 + 0.7 * u - 1.1 * u * u;
      const double expected = 0.5 - u + 2 * u * u - 2.5 * std::pow(q, k);
      EXPECT_NEAR(p(u), expected, 1e-13 * (1 + std::abs(expected))) << "k=" << k << " u=" << u;
    }
  }
}

TEST(Polynomial, BernsteinFormEvaluatesToTheSamePolynomial) {
  const Poly<double> p = FromRoots({0.1, 0.35, 0.6, 0.61, 2.0, -1.0}, 3.0);
  double b[kMaxPolyDegree + 1];
  PowerToBernstein(p, b);
  for (double u = 0; u <= 1.0; u += 0.125) EXPECT_NEAR(BernsteinValue(b, p.degree, u), p(u), 1e-14);
  // End coefficients are the end values.
  EXPECT_NEAR(b[0], p(0.0), 1e-15);
  EXPECT_NEAR(b[p.degree], p(1.0), 1e-14);
}

TEST(Polynomial, SplitHalvesReproduceThePolynomial) {
  const Poly<double> p = FromRoots({0.2, 0.45, 0.8});
  double b[kMaxPolyDegree + 1], l[kMaxPolyDegree + 1], r[kMaxPolyDegree + 1];
  PowerToBernstein(p, b);
  SplitBernstein(b, p.degree, l, r);
  for (double u = 0; u <= 1.0; u += 0.25) {
    EXPECT_NEAR(BernsteinValue(l, p.degree, u), p(0.5 * u), 1e-15);
    EXPECT_NEAR(BernsteinValue(r, p.degree, u), p(0.5 + 0.5 * u), 1e-15);
  }
}

TEST(RootIsolation, SeparatesClusteredRoots) {
  const std::vector<double> roots = {0.3, 0.3001, 0.3002, 0.7, 0.9};
  const Poly<double> p = FromRoots(roots);
  RootInterval<double> out[16];
  const int n = IsolateRoots(p, out, 16);
  ASSERT_EQ(n, 5);
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(out[i].isolated);
    EXPECT_LE(out[i].lo, roots[i]);
    EXPECT_GE(out[i].hi, roots[i]);
    if (i > 0) {
      EXPECT_LE(out[i - 1].hi, out[i].lo);
    }
  }
}

// Every interval must contain a true root; a root of multiplicity m may be reported as up to m
// intervals, since rounding can split it into a pair of roots as close as the precision allows.
void ExpectEachIntervalHoldsARoot(const RootInterval<double>* out, int n,
                                  const std::vector<double>& roots, double slack) {
  for (int i = 0; i < n; ++i) {
    bool holds = false;
    for (double r : roots) holds |= out[i].lo - slack <= r && r <= out[i].hi + slack;
    EXPECT_TRUE(holds) << "[" << out[i].lo << ", " << out[i].hi << "] holds no root";
    if (i > 0) {
      EXPECT_LE(out[i - 1].hi, out[i].lo);
    }
  }
}

TEST(RootIsolation, DoubleRootOnTheSubdivisionGrid) {
  const std::vector<double> roots = {0.5, 0.5, 0.8};  // 0.5 is a split point
  RootInterval<double> out[16];
  const int n = IsolateRoots(FromRoots(roots), out, 16);
  EXPECT_GE(n, 2);
  EXPECT_LE(n, 3);
  ExpectEachIntervalHoldsARoot(out, n, roots, 0.0);
  EXPECT_LE(out[n - 1].lo, 0.8);
  EXPECT_GE(out[n - 1].hi, 0.8);
}

TEST(RootIsolation, DoubleRootOffTheSubdivisionGrid) {
  // (u − 0.3)² is not exact in binary: rounding leaves a root pair, a touch, or none.
  const std::vector<double> roots = {0.3, 0.3, 0.8};
  RootInterval<double> out[16];
  const int n = IsolateRoots(FromRoots(roots), out, 16);
  ASSERT_GE(n, 1);
  ASSERT_LE(n, 3);
  ExpectEachIntervalHoldsARoot(out, n, roots, 1e-7);
  EXPECT_LE(out[n - 1].lo, 0.8);
  EXPECT_GE(out[n - 1].hi, 0.8);
}

TEST(RootIsolation, RootsAtTheEnds) {
  const Poly<double> p = FromRoots({0.0, 0.5, 1.0});
  RootInterval<double> out[16];
  const int n = IsolateRoots(p, out, 16);
  ASSERT_EQ(n, 3);
  EXPECT_EQ(out[0].lo, 0.0);
  EXPECT_EQ(out[0].hi, 0.0);
  EXPECT_LE(out[1].lo, 0.5);
  EXPECT_GE(out[1].hi, 0.5);
  EXPECT_EQ(out[2].lo, 1.0);
}

TEST(FirstNonNegative, FindsTheFirstRootToRoundingLevel) {
  const Poly<double> p = FromRoots({0.123456789, 0.5, 0.75, 0.95}, -1.0);  // p(0) < 0
  double u;
  ASSERT_TRUE(FirstNonNegative(p, u));
  EXPECT_NEAR(u, 0.123456789, 4e-16);
  EXPECT_GE(p(u), 0.0);
}

TEST(FirstNonNegative, NeverSkipsANarrowPositiveBump) {
  // (−(u − 0.6)² + 1e-14)·(u² + 1)²: degree 6, positive only on 0.6 ± 1e-7.
  Poly<double> bump = MakePoly(-0.36 + 1e-14, 1.2, -1.0);
  Poly<double> p{};
  p.degree = 0;
  AddScaledQuadraticPower(p, 1.0, 0.0, 1.0, 2, 1.0);  // (1 + u²)²
  Poly<double> product{};
  product.degree = p.degree + 2;
  for (int i = 0; i <= p.degree; ++i)
    for (int j = 0; j <= 2; ++j) product.c[i + j] += p.c[i] * bump.c[j];
  double u;
  ASSERT_TRUE(FirstNonNegative(product, u));
  EXPECT_NEAR(u, 0.6 - 1e-7, 1e-9);
  EXPECT_GE(product(u), 0.0);
}

TEST(FirstNonNegative, ReturnsZeroWhenAlreadyInside) {
  const Poly<double> p = FromRoots({0.5, 0.7}, 1.0);  // p(0) = 0.35 > 0
  double u;
  ASSERT_TRUE(FirstNonNegative(p, u));
  EXPECT_EQ(u, 0.0);
}

TEST(FirstNonNegative, ProvesAbsence) {
  Poly<double> p = MakePoly(-1.0, 0.0, 0.0);
  AddScaledQuadraticPower(p, 0.9, 0.0, -0.9, 3, 1.0);  // −1 + 0.729(1 − u²)³ < 0 on [0, 1]
  double u;
  EXPECT_FALSE(FirstNonNegative(p, u));
}

TEST(FirstNonNegative, FloatPathAgreesWithDouble) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> r(0.05, 0.3);
  for (int n = 0; n < 200; ++n) {
    // Roots 0.11 apart: well conditioned, so float keeps several digits.
    const double first = r(rng);
    std::vector<double> roots;
    for (int k = 0; k < 6; ++k) roots.push_back(first + 0.11 * k);
    const Poly<double> pd = FromRoots(roots, -1.0);
    Poly<float> pf;
    pf.degree = pd.degree;
    for (int i = 0; i <= pd.degree; ++i) pf.c[i] = float(pd.c[i]);
    double ud;
    float uf;
    ASSERT_TRUE(FirstNonNegative(pd, ud));
    ASSERT_TRUE(FirstNonNegative(pf, uf));
    EXPECT_NEAR(ud, first, 1e-12);
    EXPECT_NEAR(uf, first, 1e-4);
  }
}

}  // namespace
}  // namespace fm
