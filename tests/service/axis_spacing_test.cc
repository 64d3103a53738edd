// Linear spacing is the correctly rounded value of the exact rational
// start + j (stop - start) / (count - 1) (service.proto, Spacing), whatever
// -march or -ffp-contract the server was built with. The exact expansion of
// a few hundred values is checked against the server in
// tests/python/test_sweeps.py; here: the cases that tell the rule apart.
#include "service/axis_spacing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace swingplate::service {
namespace {

TEST(AxisSpacingTest, LinearIsTheCorrectlyRoundedExactValue) {
  // linear(0.01, 0.2, 100) (issue 11): j = 69 rounds like one fused rounding
  // of f (stop - start) + start, j = 75 like two roundings; the exact value
  // decides, so a build with or without FMA gives the same double.
  EXPECT_EQ(LinearSpacingValue(0.01, 0.2, 100, 69), 0x1.23af523af523bp-3);
  EXPECT_EQ(LinearSpacingValue(0.01, 0.2, 100, 75), 0x1.3b4493b4493b5p-3);
  EXPECT_EQ(LinearSpacingValue(0.01, 0.2, 100, 0), 0.01);
  EXPECT_EQ(LinearSpacingValue(0.01, 0.2, 100, 99), 0.2);  // stop exactly
  EXPECT_EQ(LinearSpacingValue(0.01, 0.2, 1, 0), 0.01);    // count 1: start
  // Exact values come out exactly, across zero too.
  EXPECT_EQ(LinearSpacingValue(-1, 1, 3, 1), 0.0);
  EXPECT_EQ(LinearSpacingValue(-0.3, 0.3, 5, 2), 0.0);
  EXPECT_EQ(LinearSpacingValue(1e8, 2e8, 5, 3), 1.75e8);
  EXPECT_EQ(LinearSpacingValue(-1e308, 1e308, 3, 1), 0.0);  // no overflow
}

TEST(AxisSpacingTest, TiesRoundToEven) {
  const double u = 0x1p-52;  // ulp of 1
  // Midway between 1 (even) and 1 + u (odd): 1.
  EXPECT_EQ(LinearSpacingValue(1, 1 + u, 3, 1), 1.0);
  // Midway between 1 + u (odd) and 1 + 2u (even): 1 + 2u.
  EXPECT_EQ(LinearSpacingValue(1 + u, 1 + 2 * u, 3, 1), 1 + 2 * u);
  // Subnormal ends: 3 x 2^-1074 / 2 is a tie between 1 and 2 (even) units.
  EXPECT_EQ(LinearSpacingValue(0, 3 * 0x1p-1074, 3, 1), 2 * 0x1p-1074);
}

TEST(AxisSpacingTest, MonotoneOnAHugeAxis) {
  const uint64_t n = 4'294'967'295u;
  double previous = -INFINITY;
  for (uint64_t j = 0; j < n; j += n / 997) {
    const double v = LinearSpacingValue(1e8, 2e8, n, j);
    EXPECT_GE(v, previous) << j;
    previous = v;
  }
  EXPECT_LT(LinearSpacingValue(1e8, 2e8, n, n - 2), 2e8);
  EXPECT_EQ(LinearSpacingValue(1e8, 2e8, n, n - 1), 2e8);
  const double big = LinearSpacingValue(1e308, 1.7e308, n, n / 2);
  EXPECT_TRUE(std::isfinite(big) && big > 1e308 && big < 1.7e308) << big;
}

TEST(AxisSpacingTest, LogSpacingEnds) {
  EXPECT_EQ(LogSpacingValue(1e8, 8e8, 4, 0), 1e8);
  EXPECT_EQ(LogSpacingValue(1e8, 8e8, 4, 3), 8e8);
  EXPECT_NEAR(LogSpacingValue(1e8, 8e8, 4, 1), 2e8, 1e-6);
}

}  // namespace
}  // namespace swingplate::service
