// The sRGB transfer functions (IEC 61966-2-1): published values, and each the other's inverse.
#include "core/color.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fm
