#include "core/blend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace fm {
namespace {

using LD = long double;

constexpr NodeOp kBinaryOps[] = {
    NodeOp::Union,           NodeOp::Intersection,       NodeOp::Subtraction,
    NodeOp::Morph,           NodeOp::RUnion,             NodeOp::RIntersection,
    NodeOp::R0mUnion,        NodeOp::R0mIntersection,    NodeOp::RicciUnion,
    NodeOp::RicciIntersection, NodeOp::PaskoUnion,       NodeOp::PaskoIntersection,
    NodeOp::SuperellipticUnion, NodeOp::SuperellipticIntersection, NodeOp::LimingUnion,
    NodeOp::LimingIntersection, NodeOp::SmoothUnion,     NodeOp::SmoothIntersection};

const char* Name(NodeOp op) {
  switch (op) {
    case NodeOp::Leaf: return "Leaf";
    case NodeOp::Negate: return "Negate";
    case NodeOp::Union: return "Union";
    case NodeOp::Intersection: return "Intersection";
    case NodeOp::Subtraction: return "Subtraction";
    case NodeOp::Morph: return "Morph";
    case NodeOp::RUnion: return "RUnion";
    case NodeOp::RIntersection: return "RIntersection";
    case NodeOp::R0mUnion: return "R0mUnion";
    case NodeOp::R0mIntersection: return "R0mIntersection";
    case NodeOp::RicciUnion: return "RicciUnion";
    case NodeOp::RicciIntersection: return "RicciIntersection";
    case NodeOp::PaskoUnion: return "PaskoUnion";
    case NodeOp::PaskoIntersection: return "PaskoIntersection";
    case NodeOp::SuperellipticUnion: return "SuperellipticUnion";
    case NodeOp::SuperellipticIntersection: return "SuperellipticIntersection";
    case NodeOp::LimingUnion: return "LimingUnion";
    case NodeOp::LimingIntersection: return "LimingIntersection";
    case NodeOp::SmoothUnion: return "SmoothUnion";
    case NodeOp::SmoothIntersection: return "SmoothIntersection";
  }
  return "?";
}

BlendOp<double> Op(NodeOp op, double p0 = 0, double p1 = 0, double p2 = 0) {
  return {op, {p0, p1, p2}};
}

Blended<double> Apply(const BlendOp<double>& op, double a, double b) {
  return ApplyBlend(op, a, b);
}
double Value(const BlendOp<double>& op, double a, double b) { return ApplyBlend(op, a, b).value; }

bool SameBits(double x, double y) {
  std::uint64_t bx, by;
  std::memcpy(&bx, &x, sizeof x);
  std::memcpy(&by, &y, sizeof y);
  return bx == by;
}

// The textbook formulas of MATH.md §5, written out directly in long double (no rescaling, no
// cancellation-free branches): a reference wherever they are stable, which the test points are.
LD TextbookR(LD a, LD b, LD alpha, int sign) {
  return (a + b + sign * std::sqrt(a * a + b * b - 2 * alpha * a * b)) / (1 + alpha);
}

LD TextbookRicci(LD a, LD b, LD p, int sign) {
  const LD ga = std::exp(-a), gb = std::exp(-b);  // inside g <= 1, the map the header documents
  const LD g = sign > 0 ? std::pow(std::pow(ga, -p) + std::pow(gb, -p), -1 / p)
                        : std::pow(std::pow(ga, p) + std::pow(gb, p), 1 / p);
  return -std::log(g);
}

LD Plus(LD x) { return x > 0 ? x : 0; }

LD TextbookLimingIntersection(LD a, LD b, LD ra, LD rb, LD u) {
  const LD A = a / ra, B = b / rb;
  const LD Ac = std::clamp(A, LD(0), LD(1)), Bc = std::clamp(B, LD(0), LD(1));
  return (1 - u) * Ac * Bc - u * (Ac + Bc - 1) * (Ac + Bc - 1) + std::min(A, LD(0)) +
         std::min(B, LD(0));
}

LD TextbookSmoothMax(LD a, LD b, LD k) {
  const LD h = Plus(k - std::fabs(a - b)) / k;
  return std::max(a, b) + h * h * h * k / 6;
}

LD Textbook(const BlendOp<double>& op, LD a, LD b) {
  const LD p0 = op.p[0], p1 = op.p[1], p2 = op.p[2];
  switch (op.op) {
    case NodeOp::Negate: return -a;
    case NodeOp::Union: return std::max(a, b);
    case NodeOp::Intersection: return std::min(a, b);
    case NodeOp::Subtraction: return std::min(a, -b);
    case NodeOp::Morph: return (1 - p0) * a + p0 * b;
    case NodeOp::RUnion: return TextbookR(a, b, p0, 1);
    case NodeOp::RIntersection: return TextbookR(a, b, p0, -1);
    case NodeOp::R0mUnion: return TextbookR(a, b, 0, 1) * std::pow(a * a + b * b, p0 / 2);
    case NodeOp::R0mIntersection: return TextbookR(a, b, 0, -1) * std::pow(a * a + b * b, p0 / 2);
    case NodeOp::RicciUnion: return TextbookRicci(a, b, p0, 1);
    case NodeOp::RicciIntersection: return TextbookRicci(a, b, p0, -1);
    case NodeOp::PaskoUnion:
      return TextbookR(a, b, 0, 1) + p0 / (1 + (a / p1) * (a / p1) + (b / p2) * (b / p2));
    case NodeOp::PaskoIntersection:
      return TextbookR(a, b, 0, -1) + p0 / (1 + (a / p1) * (a / p1) + (b / p2) * (b / p2));
    case NodeOp::SuperellipticUnion:
      return std::pow(Plus(1 + a / p0), p2) + std::pow(Plus(1 + b / p1), p2) - 1;
    case NodeOp::SuperellipticIntersection:
      return 1 - std::pow(Plus(1 - a / p0), p2) - std::pow(Plus(1 - b / p1), p2);
    case NodeOp::LimingUnion: return -TextbookLimingIntersection(-a, -b, p0, p1, p2);
    case NodeOp::LimingIntersection: return TextbookLimingIntersection(a, b, p0, p1, p2);
    case NodeOp::SmoothUnion: return TextbookSmoothMax(a, b, p0);
    case NodeOp::SmoothIntersection: return -TextbookSmoothMax(-a, -b, p0);
    case NodeOp::Leaf: break;
  }
  return a;
}

// Operators with parameters in their documented ranges, each family at a few settings.
std::vector<BlendOp<double>> SampleOps() {
  using N = NodeOp;
  return {Op(N::Union),
          Op(N::Intersection),
          Op(N::Subtraction),
          Op(N::Morph, 0.3),
          Op(N::RUnion, 0),
          Op(N::RUnion, 0.6),
          Op(N::RUnion, -0.7),
          Op(N::RIntersection, 0),
          Op(N::RIntersection, 0.4),
          Op(N::RIntersection, -0.5),
          Op(N::R0mUnion, 1),
          Op(N::R0mUnion, 2.5),
          Op(N::R0mIntersection, 2),
          Op(N::RicciUnion, 3),
          Op(N::RicciIntersection, 1.5),
          Op(N::PaskoUnion, 0.8, 1.2, 0.7),
          Op(N::PaskoIntersection, -0.5, 0.9, 1.4),
          Op(N::SuperellipticUnion, 1.1, 0.6, 2),
          Op(N::SuperellipticUnion, 0.8, 1.3, 3.5),
          Op(N::SuperellipticIntersection, 0.9, 1.2, 2.5),
          Op(N::LimingUnion, 1.3, 0.9, 0.25),
          Op(N::LimingIntersection, 1.3, 0.9, 0.4),
          Op(N::SmoothUnion, 0.8),
          Op(N::SmoothIntersection, 1.7)};
}

TEST(Blend, ValuesMatchTheTextbookFormulas) {
  const double grid[] = {-2.5, -0.7, -0.1, 0.3, 0.45, 1.1, 2.2};
  for (const BlendOp<double>& op : SampleOps()) {
    for (double a : grid) {
      for (double b : grid) {
        const LD ref = Textbook(op, a, b);
        EXPECT_NEAR(Value(op, a, b), double(ref), 1e-14 * (1 + std::fabs(double(ref))))
            << Name(op.op) << " p0=" << op.p[0] << " at (" << a << ", " << b << ")";
      }
    }
  }
}

TEST(Blend, ValuesAtHandDerivedPoints) {
  using N = NodeOp;
  EXPECT_EQ(Value(Op(N::Union), 2, 5), 5);
  EXPECT_EQ(Value(Op(N::Intersection), 2, 5), 2);
  EXPECT_EQ(Value(Op(N::Subtraction), 2, 5), -5);
  EXPECT_EQ(Value(Op(N::Negate), 2, 5), -2);
  EXPECT_EQ(Value(Op(N::Morph, 0.25), 2, 4), 2.5);
  // R0 at (3, 4): hypot is 5.
  EXPECT_DOUBLE_EQ(Value(Op(N::RUnion, 0), 3, 4), 12);
  EXPECT_DOUBLE_EQ(Value(Op(N::RIntersection, 0), 3, 4), 2);
  EXPECT_DOUBLE_EQ(Value(Op(N::RUnion, 0), -3, -4), -2);
  // α = 1/2 at (1, 1): S = sqrt(1 + 1 − 1) = 1, (1 + 1 + 1)/1.5 = 2.
  EXPECT_DOUBLE_EQ(Value(Op(N::RUnion, 0.5), 1, 1), 2);
  EXPECT_DOUBLE_EQ(Value(Op(N::RUnion, 1), 2, 5), 5);  // α = 1 is the max
  EXPECT_DOUBLE_EQ(Value(Op(N::R0mUnion, 2), 3, 4), 12 * 25);
  EXPECT_DOUBLE_EQ(Value(Op(N::RicciUnion, 1), 0, 0), std::log(2.0));
  EXPECT_DOUBLE_EQ(Value(Op(N::RicciIntersection, 1), 0, 0), -std::log(2.0));
  EXPECT_DOUBLE_EQ(Value(Op(N::PaskoUnion, 0.5, 1, 1), 0, 0), 0.5);
  EXPECT_DOUBLE_EQ(Value(Op(N::PaskoUnion, 1, 1, 2), 3, 4), 12 + 1.0 / 14);
  EXPECT_DOUBLE_EQ(Value(Op(N::SuperellipticUnion, 1, 1, 2), 0, 0), 1);
  EXPECT_DOUBLE_EQ(Value(Op(N::SuperellipticUnion, 1, 1, 2), -0.5, -0.5), -0.5);
  EXPECT_DOUBLE_EQ(Value(Op(N::SuperellipticIntersection, 1, 1, 2), 0.5, 0.5), 0.5);
  // Liming at A = B = 1/2, u = 1/4: 0.75 · 0.25 − 0.25 · 0² = 0.1875.
  EXPECT_DOUBLE_EQ(Value(Op(N::LimingIntersection, 1, 1, 0.25), 0.5, 0.5), 0.1875);
  EXPECT_DOUBLE_EQ(Value(Op(N::LimingUnion, 1, 1, 0.25), -0.5, -0.5), -0.1875);
  // Beyond the box the clamped G: at (3, 2), G(1, 1) = 0.75 − 0.25 = 0.5; below it, min(A, 0)
  // is added: at (−0.5, 0.5), G(0, 0.5) − 0.5 = −0.25 · 0.25 − 0.5.
  EXPECT_DOUBLE_EQ(Value(Op(N::LimingIntersection, 1, 1, 0.25), 3, 2), 0.5);
  EXPECT_DOUBLE_EQ(Value(Op(N::LimingIntersection, 1, 1, 0.25), -0.5, 0.5), -0.5625);
  // Smooth max at k = 1/2, (0.2, 0): h = 0.6, 0.2 + 0.216 · 0.5/6 = 0.218.
  EXPECT_DOUBLE_EQ(Value(Op(N::SmoothUnion, 0.5), 0.2, 0), 0.218);
  EXPECT_DOUBLE_EQ(Value(Op(N::SmoothUnion, 1), 0, 0), 1.0 / 6);
  EXPECT_DOUBLE_EQ(Value(Op(N::SmoothIntersection, 1), 0, 0), -1.0 / 6);
}

TEST(Blend, HardOperatorsTakeTheFirstOperandsPartialsAtTies) {
  const Blended<double> u = Apply(Op(NodeOp::Union), 1.5, 1.5);
  EXPECT_EQ(u.da, 1);
  EXPECT_EQ(u.db, 0);
  const Blended<double> i = Apply(Op(NodeOp::Intersection), 1.5, 1.5);
  EXPECT_EQ(i.da, 1);
  EXPECT_EQ(i.db, 0);
  const Blended<double> s = Apply(Op(NodeOp::Subtraction), 1.5, -1.5);
  EXPECT_EQ(s.da, 1);
  EXPECT_EQ(s.db, 0);
  const Blended<double> s2 = Apply(Op(NodeOp::Subtraction), 1.5, 1);
  EXPECT_EQ(s2.value, -1);
  EXPECT_EQ(s2.da, 0);
  EXPECT_EQ(s2.db, -1);
  const Blended<double> n = Apply(Op(NodeOp::Negate), 1.5, 7);
  EXPECT_EQ(n.da, -1);
  EXPECT_EQ(n.db, 0);
}

TEST(Blend, MorphReproducesItsEndsBitForBit) {
  const double inf = std::numeric_limits<double>::infinity();
  const BlendOp<double> atA = Op(NodeOp::Morph, 0), atB = Op(NodeOp::Morph, 1);
  EXPECT_TRUE(SameBits(Value(atA, 0.1, 0.7), 0.1));
  EXPECT_TRUE(SameBits(Value(atA, -0.0, 5), -0.0));
  EXPECT_TRUE(SameBits(Value(atA, 0.3, inf), 0.3));  // 0 · inf would be NaN
  EXPECT_TRUE(SameBits(Value(atB, 0.1, 0.7), 0.7));
  EXPECT_TRUE(SameBits(Value(atB, -inf, 0.7), 0.7));
  EXPECT_TRUE(SameBits(Value(atB, 3, -0.0), -0.0));
  const Blended<double> mid = Apply(Op(NodeOp::Morph, 0.25), 1, 5);
  EXPECT_EQ(mid.value, 2);
  EXPECT_EQ(mid.da, 0.75);
  EXPECT_EQ(mid.db, 0.25);
}

// Away from the kinks of max/min, the box edges, the clamps and the R-functions' origin.
bool NearKink(const BlendOp<double>& op, double a, double b) {
  const double m = 1e-3;
  const double* p = op.p;
  auto near = [m](double x, double y) { return std::fabs(x - y) < m; };
  switch (op.op) {
    case NodeOp::Union:
    case NodeOp::Intersection: return near(a, b);
    case NodeOp::Subtraction: return near(a, -b);
    case NodeOp::RUnion:
    case NodeOp::RIntersection: return std::hypot(a, b) < 0.05 || (p[0] == 1 && near(a, b));
    case NodeOp::R0mUnion:
    case NodeOp::R0mIntersection:
    case NodeOp::PaskoUnion:
    case NodeOp::PaskoIntersection: return std::hypot(a, b) < 0.05;
    case NodeOp::SuperellipticUnion: return near(a, -p[0]) || near(b, -p[1]);
    case NodeOp::SuperellipticIntersection: return near(a, p[0]) || near(b, p[1]);
    case NodeOp::LimingUnion:
    case NodeOp::LimingIntersection: {
      const double s = op.op == NodeOp::LimingUnion ? -1 : 1;
      return near(a, 0) || near(b, 0) || near(a, s * p[0]) || near(b, s * p[1]) || near(a, b);
    }
    case NodeOp::SmoothUnion:
    case NodeOp::SmoothIntersection: return near(std::fabs(a - b), p[0]);
    default: return false;
  }
}

BlendOp<double> RandomOp(NodeOp kind, std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  auto logUniform = [&](double lo, double hi) { return std::pow(10.0, lo + (hi - lo) * u01(rng)); };
  auto pick = [&](std::initializer_list<double> xs) {
    return *(xs.begin() + std::uniform_int_distribution<int>(0, int(xs.size()) - 1)(rng));
  };
  switch (kind) {
    case NodeOp::Morph: {
      const double r = u01(rng);
      return Op(kind, r < 0.2 ? 0.0 : r < 0.4 ? 1.0 : u01(rng));
    }
    case NodeOp::RUnion:
    case NodeOp::RIntersection: {
      const double r = u01(rng);
      return Op(kind, r < 0.25 ? 0.0 : r < 0.4 ? 1.0 : -0.95 + 1.95 * u01(rng));
    }
    case NodeOp::R0mUnion:
    case NodeOp::R0mIntersection: return Op(kind, pick({0.0, 0.5, 1.0, 2.0, 3.7}));
    case NodeOp::RicciUnion:
    case NodeOp::RicciIntersection:
      return Op(kind, u01(rng) < 0.4 ? pick({1e-3, 0.3, 4.0, 400.0}) : logUniform(-3, 2.6));
    case NodeOp::PaskoUnion:
    case NodeOp::PaskoIntersection: {
      const double a1 = logUniform(-0.7, 0.5), a2 = logUniform(-0.7, 0.5);
      return Op(kind, (-3 + 6 * u01(rng)) * std::min(a1, a2), a1, a2);
    }
    case NodeOp::SuperellipticUnion:
    case NodeOp::SuperellipticIntersection:
      return Op(kind, logUniform(-0.7, 0.5), logUniform(-0.7, 0.5), pick({1.0, 2.0, 3.5, 8.0}));
    case NodeOp::LimingUnion:
    case NodeOp::LimingIntersection:
      return Op(kind, logUniform(-0.7, 0.5), logUniform(-0.7, 0.5), 0.01 + 0.49 * u01(rng));
    case NodeOp::SmoothUnion:
    case NodeOp::SmoothIntersection: return Op(kind, logUniform(-2, 0.5));
    default: return Op(kind);
  }
}

TEST(Blend, PartialsMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (NodeOp kind : kBinaryOps) {
    int checked = 0;
    for (int n = 0; n < 4000; ++n) {
      BlendOp<double> op = RandomOp(kind, rng);
      // Steep Ricci corners need a finer step than the one used here; p <= 20 keeps the
      // difference quotient's truncation error below the tolerance.
      if (kind == NodeOp::RicciUnion || kind == NodeOp::RicciIntersection)
        op.p[0] = std::min(op.p[0], 20.0);
      const double a = u(rng), b = u(rng);
      if (NearKink(op, a, b)) continue;
      const double h = 1e-6;
      const Blended<double> g = ApplyBlend(op, a, b);
      const double fa = (Value(op, a + h, b) - Value(op, a - h, b)) / (2 * h);
      const double fb = (Value(op, a, b + h) - Value(op, a, b - h)) / (2 * h);
      // Truncation is far below 1e-6 here; rounding of the values adds eps·|h|/step.
      const double tol = 4 * std::numeric_limits<double>::epsilon() * std::fabs(g.value) / h;
      ASSERT_NEAR(g.da, fa, 1e-6 * (1 + std::fabs(fa)) + tol)
          << Name(kind) << " p=" << op.p[0] << "," << op.p[1] << "," << op.p[2] << " at (" << a
          << ", " << b << ")";
      ASSERT_NEAR(g.db, fb, 1e-6 * (1 + std::fabs(fb)) + tol)
          << Name(kind) << " p=" << op.p[0] << "," << op.p[1] << "," << op.p[2] << " at (" << a
          << ", " << b << ")";
      ++checked;
    }
    EXPECT_GT(checked, 3000) << Name(kind);
  }
}

TEST(Blend, RicciStaysFiniteForSharpAndSoftExponents) {
  const BlendOp<double> soft = Op(NodeOp::RicciUnion, 1e-3), sharp = Op(NodeOp::RicciUnion, 400);
  const BlendOp<double> softI = Op(NodeOp::RicciIntersection, 1e-3);
  const BlendOp<double> sharpI = Op(NodeOp::RicciIntersection, 400);
  // a = b: (1/p) ln 2 above the max; 693.147… for p = 1e-3.
  EXPECT_NEAR(Value(soft, 0, 0), 693.14718055994530942, 1e-12);
  EXPECT_NEAR(Value(softI, 0, 0), -693.14718055994530942, 1e-12);
  EXPECT_NEAR(Value(sharp, 0, 0), 0.69314718055994530942 / 400, 1e-18);
  // (1/p) ln(e^{pa} + e^{pb}) in long double: e^{1200} is within its range though not double's.
  const auto logSumExp = [](LD a, LD b, LD p) {
    return std::log(std::exp(p * a) + std::exp(p * b)) / p;
  };
  EXPECT_NEAR(Value(soft, 1, -1), double(logSumExp(1, -1, 1e-3L)), 1e-12);
  EXPECT_NEAR(Value(sharp, 3, 2.99), double(logSumExp(3, 2.99L, 400)), 4e-16);
  EXPECT_NEAR(Value(sharpI, -3, -2.99), double(-logSumExp(3, 2.99L, 400)), 4e-16);
  EXPECT_NEAR(Value(sharpI, 0.01, 0), double(-logSumExp(-0.01L, 0, 400)), 1e-17);
  // The textbook form in double overflows where ours does not.
  EXPECT_FALSE(std::isfinite(std::pow(std::exp(-3.0), -400.0)));
  EXPECT_EQ(Value(sharp, 1, 0), 1);  // e^{-400}/400 is far below half an ulp of 1
  for (const BlendOp<double>& op : {soft, sharp, softI, sharpI}) {
    for (double a : {-5.0, 0.0, 1e-9, 2.0, 60.0}) {
      for (double b : {-7.0, 0.0, 3e-9, 2.0}) {
        const Blended<double> g = ApplyBlend(op, a, b);
        ASSERT_TRUE(std::isfinite(g.value) && std::isfinite(g.da) && std::isfinite(g.db));
        EXPECT_NEAR(g.da + g.db, 1, 1e-15);  // softmax weights
      }
    }
  }
  const Blended<float> f = ApplyBlend(Op(NodeOp::RicciUnion, 400).Cast<float>(), 3.0f, 2.99f);
  EXPECT_NEAR(f.value, float(logSumExp(3, 2.99f, 400)), 1e-6f);
  EXPECT_TRUE(std::isfinite(f.da) && std::isfinite(f.db));
}

TEST(Blend, RFunctionsDoNotCancelBetweenVeryDifferentOperands) {
  // R0∩(a, b) = a + b − sqrt(a² + b²) = b − b²/(2a) + O(b⁴/a³): 1e-3 (1 − 5e-12).
  const double r0 = Value(Op(NodeOp::RIntersection, 0), 1e8, 1e-3);
  EXPECT_NEAR(r0, 1e-3 * (1 - 5e-12), 2e-3 * std::numeric_limits<double>::epsilon());
  const double r0u = Value(Op(NodeOp::RUnion, 0), -1e8, -1e-3);
  EXPECT_NEAR(r0u, -1e-3 * (1 - 5e-12), 2e-3 * std::numeric_limits<double>::epsilon());
  // α = 1/2: S = a − b/2 + 3b²/(8a) + …, so (a + b − S)/1.5 = b (1 − b/(4a)) + …
  const double r5 = Value(Op(NodeOp::RIntersection, 0.5), 1e8, 1e-3);
  EXPECT_NEAR(r5, 1e-3 * (1 - 2.5e-12), 4e-3 * std::numeric_limits<double>::epsilon());
  // In float the textbook form gives exactly 0 (1e8 + 1e-3 rounds to 1e8, as does the hypot).
  const float f = ApplyBlend(Op(NodeOp::RIntersection, 0).Cast<float>(), 1e8f, 1e-3f).value;
  EXPECT_EQ(1e8f + 1e-3f - std::hypot(1e8f, 1e-3f), 0.0f);
  EXPECT_NEAR(f, 1e-3f, 2e-3f * std::numeric_limits<float>::epsilon());
  const float f5 = ApplyBlend(Op(NodeOp::RIntersection, 0.5).Cast<float>(), 1e8f, 1e-3f).value;
  EXPECT_NEAR(f5, 1e-3f, 4e-3f * std::numeric_limits<float>::epsilon());
}

TEST(Blend, RGradientAtTheOriginIsTheDocumentedChoice) {
  for (double alpha : {0.0, 0.5, -0.5, 0.9, 1.0}) {
    for (NodeOp kind : {NodeOp::RUnion, NodeOp::RIntersection}) {
      for (double z : {0.0, -0.0}) {
        const Blended<double> g = Apply(Op(kind, alpha), z, 0.0);
        EXPECT_EQ(g.value, 0);
        EXPECT_DOUBLE_EQ(g.da, 1 / (1 + alpha)) << Name(kind) << " α=" << alpha;
        EXPECT_DOUBLE_EQ(g.db, 1 / (1 + alpha)) << Name(kind) << " α=" << alpha;
      }
      // Next to the origin the partials stay within their bounds [0, 2/(1 + α)].
      for (double a : {1e-300, -1e-300, 5e-324}) {
        for (double b : {1e-300, -3e-300, 0.0}) {
          const Blended<double> g = Apply(Op(kind, alpha), a, b);
          ASSERT_TRUE(std::isfinite(g.value) && std::isfinite(g.da) && std::isfinite(g.db));
          EXPECT_GE(g.da, 0);
          EXPECT_LE(g.da, 2 / (1 + alpha) * (1 + 1e-15));
        }
      }
    }
  }
  // α = 1 is the max, whose kink is the whole diagonal: the same choice, 1/2 each.
  const Blended<double> kink = Apply(Op(NodeOp::RUnion, 1), 3.0, 3.0);
  EXPECT_EQ(kink.value, 3);
  EXPECT_EQ(kink.da, 0.5);
  EXPECT_EQ(kink.db, 0.5);
  // R0^m with m > 0 is C^m at the origin: value and gradient 0; m = 0 is R0 itself.
  const Blended<double> m2 = Apply(Op(NodeOp::R0mUnion, 2), 0.0, 0.0);
  EXPECT_EQ(m2.value, 0);
  EXPECT_EQ(m2.da, 0);
  EXPECT_EQ(m2.db, 0);
  const Blended<double> m0 = Apply(Op(NodeOp::R0mIntersection, 0), 0.0, 0.0);
  EXPECT_EQ(m0.da, 1);
  EXPECT_EQ(m0.db, 1);
  const Blended<double> pasko = Apply(Op(NodeOp::PaskoUnion, 0.5, 1, 1), 0.0, 0.0);
  EXPECT_EQ(pasko.value, 0.5);
  EXPECT_EQ(pasko.da, 1);  // R0's choice; the bump is flat at its top
  EXPECT_EQ(pasko.db, 1);
}

TEST(Blend, SuperellipticIsFlatWhereBothClampsAreActive) {
  for (double w : {1.0, 2.0, 4.0}) {
    const double r = 0.7;
    const Blended<double> g = Apply(Op(NodeOp::SuperellipticUnion, r, r, w), -3 * r, -3 * r);
    EXPECT_EQ(g.value, -1);
    EXPECT_EQ(g.da, 0);  // exactly: callers detect |grad| = 0
    EXPECT_EQ(g.db, 0);
    const Blended<double> i =
        Apply(Op(NodeOp::SuperellipticIntersection, r, r, w), 3 * r, 3 * r);
    EXPECT_EQ(i.value, 1);
    EXPECT_EQ(i.da, 0);
    EXPECT_EQ(i.db, 0);
    // One clamp active: the other term alone, with its own slope.
    const Blended<double> one = Apply(Op(NodeOp::SuperellipticUnion, r, r, w), -3 * r, 0);
    EXPECT_DOUBLE_EQ(one.value, 0);
    EXPECT_EQ(one.da, 0);
    EXPECT_DOUBLE_EQ(one.db, w / r);
  }
  // Without the clamp, (1 − 3)² + (1 − 3)² − 1 = 7 > 0: a spurious sheet of solid far from both
  // inputs. The clamped blend is −1 there.
  const double a = -3, b = -3, r = 1, w = 2;
  EXPECT_EQ(std::pow(1 + a / r, w) + std::pow(1 + b / r, w) - 1, 7);
  EXPECT_LT(Value(Op(NodeOp::SuperellipticUnion, r, r, w), a, b), 0);
}

TEST(Blend, HugeInputsStayFinite) {
  const double xs[] = {1e150, -1e150, 1e200, -1e200, 1e300, -1e300, 1, -1e-300};
  std::vector<BlendOp<double>> ops;
  for (double alpha : {0.0, 0.5, -0.5, 1.0}) {
    ops.push_back(Op(NodeOp::RUnion, alpha));
    ops.push_back(Op(NodeOp::RIntersection, alpha));
  }
  for (double p : {400.0, 1e-3}) {
    ops.push_back(Op(NodeOp::RicciUnion, p));
    ops.push_back(Op(NodeOp::RicciIntersection, p));
  }
  ops.push_back(Op(NodeOp::SmoothUnion, 1));
  ops.push_back(Op(NodeOp::SmoothIntersection, 1));
  for (const BlendOp<double>& op : ops) {
    for (double a : xs) {
      for (double b : xs) {
        const Blended<double> g = ApplyBlend(op, a, b);
        ASSERT_TRUE(std::isfinite(g.value) && std::isfinite(g.da) && std::isfinite(g.db))
            << Name(op.op) << " p0=" << op.p[0] << " at (" << a << ", " << b << ")";
      }
    }
  }
  const double eps = std::numeric_limits<double>::epsilon();
  const double sqrt2 = std::sqrt(2.0);
  EXPECT_NEAR(Value(Op(NodeOp::RUnion, 0), 1e300, 1e300), (2 + sqrt2) * 1e300, 4 * eps * 1e300);
  EXPECT_NEAR(Value(Op(NodeOp::RIntersection, 0), 1e300, 1e300), (2 - sqrt2) * 1e300,
              4 * eps * 1e300);
  EXPECT_NEAR(Value(Op(NodeOp::RUnion, 0), 1e300, -1e300), sqrt2 * 1e300, 4 * eps * 1e300);
  EXPECT_NEAR(Value(Op(NodeOp::RUnion, 0.5), 1e200, 1e200), 2e200, 4 * eps * 2e200);
  // α = −1/2 at (−1e200, 1e200): S² = 2e400 − 1e400, so (0 + 1e200)/(1/2).
  EXPECT_NEAR(Value(Op(NodeOp::RUnion, -0.5), -1e200, 1e200), 2e200, 8 * eps * 2e200);
  EXPECT_EQ(Value(Op(NodeOp::RicciUnion, 1e-3), 1e300, 1e300), 1e300);
  EXPECT_EQ(Value(Op(NodeOp::SmoothUnion, 1), 1e300, -1e300), 1e300);
  // In float the squares overflow from 2e19 on; the rescaled sums do not.
  const float f = ApplyBlend(Op(NodeOp::RUnion, 0.5).Cast<float>(), 1e37f, 1e37f).value;
  EXPECT_NEAR(f, 2e37f, 1e31f);
  const float g = ApplyBlend(Op(NodeOp::RIntersection, 0).Cast<float>(), 1e30f, 1e20f).value;
  EXPECT_NEAR(g, 1e20f, 1e14f);
}

TEST(Blend, LimingIsContinuousAcrossTheBoxEdges) {
  // Just inside and just outside each edge of the box the values agree to the step: a value that
  // jumped there (min(a, b) outside the box) would tend to 0 along the faces a = 0 and b = 0 while
  // G does not, a limit that interval bounds cannot tell from a surface.
  auto largestJump = [](double ra, double rb, double u) {
    const BlendOp<double> op = Op(NodeOp::LimingIntersection, ra, rb, u);
    const double d = 1e-9;
    double jump = 0;
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const double pairs[4][4] = {
          {0, t * rb, -d * ra, t * rb},                // edge a = 0, outside a < 0
          {ra, t * rb, ra * (1 + d), t * rb},          // edge a = r_a
          {t * ra, 0, t * ra, -d * rb},                // edge b = 0
          {t * ra, rb, t * ra, rb * (1 + d)}};         // edge b = r_b
      for (const auto& q : pairs)
        jump = std::max(jump, std::abs(Value(op, q[0], q[1]) - Value(op, q[2], q[3])));
    }
    return jump;
  };
  for (double u : {0.05, 0.25, 0.4, 0.5}) {
    EXPECT_LE(largestJump(1, 1, u), 1e-8) << "u=" << u;
    EXPECT_LE(largestJump(0.4, 2.5, u), 1e-8) << "u=" << u;
  }
  // The zero set meets the faces at the box corners (r_a, 0) and (0, r_b), and is the face b = 0
  // beyond a = r_a.
  const BlendOp<double> op = Op(NodeOp::LimingIntersection, 1.5, 0.5, 0.3);
  EXPECT_EQ(Value(op, 1.5, 0), 0);
  EXPECT_EQ(Value(op, 0, 0.5), 0);
  EXPECT_EQ(Value(op, 4.0, 0), 0);
  EXPECT_GT(Value(op, 4.0, 1e-6), 0);
  EXPECT_LT(Value(op, 4.0, -1e-6), 0);
  EXPECT_EQ(Value(Op(NodeOp::LimingUnion, 1.5, 0.5, 0.3), -1.5, 0), 0);
}

