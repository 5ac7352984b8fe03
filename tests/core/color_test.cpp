// The sRGB transfer functions (IEC 61966-2-1): published values, and each the other's inverse.
#include "core/color.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fm {
namespace {

TEST(Color, SrgbDecodesToThePublishedLinearValues) {
  // ((0.5 + 0.055) / 1.055)^2.4 and 0.02 / 12.92, by the standard's formula.
  EXPECT_NEAR(SrgbToLinear(0.5), 0.214041140482232, 1e-15);
  EXPECT_NEAR(SrgbToLinear(0.02), 0.02 / 12.92, 1e-17);
  EXPECT_EQ(SrgbToLinear(0.0), 0.0);
  EXPECT_EQ(SrgbToLinear(1.0), 1.0);
  EXPECT_EQ(SrgbToLinear(-0.5), 0.0);  // clamped
  EXPECT_EQ(SrgbToLinear(2.0), 1.0);
}

TEST(Color, DecodingInvertsEncodingForEvery8BitCode) {
  for (int code = 0; code < 256; ++code) {
    const double encoded = code / 255.0;
    EXPECT_NEAR(LinearToSrgb(SrgbToLinear(encoded)), encoded, 1e-12) << code;
    EXPECT_EQ(LinearToSrgb8(SrgbToLinear(encoded)), code);
  }
}

// The tabulated decode the texture pass uses: within 2e-7 of the formula everywhere in [0, 1]
// (measured on a grid 37 times finer than the table's, off its knots), exact at the knots,
// clamped beyond.
TEST(Color, TransferTableFollowsTheFunctionItTabulates) {
  const TransferTable table([](double x) { return SrgbToLinear(x); });
  double worst = 0.0;
  constexpr int kSteps = TransferTable::kSegments * 37;
  for (int k = 0; k <= kSteps; ++k) {
    const double x = double(k) / kSteps;
    worst = std::max(worst, std::fabs(table(x) - SrgbToLinear(x)));
  }
  EXPECT_LT(worst, 2e-7);
  for (int k = 0; k <= TransferTable::kSegments; k += 97)
    EXPECT_EQ(table(double(k) / TransferTable::kSegments),
              SrgbToLinear(double(k) / TransferTable::kSegments));
  EXPECT_EQ(table(-1.0), 0.0);
  EXPECT_EQ(table(2.0), 1.0);
  EXPECT_EQ(table(std::nan("")), 0.0);
  // A power law, as a texture that names its gamma is decoded.
  const TransferTable gamma([](double x) { return std::pow(x, 2.2); });
  for (double x = 0.0; x <= 1.0; x += 0.001) EXPECT_NEAR(gamma(x), std::pow(x, 2.2), 2e-7) << x;
}

}  // namespace
}  // namespace fm
