// The rounding helpers of fm_base.h against the standard library's, which they stand in for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/fm_base.h"

namespace fm {
namespace {

// Values where rounding is easy to get wrong: halves, the doubles next to them, the edge of the
// whole doubles (2^52), beyond the range of a 64-bit integer, zeros, infinities.
std::vector<double> EdgeValues() {
  std::vector<double> v = {0.0,
                           0.5,
                           std::nextafter(0.5, 0.0),
                           std::nextafter(0.5, 1.0),
                           1.0,
                           std::nextafter(1.0, 0.0),
                           std::nextafter(1.0, 2.0),
                           1.5,
                           2.5,
                           1e-300,
                           0x1p52 - 0.5,
                           0x1p52 - 1.0,
                           std::nextafter(0x1p52, 0.0),
                           0x1p52,
                           0x1p52 + 1.0,
                           0x1p53,
                           0x1p63,
                           0x1p64,
                           1e300,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::infinity()};
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) v.push_back(-v[k]);
  return v;
}

void ExpectSameAsLibrary(double x) {
  // Equal as values: the helpers may give +0 where the library gives −0.
  EXPECT_EQ(FloorOf(x), std::floor(x)) << "floor of " << x;
  EXPECT_EQ(CeilOf(x), std::ceil(x)) << "ceil of " << x;
  EXPECT_EQ(RoundOf(x), std::round(x)) << "round of " << x;
}

TEST(Rounding, MatchesTheLibraryAtEdgeValues) {
  for (const double x : EdgeValues()) ExpectSameAsLibrary(x);
}

TEST(Rounding, MatchesTheLibraryOnRandomValuesOfEveryScale) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 60);
  for (int k = 0; k < 200000; ++k) {
    const double x = std::ldexp(mantissa(random), exponent(random));
    ExpectSameAsLibrary(x);
    ExpectSameAsLibrary(std::round(x) + 0.5);  // exact halves where representable
  }
}

TEST(Rounding, PassesNaNThrough) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(FloorOf(nan)));
  EXPECT_TRUE(std::isnan(CeilOf(nan)));
  EXPECT_TRUE(std::isnan(RoundOf(nan)));
}

}  // namespace
}  // namespace fm