TEST(Blend, SmoothMaxIsExactlyTheMaxOutsideItsBand) {
  const BlendOp<double> op = Op(NodeOp::SmoothUnion, 0.5);
  const BlendOp<double> opI = Op(NodeOp::SmoothIntersection, 0.5);
  const Blended<double> g = Apply(op, 1, 0.5);  // |a − b| = k: h = 0
  EXPECT_TRUE(SameBits(g.value, 1));
  EXPECT_EQ(g.da, 1);
  EXPECT_EQ(g.db, 0);
  EXPECT_TRUE(SameBits(Value(op, -0.0, -3), -0.0));  // max + 0 would give +0
  EXPECT_TRUE(SameBits(Value(opI, 0.0, 3), 0.0));
  const Blended<double> tie = Apply(op, 2, 2);
  EXPECT_DOUBLE_EQ(tie.value, 2 + 0.5 / 6);
  EXPECT_EQ(tie.da, 0.5);
  EXPECT_EQ(tie.db, 0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int n = 0; n < 10000; ++n) {
    const double a = u(rng), b = u(rng);
    if (std::fabs(a - b) < 0.5) continue;
    ASSERT_TRUE(SameBits(Value(op, a, b), std::max(a, b)));
    ASSERT_TRUE(SameBits(Value(opI, a, b), std::min(a, b)));
  }
}

