// Dijkstra against a brute-force shortest path (Bellman-Ford relaxation to a fixed point).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "flight/ranking/cost_to_go.hpp"

namespace rp::flight {

namespace {
std::vector<double> brute_force(const std::vector<float>& cost, int n, double h, double base,
                                int goal) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(cost.size(), inf);
  if (std::isinf(cost[goal])) return d;
  d[goal] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int c = 0; c < n * n; ++c) {
      if (std::isinf(d[c])) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c % n + dx, y = c / n + dy;
          if ((!dx && !dy) || x < 0 || y < 0 || x >= n || y >= n) continue;
          const int nb = x + y * n;
          if (std::isinf(cost[nb])) continue;
          const double len = (dx && dy) ? std::sqrt(2.0) * h : h;
          const double v = d[c] + len * (base + 0.5 * (double(cost[c]) + cost[nb]));
          if (v < d[nb] - 1e-12) {
            d[nb] = v;
            changed = true;
          }
        }
    }
  }
  return d;
}
}  // namespace

TEST(CostToGo, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 5 + static_cast<int>(rng() % 8);
    std::vector<float> cost(n * n);
    for (float& c : cost) {
      const unsigned r = rng() % 100;
      c = r < 15 ? std::numeric_limits<float>::infinity() : static_cast<float>(r % 17);
    }
    const int goal = static_cast<int>(rng() % (n * n));
    cost[goal] = 1.0f;
    CostToGo ctg(n);
    const std::int32_t seed = goal;
    const double zero = 0.0;
    ctg.compute_grid(cost.data(), n, 1.0, 23.8, &seed, &zero, 1);
    const auto want = brute_force(cost, n, 1.0, 23.8, goal);
    for (int c = 0; c < n * n; ++c) {
      if (std::isinf(want[c])) {
        EXPECT_TRUE(std::isinf(ctg.values()[c])) << "trial " << trial << " cell " << c;
      } else {
        EXPECT_NEAR(ctg.values()[c], want[c], 1e-9) << "trial " << trial << " cell " << c;
      }
    }
  }
}

TEST(CostToGo, StraightLineOnFreeGround) {
  const int n = 10;
  std::vector<float> cost(n * n, 0.0f);
  CostToGo ctg(n);
  const std::int32_t seed = 0;
  const double zero = 0.0;
  ctg.compute_grid(cost.data(), n, 1.0, 2.0, &seed, &zero, 1);
  EXPECT_DOUBLE_EQ(ctg.at(9, 0), 18.0);
  EXPECT_NEAR(ctg.at(9, 9), 9 * std::sqrt(2.0) * 2.0, 1e-12);
  EXPECT_NEAR(ctg.at(9, 3), (3 * std::sqrt(2.0) + 6) * 2.0, 1e-12);
}

}  // namespace rp::flight
