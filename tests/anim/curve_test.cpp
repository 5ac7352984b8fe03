// One keyframed number: exact key values, each mode between keys, automatic clamped Bézier
// handles, explicit handles and both extrapolations.
#include "anim/curve.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fm {
namespace {

Interpolation Mode(InterpolationMode m) { return {m}; }
Interpolation EaseOf(Easing e, EaseSide s) { return {InterpolationMode::Ease, e, s}; }

CurveKey Key(double frame, double value, Interpolation i = {}) {
  return {frame, value, i, std::nullopt, std::nullopt};
}

TEST(Curve, KeyValuesAreExactBitForBitInEveryMode) {
  // Values that no interpolation formula reproduces exactly by accident.
  const double values[] = {0.1, 1.0 / 3.0, -7.123456789012345, 2e-300, 0.1};
  for (const std::string& name : InterpolationNames()) {
    std::vector<CurveKey> keys;
    for (int i = 0; i < 5; ++i)
      keys.push_back(Key(i * 7.25 - 3.0, values[i], *InterpolationFromName(name)));
    for (Extrapolation e : {Extrapolation::Constant, Extrapolation::Linear}) {
      const Curve c(keys, e);
      for (int i = 0; i < 5; ++i) EXPECT_EQ(c.ValueAt(i * 7.25 - 3.0), values[i]) << name;
    }
  }
}

TEST(Curve, OneKeyHoldsEverywhere) {
  const Curve c({Key(10, 2.5)}, Extrapolation::Linear);
  for (double f : {-100.0, 9.5, 10.0, 10.5, 1e6}) EXPECT_EQ(c.ValueAt(f), 2.5);
}

TEST(Curve, LinearAtFractionalFrames) {
  const Curve c({Key(0, 0), Key(10, 5)}, Extrapolation::Constant);
  EXPECT_EQ(c.ValueAt(2.5), 1.25);
  EXPECT_EQ(c.ValueAt(5), 2.5);
  EXPECT_NEAR(c.ValueAt(9.99), 4.995, 1e-15);
}

TEST(Curve, ConstantHoldsUntilTheNextKey) {
  const Curve c({Key(0, 1, Mode(InterpolationMode::Constant)), Key(4, 2)}, Extrapolation::Constant);
  EXPECT_EQ(c.ValueAt(0.5), 1.0);
  EXPECT_EQ(c.ValueAt(3.999), 1.0);
  EXPECT_EQ(c.ValueAt(4), 2.0);
}

TEST(Curve, EachSegmentUsesTheModeOfTheKeyThatStartsIt) {
  const Curve c({Key(0, 0, EaseOf(Easing::Quad, EaseSide::In)), Key(10, 1), Key(20, 3)},
                Extrapolation::Constant);
  EXPECT_DOUBLE_EQ(c.ValueAt(5), 0.25);  // quad_in(½)
  EXPECT_DOUBLE_EQ(c.ValueAt(15), 2.0);  // linear, the default
}

TEST(Curve, EasedSegmentsScaleTheEaseBetweenTheKeyValues) {
  const Curve c({Key(10, 2, EaseOf(Easing::Cubic, EaseSide::Out)), Key(30, -2)},
                Extrapolation::Constant);
  EXPECT_DOUBLE_EQ(c.ValueAt(20), 2.0 - 4.0 * 0.875);
}

TEST(Curve, AutomaticHandlesBetweenEqualKeysAreFlatExactly) {
  const Interpolation b = Mode(InterpolationMode::Bezier);
  const Curve c({Key(0, 0, b), Key(10, 0.3, b), Key(20, 0.3, b), Key(30, 1, b)},
                Extrapolation::Constant);
  for (double f = 10.0; f <= 20.0; f += 0.125) EXPECT_EQ(c.ValueAt(f), 0.3) << f;
}

TEST(Curve, AutomaticHandlesDoNotOvershootAnExtremum) {
  const Interpolation b = Mode(InterpolationMode::Bezier);
  const Curve c({Key(0, 0, b), Key(10, 1, b), Key(13, 0, b), Key(40, 0.5, b)},
                Extrapolation::Constant);
  for (double f = 0.0; f <= 40.0; f += 0.05) {
    EXPECT_LE(c.ValueAt(f), 1.0) << f;
    EXPECT_GE(c.ValueAt(f), 0.0) << f;
  }
  // The extremum's handles are flat: the curve is symmetric about frame 10 to first order.
  EXPECT_NEAR(c.ValueAt(9.999), 1.0, 1e-6);
}

TEST(Curve, AutomaticHandlesKeepMonotonicKeysMonotonic) {
  const Interpolation b = Mode(InterpolationMode::Bezier);
  // A steep rise next to a slow one: an unclamped Catmull-Rom slope would overshoot.
  const Curve c({Key(0, 0, b), Key(1, 10, b), Key(2, 10.1, b), Key(30, 11, b)},
                Extrapolation::Linear);
  double previous = c.ValueAt(0);
  for (double f = 0.01; f <= 30.0; f += 0.01) {
    const double v = c.ValueAt(f);
    EXPECT_GE(v, previous) << f;
    previous = v;
  }
}

TEST(Curve, AutomaticClampedSlopes) {
  std::vector<CurveKey> keys = {Key(0, 0), Key(10, 1), Key(20, 3), Key(30, 3)};
  // Interior, not an extremum: slope through the neighbours, (3 − 0)/20, within 3·min(0.1, 0.2).
  EXPECT_DOUBLE_EQ(AutoClampedSlope(keys, 1, Extrapolation::Constant), 0.15);
  // Next to a flat segment: zero.
  EXPECT_EQ(AutoClampedSlope(keys, 2, Extrapolation::Constant), 0.0);
  // Ends: flat when held, the secant when extrapolated.
  EXPECT_EQ(AutoClampedSlope(keys, 0, Extrapolation::Constant), 0.0);
  EXPECT_DOUBLE_EQ(AutoClampedSlope(keys, 0, Extrapolation::Linear), 0.1);
  // The limit: 3 × the smaller secant.
  keys = {Key(0, 0), Key(1, 10), Key(2, 10.1)};
  EXPECT_NEAR(AutoClampedSlope(keys, 1, Extrapolation::Constant), 0.3, 1e-12);
}

TEST(Curve, AutomaticHandlesAreAThirdOfEachNeighbouringInterval) {
  const Curve c({Key(0, 0), Key(6, 1), Key(18, 3)}, Extrapolation::Constant);
  const CurveKey& k = c.Keys()[1];
  EXPECT_DOUBLE_EQ(k.in->frames, -2.0);
  EXPECT_DOUBLE_EQ(k.out->frames, 4.0);
  // Slope (3 − 0)/18 through the neighbours.
  EXPECT_DOUBLE_EQ(k.in->value, -2.0 / 6.0);
  EXPECT_DOUBLE_EQ(k.out->value, 4.0 / 6.0);
}

TEST(Curve, ExplicitHandlesShapeTheSegment) {
  CurveKey a = Key(0, 0, Mode(InterpolationMode::Bezier));
  CurveKey b = Key(12, 1);
  a.out = Handle{6, 2};
  b.in = Handle{-3, 0.5};
  const Curve c({a, b}, Extrapolation::Constant);
  const BezierSegment s{0, 0, 6, 2, 12, 1, -3, 0.5};
  for (double f : {1.0, 4.0, 6.0, 9.5, 11.0}) EXPECT_EQ(c.ValueAt(f), s.ValueAt(f)) << f;
  // Steep out handle: the curve rises above the linear one early on.
  EXPECT_GT(c.ValueAt(2), 2.0 / 12.0);
}

TEST(Curve, ConstantExtrapolationHoldsTheEndValues) {
  const Curve c({Key(5, 1), Key(10, 3)}, Extrapolation::Constant);
  EXPECT_EQ(c.ValueAt(-100), 1.0);
  EXPECT_EQ(c.ValueAt(4.9), 1.0);
  EXPECT_EQ(c.ValueAt(10.1), 3.0);
  EXPECT_EQ(c.ValueAt(1e9), 3.0);
}

TEST(Curve, LinearExtrapolationContinuesTheEndSegments) {
  const Curve c({Key(5, 1), Key(10, 3), Key(20, 4)}, Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.ValueAt(0), 1.0 - 5 * 0.4);    // the first secant, 2/5
  EXPECT_DOUBLE_EQ(c.ValueAt(30), 4.0 + 10 * 0.1);  // the last secant, 1/10
}

TEST(Curve, LinearExtrapolationFollowsABezierHandle) {
  CurveKey a = Key(0, 0, Mode(InterpolationMode::Bezier));
  CurveKey b = Key(10, 1);
  a.in = Handle{-2, -1};  // slope 1/2 leaving backwards
  b.out = Handle{5, 0};   // flat leaving forwards
  const Curve c({a, b}, Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.ValueAt(-4), -2.0);
  EXPECT_EQ(c.ValueAt(50), 1.0);
  // Automatic handles at extrapolated ends point along the secant.
  const Curve d({Key(0, 0, Mode(InterpolationMode::Bezier)), Key(10, 1)}, Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(d.ValueAt(-10), -1.0);
  EXPECT_DOUBLE_EQ(d.ValueAt(20), 2.0);
}

TEST(Curve, AStepDoesNotExtrapolateASlope) {
  const Curve c({Key(0, 0), Key(10, 1, Mode(InterpolationMode::Constant)), Key(20, 5)},
                Extrapolation::Linear);
  EXPECT_EQ(c.ValueAt(30), 5.0);
  EXPECT_DOUBLE_EQ(c.ValueAt(-10), -1.0);
}

TEST(Curve, EasedEndSegmentsExtrapolateAlongTheSecant) {
  const Curve c({Key(0, 0, EaseOf(Easing::Sine, EaseSide::InOut)), Key(10, 2)},
                Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.ValueAt(15), 3.0);
}

TEST(SegmentIndex, ClampsToTheEndSegments) {
  const std::vector<double> frames = {0, 10, 20};
  EXPECT_EQ(SegmentIndex(frames, -5), 0u);
  EXPECT_EQ(SegmentIndex(frames, 0), 0u);
  EXPECT_EQ(SegmentIndex(frames, 9.9), 0u);
  EXPECT_EQ(SegmentIndex(frames, 10), 1u);
  EXPECT_EQ(SegmentIndex(frames, 20), 1u);
  EXPECT_EQ(SegmentIndex(frames, 99), 1u);
  EXPECT_EQ(SegmentIndex({3.0}, 7), 0u);
}

}  // namespace
}  // namespace fm