// A random interval, mixed scales, with four points in it (its finite ends among them).
template <class T> struct SampledInterval {
  Interval<T> iv;
  T xs[4];
};

template <class T> SampledInterval<T> RandomInterval(std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  const int kind = std::uniform_int_distribution<int>(0, 19)(rng);
  const double scale = std::pow(10.0, kind < 10 ? -1 + 2 * u01(rng) : -6 + 12 * u01(rng));
  double lo, hi;
  if (kind % 5 == 0) {  // a degenerate point
    lo = hi = (kind == 0 ? 0.0 : (-1.5 + 3 * u01(rng)) * scale);
  } else if (kind % 5 == 1) {  // straddles 0
    lo = -u01(rng) * scale;
    hi = u01(rng) * scale;
  } else {
    const double width = scale * std::pow(10.0, -4 + 4.5 * u01(rng));
    lo = (-1.5 + 3 * u01(rng)) * scale;
    hi = lo + width;
  }
  SampledInterval<T> s;
  s.iv = {T(lo), T(hi), false};
  if (s.iv.hi < s.iv.lo) s.iv.hi = s.iv.lo;
  for (int i = 0; i < 4; ++i) {
    const T x = i == 0 ? s.iv.lo : i == 1 ? s.iv.hi : T(lo + (hi - lo) * u01(rng));
    s.xs[i] = std::clamp(x, s.iv.lo, s.iv.hi);
  }
  // Now and then an unbounded end, the samples staying in the bounded part.
  const double r = u01(rng);
  if (r < 0.03) s.iv.lo = -std::numeric_limits<T>::infinity();
  if (r > 0.97) s.iv.hi = std::numeric_limits<T>::infinity();
  return s;
}

