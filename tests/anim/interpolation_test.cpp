// The easing curves against Penner's published equations (begin 0, change 1, duration 1), the
// interpolation names, and Bézier segments in the (frame, value) plane.
#include "anim/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fm {
namespace {

constexpr double kPi = std::numbers::pi;

struct Expected {
  Easing easing;
  EaseSide side;
  double atHalf;
};

// Each value at t = 1/2, worked out by hand from the formulas in docs/CLIP_FORMAT.md.
const Expected kAtHalf[] = {
    {Easing::Sine, EaseSide::In, 1.0 - std::cos(kPi / 4.0)},
    {Easing::Sine, EaseSide::Out, std::sin(kPi / 4.0)},
    {Easing::Sine, EaseSide::InOut, 0.5},
    {Easing::Quad, EaseSide::In, 0.25},
    {Easing::Quad, EaseSide::Out, 0.75},
    {Easing::Quad, EaseSide::InOut, 0.5},
    {Easing::Cubic, EaseSide::In, 0.125},
    {Easing::Cubic, EaseSide::Out, 0.875},
    {Easing::Cubic, EaseSide::InOut, 0.5},
    {Easing::Quart, EaseSide::In, 0.0625},
    {Easing::Quart, EaseSide::Out, 0.9375},
    {Easing::Quart, EaseSide::InOut, 0.5},
    {Easing::Quint, EaseSide::In, 0.03125},
    {Easing::Quint, EaseSide::Out, 0.96875},
    {Easing::Quint, EaseSide::InOut, 0.5},
    {Easing::Expo, EaseSide::In, 1.0 / 32.0},         // 2^(10·½ − 10)
    {Easing::Expo, EaseSide::Out, 1.0 - 1.0 / 32.0},  // 1 − 2^(−5)
    {Easing::Expo, EaseSide::InOut, 0.5},
    {Easing::Circ, EaseSide::In, 1.0 - std::sqrt(0.75)},
    {Easing::Circ, EaseSide::Out, std::sqrt(0.75)},
    {Easing::Circ, EaseSide::InOut, 0.5},
    // ¼ · (2.70158 · ½ − 1.70158) and its mirror.
    {Easing::Back, EaseSide::In, 0.25 * (2.70158 * 0.5 - 1.70158)},
    {Easing::Back, EaseSide::Out, 1.0 - 0.25 * (2.70158 * 0.5 - 1.70158)},
    {Easing::Back, EaseSide::InOut, 0.5},
    // bounce_out(½) = 7.5625 (½ − 1.5/2.75)² + 0.75.
    {Easing::Bounce, EaseSide::In, 1.0 - (7.5625 * (0.5 - 1.5 / 2.75) * (0.5 - 1.5 / 2.75) + 0.75)},
    {Easing::Bounce, EaseSide::Out, 7.5625 * (0.5 - 1.5 / 2.75) * (0.5 - 1.5 / 2.75) + 0.75},
    {Easing::Bounce, EaseSide::InOut, 0.5},
    // −2^(−5) sin((−½ − 0.075) 2π/0.3) = −2^(−5) · ½, and its mirror.
    {Easing::Elastic, EaseSide::In, -1.0 / 64.0},
    {Easing::Elastic, EaseSide::Out, 1.0 + 1.0 / 64.0},
    {Easing::Elastic, EaseSide::InOut, 0.5},
};

TEST(Ease, EveryCurveStartsAtZeroAndEndsAtOne) {
  for (const Expected& e : kAtHalf) {
    EXPECT_NEAR(Ease(e.easing, e.side, 0.0), 0.0, 1e-15) << int(e.easing) << " " << int(e.side);
    EXPECT_NEAR(Ease(e.easing, e.side, 1.0), 1.0, 1e-15) << int(e.easing) << " " << int(e.side);
  }
}

TEST(Ease, HalfwayValuesMatchThePublishedFormulas) {
  for (const Expected& e : kAtHalf)
    EXPECT_NEAR(Ease(e.easing, e.side, 0.5), e.atHalf, 1e-14)
        << int(e.easing) << " " << int(e.side);
}

TEST(Ease, ExpoAndElasticAreExactAtTheEnds) {
  // Penner's special cases: the formulas alone would leave 2^-10 at t = 0.
  for (Easing easing : {Easing::Expo, Easing::Elastic})
    for (EaseSide side : {EaseSide::In, EaseSide::Out, EaseSide::InOut}) {
      EXPECT_EQ(Ease(easing, side, 0.0), 0.0);
      EXPECT_EQ(Ease(easing, side, 1.0), 1.0);
    }
}

TEST(Ease, InIsOutMirrored) {
  for (Easing easing : {Easing::Sine, Easing::Quad, Easing::Cubic, Easing::Quart, Easing::Quint,
                        Easing::Circ, Easing::Back, Easing::Bounce, Easing::Expo, Easing::Elastic})
    for (double t = 0.05; t < 1.0; t += 0.05)
      EXPECT_NEAR(Ease(easing, EaseSide::In, t), 1.0 - Ease(easing, EaseSide::Out, 1.0 - t), 1e-12)
          << int(easing) << " t=" << t;
}

TEST(Ease, InOutIsSymmetricAboutTheMiddle) {
  for (Easing easing : {Easing::Sine, Easing::Quad, Easing::Cubic, Easing::Quart, Easing::Quint,
                        Easing::Circ, Easing::Back, Easing::Bounce, Easing::Expo, Easing::Elastic})
    for (double t = 0.01; t < 0.5; t += 0.01)
      EXPECT_NEAR(Ease(easing, EaseSide::InOut, t), 1.0 - Ease(easing, EaseSide::InOut, 1.0 - t),
                  1e-12)
          << int(easing) << " t=" << t;
}

TEST(Ease, MonotonicCurvesNeverTurnBack) {
  for (Easing easing : {Easing::Sine, Easing::Quad, Easing::Cubic, Easing::Quart, Easing::Quint,
                        Easing::Expo, Easing::Circ})
    for (EaseSide side : {EaseSide::In, EaseSide::Out, EaseSide::InOut}) {
      double previous = Ease(easing, side, 0.0);
      for (int i = 1; i <= 1000; ++i) {
        const double v = Ease(easing, side, i / 1000.0);
        EXPECT_GE(v, previous) << int(easing) << " " << int(side) << " i=" << i;
        EXPECT_LE(v, 1.0);
        previous = v;
      }
    }
}

TEST(Ease, BackAndElasticOvershoot) {
  double backInMin = 1.0, backOutMax = 0.0, elasticOutMax = 0.0, elasticInMin = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double t = i / 10000.0;
    backInMin = std::min(backInMin, Ease(Easing::Back, EaseSide::In, t));
    backOutMax = std::max(backOutMax, Ease(Easing::Back, EaseSide::Out, t));
    elasticInMin = std::min(elasticInMin, Ease(Easing::Elastic, EaseSide::In, t));
    elasticOutMax = std::max(elasticOutMax, Ease(Easing::Elastic, EaseSide::Out, t));
  }
  // Penner's s = 1.70158 is chosen for a 10% overshoot: the minimum of t²((s+1)t − s).
  EXPECT_NEAR(backInMin, -0.1, 1e-4);
  EXPECT_NEAR(backOutMax, 1.1, 1e-4);
  EXPECT_LT(elasticInMin, -0.3);
  EXPECT_GT(elasticOutMax, 1.3);
}

