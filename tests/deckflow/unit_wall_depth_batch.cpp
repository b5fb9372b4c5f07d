// wall_depth_n (the boundary faces' batched wall-face depth) gives wall_depth's value bit for
// bit, so batching the faces changes no result: random deck states, still and dry water, states
// leaving the wall (rarefaction, dry wall) and hitting it (shock, Newton iteration).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "gw/deckflow/riemann.h"

using namespace gw::deckflow;

TEST(WallDepthBatch, BitIdenticalToScalar) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> ul(-1.0, 1.0);
  for (int n : {1, 7, 8, 9, 300, 1001}) {
    const size_t N = size_t(n);
    std::vector<double> h(N), un(N), g(N), hs(N, -1.0);
    for (int k = 0; k < n; ++k) {
      const int kind = k % 6;
      h[size_t(k)] = kind == 0 ? 0.0 : std::pow(10.0, 3.0 * ul(rng) - 1.0);  // 1e-4 .. 100 m
      un[size_t(k)] = kind == 1 ? 0.0 : kind == 2 ? -20.0 * std::abs(ul(rng)) : 20.0 * ul(rng) * std::abs(ul(rng));
      g[size_t(k)] = kind == 3 ? 0.4905 : 9.81 * (1.0 + 0.8 * ul(rng));
    }
    wall_depth_n(n, h.data(), un.data(), g.data(), hs.data());
    int differ = 0;
    for (int k = 0; k < n; ++k) {
      const double r = wall_depth(h[size_t(k)], un[size_t(k)], g[size_t(k)]);
      if (std::memcmp(&r, &hs[size_t(k)], sizeof r) != 0) {
        ++differ;
        ADD_FAILURE() << "state " << k << ": h " << h[size_t(k)] << " un " << un[size_t(k)] << " g " << g[size_t(k)]
                      << ": scalar " << r << ", batch " << hs[size_t(k)];
      }
    }
    EXPECT_EQ(differ, 0) << "n = " << n;
  }
}