template <class T> void CheckRangesContainSamples(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<NodeOp> kinds(std::begin(kBinaryOps), std::end(kBinaryOps));
  kinds.push_back(NodeOp::Negate);
  for (NodeOp kind : kinds) {
    int failures = 0, checked = 0;
    for (int n = 0; n < 10000; ++n) {
      const BlendOp<double> opD = RandomOp(kind, rng);
      const BlendOp<T> op = opD.Cast<T>();
      const BlendOp<LD> opExact = op.template Cast<LD>();
      const SampledInterval<T> a = RandomInterval<T>(rng), b = RandomInterval<T>(rng);
      const Interval<T> range = BlendRange(op, a.iv, b.iv);
      ASSERT_FALSE(std::isnan(range.lo) || std::isnan(range.hi)) << Name(kind);
      ASSERT_LE(range.lo, range.hi) << Name(kind);
      for (T x : a.xs) {
        for (T y : b.xs) {
          // The value as computed in T, and (nearly) the exact one, evaluated in long double.
          const T v = ApplyBlend(op, x, y).value;
          const LD exact = ApplyBlend(opExact, LD(x), LD(y)).value;
          ++checked;
          if (range.Contains(v) && range.lo <= exact && exact <= range.hi) continue;
          if (++failures <= 3) {
            ADD_FAILURE() << Name(kind) << " p={" << opD.p[0] << ", " << opD.p[1] << ", "
                          << opD.p[2] << "} a=[" << a.iv.lo << ", " << a.iv.hi << "] b=["
                          << b.iv.lo << ", " << b.iv.hi << "] at (" << x << ", " << y
                          << "): " << v << " (exact " << double(exact) << ") outside ["
                          << range.lo << ", " << range.hi << "]";
          }
        }
      }
    }
    EXPECT_EQ(failures, 0) << Name(kind);
    EXPECT_EQ(checked, 10000 * 16) << Name(kind);
  }
}