TEST(Ease, BounceTouchesOneAtEachBounce) {
  // bounce_out's first arc, 7.5625 t², ends at 1 at t = 1/2.75.
  EXPECT_NEAR(Ease(Easing::Bounce, EaseSide::Out, 1.0 / 2.75), 1.0, 1e-15);
  // Between bounces it falls back: not monotonic.
  EXPECT_LT(Ease(Easing::Bounce, EaseSide::Out, 1.5 / 2.75), 1.0);
}

TEST(InterpolationNames, ThirtyThreeNamesRoundTrip) {
  const std::vector<std::string>& names = InterpolationNames();
  ASSERT_EQ(names.size(), 33u);
  EXPECT_EQ(names[0], "constant");
  EXPECT_EQ(names[1], "linear");
  EXPECT_EQ(names[2], "bezier");
  EXPECT_EQ(names[3], "sine_in");
  EXPECT_EQ(names.back(), "elastic_in_out");
  for (const std::string& n : names) {
    const std::optional<Interpolation> i = InterpolationFromName(n);
    ASSERT_TRUE(i) << n;
    EXPECT_EQ(InterpolationName(*i), n);
  }
  EXPECT_FALSE(InterpolationFromName("Linear"));  // names are case-sensitive
  EXPECT_FALSE(InterpolationFromName("sine"));
  const Interpolation q = *InterpolationFromName("quart_in_out");
  EXPECT_EQ(q.mode, InterpolationMode::Ease);
  EXPECT_EQ(q.easing, Easing::Quart);
  EXPECT_EQ(q.side, EaseSide::InOut);
}

