// The generator is integer-only, so its stream is the same on every platform; these golden
// values come from an independent (Python) implementation of the published algorithms.
#include <gtest/gtest.h>

#include <cstdint>

#include "gw/seastate.h"

using namespace gw::sea;

// splitmix64 from state 0: reference outputs of Vigna's splitmix64.c.
TEST(Rng, Splitmix64Reference) {
  uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xe220a8397b1dcdafull);
  EXPECT_EQ(splitmix64(s), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(splitmix64(s), 0x06c45d188009454full);
}

// xoshiro256** seeded through splitmix64 as in Rng(seed, stream).
TEST(Rng, Xoshiro256StarStarGolden) {
  Rng a(42, 1);
  EXPECT_EQ(a.next(), 0xdc5b4121892e300aull);
  EXPECT_EQ(a.next(), 0xac2009e8623bb2cfull);
  EXPECT_EQ(a.next(), 0x530bff7201878278ull);
  Rng b(0, 0);
  EXPECT_EQ(b.next(), 0xc00d99ae749a57dcull);
  EXPECT_EQ(b.next(), 0xb87f2b0b5e3e14b8ull);
  EXPECT_EQ(b.next(), 0xa86a66933454b7f0ull);
}

TEST(Rng, UniformRangeAndMoments) {
  Rng r(7, 3);
  const int n = 200000;
  double sum = 0, sum2 = 0, mn = 1, mx = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, sum2 += u * u, mn = std::min(mn, u), mx = std::max(mx, u);
    const double v = r.uniform_pos();
    ASSERT_GT(v, 0.0);
    ASSERT_LE(v, 1.0);
  }
  // Mean 1/2 and variance 1/12 within 5 standard errors.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 5 * 0.0745 / std::sqrt(double(n)));
  EXPECT_LT(mn, 1e-4);
  EXPECT_GT(mx, 1 - 1e-4);
}

TEST(Rng, StreamsAndSeedsDiffer) {
  Rng a(5, 1), b(5, 2), c(6, 1);
  const uint64_t x = a.next(), y = b.next(), z = c.next();
  EXPECT_NE(x, y);
  EXPECT_NE(x, z);
  EXPECT_NE(y, z);
}