TEST(Blend, RangesContainEverySampledValueInDouble) { CheckRangesContainSamples<double>(101); }

TEST(Blend, RangesContainEverySampledValueInFloat) { CheckRangesContainSamples<float>(202); }

TEST(Blend, RangesPropagateMaybeNaNAndSurviveUnboundedInputs) {
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(5);
  for (NodeOp kind : kBinaryOps) {
    BlendOp<double> op = RandomOp(kind, rng);
    if (kind == NodeOp::Morph) op.p[0] = 0.5;  // at s = 0 or 1 the other side is not looked at
    const Interval<double> nan{-1, 1, true}, plain{0.5, 2, false};
    EXPECT_TRUE(BlendRange(op, nan, plain).maybeNaN) << Name(kind);
    EXPECT_TRUE(BlendRange(op, plain, nan).maybeNaN) << Name(kind);
    EXPECT_FALSE(BlendRange(op, plain, plain).maybeNaN) << Name(kind);
    if (kind == NodeOp::Morph) {
      EXPECT_TRUE(BlendRange(Op(kind, 0), nan, plain).maybeNaN);
      EXPECT_FALSE(BlendRange(Op(kind, 0), plain, nan).maybeNaN);  // exactly a, whatever b is
    }
    for (const Interval<double>& x :
         {Interval<double>{-inf, 2}, Interval<double>{1, inf}, Interval<double>{-inf, inf}}) {
      for (const Interval<double>& y : {Interval<double>{-inf, -1}, Interval<double>{-3, inf}}) {
        const Interval<double> r = BlendRange(op, x, y);
        ASSERT_FALSE(std::isnan(r.lo) || std::isnan(r.hi)) << Name(kind);
        ASSERT_LE(r.lo, r.hi) << Name(kind);
        const double xs = std::isfinite(x.lo) ? x.lo : std::isfinite(x.hi) ? x.hi : 0.0;
        const double ys = std::isfinite(y.lo) ? y.lo : y.hi;
        EXPECT_TRUE(r.Contains(Value(op, xs, ys))) << Name(kind);
      }
    }
  }
}