TEST(SegmentFraction, ConstantLinearAndEase) {
  EXPECT_EQ(SegmentFraction({InterpolationMode::Constant}, 0.7), 0.0);
  EXPECT_EQ(SegmentFraction({InterpolationMode::Linear}, 0.7), 0.7);
  EXPECT_EQ(SegmentFraction({InterpolationMode::Ease, Easing::Quad, EaseSide::In}, 0.5), 0.25);
}

TEST(Bezier, DeCasteljauKeepsEqualValuesExact) {
  for (double u : {0.1, 0.3, 0.7, 0.123456789}) EXPECT_EQ(BezierAt(0.1, 0.1, 0.1, 0.1, u), 0.1);
  EXPECT_EQ(BezierAt(0.0, 1.0, 2.0, 3.0, 0.5), 1.5);
  // (1−u)³·0 + 3u(1−u)²·0 + 3u²(1−u)·1 + u³·1 at u = ½: 3/8 + 1/8.
  EXPECT_DOUBLE_EQ(BezierAt(0.0, 0.0, 1.0, 1.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(BezierAt(0.0, 0.0, 1.0, 1.0, 0.25), 3 * 0.0625 * 0.75 + 0.015625);
}

TEST(Bezier, ThirdLengthHandlesMakeTimeLinear) {
  // Control frames 0, 4, 8, 12: x(u) = 12u, so the parameter is the fraction of the segment.
  for (double f : {0.5, 3.0, 6.0, 11.9})
    EXPECT_NEAR(BezierParameterAt(0, 4, 8, 12, f), f / 12, 1e-15);
}

TEST(Bezier, ParameterInvertsTheFrameCurve) {
  // Uneven handles: x(u) is a true cubic; check x(u(f)) = f.
  const double x0 = 10, x1 = 10.5, x2 = 19, x3 = 20;
  for (double f = 10.01; f < 20; f += 0.37) {
    const double u = BezierParameterAt(x0, x1, x2, x3, f);
    EXPECT_NEAR(BezierAt(x0, x1, x2, x3, u), f, 1e-12);
  }
  // A handle of zero length (vertical tangent) still inverts.
  const double u = BezierParameterAt(0, 0, 1, 1, 0.5);
  EXPECT_NEAR(BezierAt(0, 0, 1, 1, u), 0.5, 1e-12);
}

TEST(Bezier, SegmentWithHandlesMatchesItsControlPolygon) {
  // Flat handles a third long: the classic smoothstep 3t² − 2t³ between (0, 0) and (12, 1).
  const BezierSegment s{0.0, 0.0, 4.0, 0.0, 12.0, 1.0, -4.0, 0.0};
  for (double f : {1.0, 3.0, 6.0, 9.0, 11.0}) {
    const double t = f / 12;
    EXPECT_NEAR(s.ValueAt(f), 3 * t * t - 2 * t * t * t, 1e-14) << f;
  }
}

TEST(Bezier, OverlappingHandlesAreShortenedAndStayMonotonicInTime) {
  // Handles of 10 and 10 frames on a segment 12 long are scaled by 12/20.
  const BezierSegment s{0.0, 0.0, 10.0, 0.0, 12.0, 1.0, -10.0, 0.0};
  const BezierSegment scaled{0.0, 0.0, 6.0, 0.0, 12.0, 1.0, -6.0, 0.0};
  double previous = 0.0;
  for (double f = 0.25; f < 12; f += 0.25) {
    EXPECT_NEAR(s.ValueAt(f), scaled.ValueAt(f), 1e-15);
    EXPECT_GE(s.ValueAt(f), previous);
    previous = s.ValueAt(f);
  }
}

}  // namespace
}  // namespace fm
