// The MIP-mapped image texture: its pyramid by hand-computed averages, bilinear lookups at and
// between texel centres, both wraps, and the level its footprint picks.
#include "core/mip_texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fm {
namespace {

// A width × height image whose texel (x, y) is (x, y, 100 + x + 10·y).
MipTexture Ramp(int width, int height) {
  std::vector<float> rgb;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rgb.insert(rgb.end(), {float(x), float(y), 100.0f + x + 10 * y});
  return MipTexture(width, height, rgb);
}

void ExpectColor(Vec3<double> got, Vec3<double> want, double tolerance = 1e-12) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << "channel " << c;
}

const TextureWrap kPeriodic = TextureWrap::Periodic, kClamp = TextureWrap::Clamp;

TEST(MipTexture, LevelsHalveByTwoByTwoAverages) {
  const MipTexture t = Ramp(4, 2);
  ASSERT_EQ(t.Levels(), 3);  // 4×2, 2×1, 1×1
  ExpectColor(t.Texel(1, 0, 0), {0.5, 0.5, 105.5});  // texels (0..1, 0..1)
  ExpectColor(t.Texel(1, 1, 0), {2.5, 0.5, 107.5});
  ExpectColor(t.Texel(2, 0, 0), {1.5, 0.5, 106.5});  // the image's mean
}

TEST(MipTexture, OddSizesAverageTheirLastRowAndColumnWithThemselves) {
  const MipTexture t = Ramp(3, 3);
  ASSERT_EQ(t.Levels(), 3);  // 3×3, 2×2, 1×1
  ExpectColor(t.Texel(1, 1, 0), {2.0, 0.5, 107.0});  // texels (2, 0) and (2, 1)
  ExpectColor(t.Texel(1, 1, 1), {2.0, 2.0, 122.0});  // texel (2, 2) alone
  // The last level averages the four texels of the one below, not the image.
  ExpectColor(t.Texel(2, 0, 0), {1.25, 1.25, 113.75});
}

TEST(MipTexture, MagnifiedLookupsAreBilinearBetweenTexelCentres) {
  const MipTexture t = Ramp(4, 2);
  // Centres of texels (1, 0) and (2, 1), then between them; no footprint: the first level.
  ExpectColor(t.Sample(1.5 / 4, 0.5 / 2, 0, 0, 0, 0, kClamp, kClamp), {1, 0, 101});
  ExpectColor(t.Sample(2.5 / 4, 1.5 / 2, 0, 0, 0, 0, kClamp, kClamp), {2, 1, 112});
  ExpectColor(t.Sample(2.0 / 4, 1.0 / 2, 0, 0, 0, 0, kClamp, kClamp), {1.5, 0.5, 106.5});
  ExpectColor(t.Sample(1.75 / 4, 0.5 / 2, 0, 0, 0, 0, kClamp, kClamp), {1.25, 0, 101.25});
  // A footprint under a texel is still magnification.
  ExpectColor(t.Sample(2.0 / 4, 1.0 / 2, 0.9 / 4, 0, 0, 0.9 / 2, kClamp, kClamp),
              {1.5, 0.5, 106.5});
}

TEST(MipTexture, PeriodicWrapBlendsAcrossTheEdgeAndClampHoldsIt) {
  const MipTexture t = Ramp(4, 2);
  // s = 0 lies halfway between the last column's centre and the first's.
  ExpectColor(t.Sample(0.0, 0.25, 0, 0, 0, 0, kPeriodic, kClamp), {1.5, 0, 101.5});
  ExpectColor(t.Sample(0.0, 0.25, 0, 0, 0, 0, kClamp, kClamp), {0, 0, 100});
  // Whole periods away, the same colour.
  ExpectColor(t.Sample(3.3, 0.25, 0, 0, 0, 0, kPeriodic, kClamp),
              t.Sample(0.3, 0.25, 0, 0, 0, 0, kPeriodic, kClamp), 1e-9);
  ExpectColor(t.Sample(-0.7, 0.25, 0, 0, 0, 0, kPeriodic, kClamp),
              t.Sample(0.3, 0.25, 0, 0, 0, 0, kPeriodic, kClamp), 1e-9);
  // t wraps too: below the first row's centre it reaches the last row.
  ExpectColor(t.Sample(0.375, 0.0, 0, 0, 0, 0, kClamp, kPeriodic), {1, 0.5, 106});
  ExpectColor(t.Sample(0.375, 0.0, 0, 0, 0, 0, kClamp, kClamp), {1, 0, 101});
  // Far beyond the image, clamping reads its corner.
  ExpectColor(t.Sample(1e9, -1e9, 0, 0, 0, 0, kClamp, kClamp), {3, 0, 103});
}