TEST(Blend, DecidedAtHandPickedRanges) {
  using N = NodeOp;
  const Interval<double> low{0, 1}, high{2, 3};
  EXPECT_EQ(BlendDecided(Op(N::Union), high, low), Side::First);
  EXPECT_EQ(BlendDecided(Op(N::Union), low, high), Side::Second);
  EXPECT_EQ(BlendDecided(Op(N::Union), low, Interval<double>{0.5, 4}), Side::Both);
  EXPECT_EQ(BlendDecided(Op(N::Intersection), low, high), Side::First);
  EXPECT_EQ(BlendDecided(Op(N::Intersection), high, low), Side::Second);
  EXPECT_EQ(BlendDecided(Op(N::Subtraction), Interval<double>{-5, -4}, Interval<double>{1, 2}),
            Side::First);  // −b in [−2, −1] lies above a
  EXPECT_EQ(BlendDecided(Op(N::Subtraction), low, Interval<double>{3, 4}), Side::NegatedSecond);
  EXPECT_EQ(BlendDecided(Op(N::Morph, 0), low, high), Side::First);
  EXPECT_EQ(BlendDecided(Op(N::Morph, 1), low, high), Side::Second);
  EXPECT_EQ(BlendDecided(Op(N::Morph, 0.5), low, high), Side::Both);
  EXPECT_EQ(BlendDecided(Op(N::SmoothUnion, 1), Interval<double>{2.5, 3}, low), Side::First);
  EXPECT_EQ(BlendDecided(Op(N::SmoothUnion, 1), Interval<double>{1.5, 3}, low), Side::Both);
  EXPECT_EQ(BlendDecided(Op(N::SmoothIntersection, 1), low, Interval<double>{2.5, 3}),
            Side::First);
  EXPECT_EQ(BlendDecided(Op(N::RicciUnion, 400), Interval<double>{10, 11}, low), Side::First);
  EXPECT_EQ(BlendDecided(Op(N::RicciUnion, 1), Interval<double>{10, 11}, low), Side::Both);
  // The continuous Liming blend equals neither operand anywhere: never decided.
  EXPECT_EQ(BlendDecided(Op(N::LimingIntersection, 1, 1, 0.3), high, Interval<double>{4, 5}),
            Side::Both);  // inside the box
  EXPECT_EQ(BlendDecided(Op(N::RUnion, 1), high, low), Side::Both);  // not bit for bit the max
  EXPECT_EQ(BlendDecided(Op(N::Union), Interval<double>{0, 1, true}, Interval<double>{-3, -2}),
            Side::Both);  // a NaN operand decides nothing
}

TEST(Blend, DecidedSidesAreBitExact) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u01(0, 1);
  for (NodeOp kind : kBinaryOps) {
    int decided = 0, wrong = 0;
    for (int n = 0; n < 10000; ++n) {
      const BlendOp<double> op = RandomOp(kind, rng);
      // Ranges of a few widths whose gap is on the scale of the operators' parameters.
      auto range = [&] {
        const double scale = std::pow(10.0, -2 + 3 * u01(rng));
        const double lo = (-4 + 8 * u01(rng)) * (u01(rng) < 0.5 ? 1 : scale);
        return Interval<double>{lo, lo + scale * u01(rng) * (u01(rng) < 0.1 ? 0 : 1)};
      };
      const Interval<double> a = range(), b = range();
      const Side side = BlendDecided(op, a, b);
      if (side == Side::Both) continue;
      ++decided;
      for (int i = 0; i < 16; ++i) {
        const double x = std::clamp(i == 0 ? a.lo : a.lo + (a.hi - a.lo) * u01(rng), a.lo, a.hi);
        const double y = std::clamp(i == 1 ? b.hi : b.lo + (b.hi - b.lo) * u01(rng), b.lo, b.hi);
        const double v = Value(op, x, y);
        const double expected = side == Side::First ? x : side == Side::Second ? y : -y;
        if (!SameBits(v, expected) && ++wrong <= 3)
          ADD_FAILURE() << Name(kind) << " side " << int(side) << " at (" << x << ", " << y
                        << "): " << v << " != " << expected;
      }
    }
    EXPECT_EQ(wrong, 0) << Name(kind);
    const bool canDecide =
        kind == NodeOp::Union || kind == NodeOp::Intersection || kind == NodeOp::Subtraction ||
        kind == NodeOp::Morph || kind == NodeOp::RicciUnion || kind == NodeOp::RicciIntersection ||
        kind == NodeOp::SmoothUnion || kind == NodeOp::SmoothIntersection;
    if (canDecide) {
      EXPECT_GT(decided, 500) << Name(kind);
    } else {
      EXPECT_EQ(decided, 0) << Name(kind);
    }
  }
}