TEST(MipTexture, FootprintPicksTheLevelByItsLargerExtentInTexels) {
  // Texel (x, y) = (x², y², x·y) on 64 × 16: not linear, so that every level differs.
  std::vector<float> rgb;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 64; ++x) rgb.insert(rgb.end(), {float(x * x), float(y * y), float(x * y)});
  const MipTexture t(64, 16, rgb);
  ASSERT_EQ(t.Levels(), 7);  // 64×16 … 2×1, 1×1
  // Level 2 (16 × 4) texel (5, 1) is the mean over x = 20..23, y = 4..7.
  ExpectColor(t.Texel(2, 5, 1), {463.5, 31.5, 21.5 * 5.5});
  // At that texel's centre a footprint of 4 texels reads it alone, whichever way the footprint
  // points; the larger extent decides (4 texels in s, 1 in t).
  const double s = 5.5 / 16, u = 1.5 / 4;
  for (const Vec3<double> footprint : {Vec3<double>(4.0 / 64, 0, 0), Vec3<double>(0, 4.0 / 16, 0),
                                       Vec3<double>(0, 0, -4.0 / 64)}) {
    const double dsdx = footprint.x, dtdx = footprint.y, dsdy = footprint.z;
    ExpectColor(t.Sample(s, u, dsdx, dtdx, dsdy, 0, kClamp, kClamp), t.Texel(2, 5, 1));
  }
  ExpectColor(t.Sample(s, u, 4.0 / 64, 1.0 / 16, 0, 0, kClamp, kClamp), t.Texel(2, 5, 1));
  // 2^2.25 texels: a quarter of level 3 (8 × 2), bilinear there at (2.25, 0.25) from its
  // texel centres.
  const Vec3<double> top = 0.75 * t.Texel(3, 2, 0) + 0.25 * t.Texel(3, 3, 0);
  const Vec3<double> bottom = 0.75 * t.Texel(3, 2, 1) + 0.25 * t.Texel(3, 3, 1);
  const Vec3<double> coarse = 0.75 * top + 0.25 * bottom;
  ExpectColor(t.Sample(s, u, std::exp2(2.25) / 64, 0, 0, 0, kClamp, kClamp),
              0.75 * t.Texel(2, 5, 1) + 0.25 * coarse, 1e-9);
  // Beyond the last level, the image's mean: (Σx²/64, Σy²/16, mean x · mean y).
  ExpectColor(t.Sample(s, u, 1000.0, 0, 0, 0, kClamp, kClamp),
              {1333.5, 77.5, 31.5 * 7.5}, 1e-3);
}

TEST(MipTexture, LevelsBlendByLog2OfTheFootprint) {
  // Texel (x, y) = (x², y², x·y) on 64 × 16, as above. A footprint of exactly 2^k texels reads
  // level k alone; between two powers of two the blend of those two reads takes the fraction
  // log2 ρ − k (checked against std::log2), over many footprints and both near the powers.
  std::vector<float> rgb;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 64; ++x) rgb.insert(rgb.end(), {float(x * x), float(y * y), float(x * y)});
  const MipTexture t(64, 16, rgb);
  const double s = 0.3712, u = 0.6093;
  auto at = [&](double rho) { return t.Sample(s, u, rho / 64, 0, 0, 0, kClamp, kClamp); };
  for (int k = 0; k < 6; ++k) {
    const Vec3<double> fine = at(std::exp2(k)), coarse = at(std::exp2(k + 1));
    ASSERT_GT(glm::length(coarse - fine), 1.0) << "levels " << k << " and " << k + 1;
    for (const double f : {1e-9, 1e-3, 0.01, 0.125, 0.3, 0.5, 0.77, 0.99, 0.999999}) {
      const double rho = std::exp2(k + f), fraction = std::log2(rho) - k;
      const Vec3<double> want = fine + fraction * (coarse - fine);
      // The blend's own error (2e-7 of the difference) and float filtering's (a few units in
      // the last place of values up to 64²).
      const double tolerance = 2e-7 * glm::length(coarse - fine) + 1e-3;
      ExpectColor(at(rho), want, tolerance);
    }
  }
}

TEST(MipTexture, MinifiedCheckerAveragesInsteadOfAliasing) {
  // 8 × 8 texels alternating 0 and 1: a footprint of 8 texels reads the last level, the mean.
  std::vector<float> rgb;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) rgb.insert(rgb.end(), 3, float((x + y) % 2));
  const MipTexture t(8, 8, rgb);
  ASSERT_EQ(t.Levels(), 4);
  for (double s = 0.01; s < 1.0; s += 0.0937)
    ExpectColor(t.Sample(s, 0.3, 1.0, 0, 0, 1.0, kPeriodic, kPeriodic), Vec3<double>(0.5));
  // A footprint of 2 texels already reads level 1, where every texel is 0.5.
  ExpectColor(t.Sample(0.37, 0.61, 2.0 / 8, 0, 0, 0, kPeriodic, kPeriodic), Vec3<double>(0.5));
}

TEST(MipTexture, UnusableInputSamplesBlackOrTheFirstLevel) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const MipTexture t = Ramp(4, 2);
  ExpectColor(t.Sample(nan, 0.5, 0, 0, 0, 0, kClamp, kClamp), Vec3<double>(0.0));
  ExpectColor(t.Sample(0.5, inf, 0, 0, 0, 0, kClamp, kClamp), Vec3<double>(0.0));
  // A footprint that is not finite counts as none.
  const Vec3<double> magnified = t.Sample(0.5, 0.5, 0, 0, 0, 0, kClamp, kClamp);
  EXPECT_EQ(t.Sample(0.5, 0.5, nan, 0, 0, 0, kClamp, kClamp), magnified);
  EXPECT_EQ(t.Sample(0.5, 0.5, inf, 0, 0, 0, kClamp, kClamp), magnified);
  // An empty or mis-sized image has no levels and samples black.
  const MipTexture empty(0, 0, {});
  EXPECT_EQ(empty.Levels(), 0);
  ExpectColor(empty.Sample(0.5, 0.5, 0, 0, 0, 0, kClamp, kClamp), Vec3<double>(0.0));
  const MipTexture misSized(2, 2, std::vector<float>(11, 1.0f));
  EXPECT_EQ(misSized.Levels(), 0);
}

}  // namespace
}  // namespace fm