TEST(Blend, ReachAtHandDerivedValues) {
  using N = NodeOp;
  const double tol = 1e-13;
  const BlendReach r0 = ReachOf(Op(N::RUnion, 0), 1);
  EXPECT_EQ(r0.combine, N::Union);
  EXPECT_NEAR(r0.ca, 1 + std::sqrt(0.5), tol);  // 1/κ = (2 + √2)/2
  EXPECT_NEAR(ReachOf(Op(N::RUnion, 1), 2).ca, 2, tol);  // the max
  EXPECT_NEAR(ReachOf(Op(N::RUnion, -0.5), 1).ca, 1 + std::sqrt(0.75), tol);
  EXPECT_EQ(ReachOf(Op(N::RIntersection, 0.3), 0.5).combine, N::Intersection);
  EXPECT_NEAR(ReachOf(Op(N::RIntersection, 0.3), 0.5).ca, 0.5, tol);
  EXPECT_NEAR(ReachOf(Op(N::R0mUnion, 1), 2).ca, std::sqrt(2 * (1 + std::sqrt(0.5))), tol);
  EXPECT_NEAR(ReachOf(Op(N::R0mIntersection, 2), 8).ca, 2, tol);
  EXPECT_NEAR(ReachOf(Op(N::RicciUnion, 2), 0).ca, std::log(2.0) / 2, tol);
  EXPECT_NEAR(ReachOf(Op(N::PaskoUnion, 0.5, 1, 1), 0).ca, 0.5 * (1 + std::sqrt(0.5)), tol);
  EXPECT_NEAR(ReachOf(Op(N::PaskoIntersection, 0.5, 1, 1), 0.25).cb, 0.75, tol);
  EXPECT_NEAR(ReachOf(Op(N::PaskoIntersection, -0.5, 1, 1), 0.25).cb, 0.25, tol);
  EXPECT_NEAR(ReachOf(Op(N::SuperellipticUnion, 2, 3, 2), 0.5).ca, 1, tol);  // 2(1 − √¼)
  EXPECT_NEAR(ReachOf(Op(N::SuperellipticUnion, 2, 3, 2), 0.5).cb, 1.5, tol);
  EXPECT_FALSE(ReachOf(Op(N::SuperellipticUnion, 2, 3, 2), 1).bounded);
  EXPECT_NEAR(ReachOf(Op(N::SuperellipticIntersection, 1, 1, 2), 3).ca, 1, tol);  // √4 − 1
  // Liming union: r_a, r_b while c < 1 − 2u; intersection: r·(c + 1 − u).
  EXPECT_NEAR(ReachOf(Op(N::LimingUnion, 0.3, 0.05, 0.2), 0.1).ca, 0.3, tol);
  EXPECT_NEAR(ReachOf(Op(N::LimingUnion, 0.3, 0.05, 0.2), 0.1).cb, 0.05, tol);
  EXPECT_FALSE(ReachOf(Op(N::LimingUnion, 0.3, 0.05, 0.2), 0.6).bounded);
  EXPECT_NEAR(ReachOf(Op(N::LimingIntersection, 0.3, 0.05, 0.2), 0.1).ca, 0.27, tol);
  EXPECT_NEAR(ReachOf(Op(N::SmoothUnion, 0.6), 0.1).ca, 0.2, tol);
  EXPECT_EQ(ReachOf(Op(N::Subtraction), 0.5).combine, N::Leaf);
  EXPECT_FALSE(ReachOf(Op(N::Negate), 0.5).bounded);
}

TEST(Blend, ReachContainsEveryPointOfTheOffsetSolid) {
  // For points outside the reach ({a < −ca} ∩ {b < −cb} for a union, either one for an
  // intersection, a < −ca for the first only), h < −c must hold.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u01(0, 1);
  for (NodeOp kind : kBinaryOps) {
    int checked = 0, wrong = 0;
    for (int set = 0; set < 20; ++set) {
      const BlendOp<double> op = RandomOp(kind, rng);
      for (double c : {0.0, 0.05, 0.5, 1.0, 3.0}) {
        const BlendReach reach = ReachOf(op, c);
        if (!reach.bounded) {
          EXPECT_TRUE((kind == NodeOp::SuperellipticUnion && c >= 1) ||
                      (kind == NodeOp::LimingUnion && c >= 1 - 2 * op.p[2]))
              << Name(kind);
          continue;
        }
        const double span = 4 * std::max({1.0, reach.ca, reach.cb});
        // Beyond an offset: just past it (down to 1e-12 relative) or far past it.
        auto beyond = [&](double offset) {
          const double r = u01(rng);
          const double gap = r < 0.5 ? std::max(offset, 1e-3) * std::pow(10.0, -12 + 12 * r * 2)
                                     : span * u01(rng);
          return -offset - gap;
        };
        auto anywhere = [&] { return span * (-1 + 2 * u01(rng)); };
        for (int n = 0; n < 2000; ++n) {
          double a, b;
          if (reach.combine == NodeOp::Union) {
            a = beyond(reach.ca);
            b = u01(rng) < 0.3 ? a * reach.cb / std::max(reach.ca, 1e-300) : beyond(reach.cb);
            if (!(b < -reach.cb)) b = beyond(reach.cb);
          } else if (reach.combine == NodeOp::Intersection) {
            if (u01(rng) < 0.5) {
              a = beyond(reach.ca);
              b = anywhere();
            } else {
              a = anywhere();
              b = beyond(reach.cb);
            }
          } else {
            a = beyond(reach.ca);
            b = anywhere();
          }
          const double h = Value(op, a, b);
          ++checked;
          if (!(h < -c) && ++wrong <= 3)
            ADD_FAILURE() << Name(kind) << " p={" << op.p[0] << ", " << op.p[1] << ", "
                          << op.p[2] << "} c=" << c << " reach (" << reach.ca << ", " << reach.cb
                          << ") at (" << a << ", " << b << "): h=" << h;
        }
      }
    }
    EXPECT_EQ(wrong, 0) << Name(kind);
    // Offsets c >= 1 leave the superelliptic and (for c >= 1 − 2u) the Liming union unbounded.
    EXPECT_GT(checked, 80000) << Name(kind);
  }
}

}  // namespace
}  // namespace fm
