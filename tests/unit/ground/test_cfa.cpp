// The CFA generator reproduces Golombek's F_k(D) (FACTS §5) within Poisson counting noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ground/terrain/cfa.hpp"

namespace rg = rp::ground;

TEST(CfaModel, ClosedFormsAgreeWithDensity) {
  const rg::CfaModel m{0.1};
  EXPECT_DOUBLE_EQ(m.q(), 1.79 + 1.52);
  EXPECT_DOUBLE_EQ(m.cfa_at(0), 0.1);
  // dF/dD = -(pi D^2 / 4) n(D): check by a central difference.
  const double d = 0.7, h = 1e-5;
  const double dfdd = (m.cfa_at(d + h) - m.cfa_at(d - h)) / (2 * h);
  EXPECT_NEAR(-dfdd, 0.25 * M_PI * d * d * m.number_density(d), 1e-8);
  // rocks_per_m2 against a brute-force midpoint sum of n(D).
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) sum += m.number_density(0.1 + (i + 0.5) * 1.9 / n) * 1.9 / n;
  EXPECT_NEAR(m.rocks_per_m2(0.1, 2.0), sum, 1e-6 * sum);
}

// Over 300 m x 300 m the measured fraction of area in rocks >= D must match the model truncated
// to the drawn range [0.1, 2] m, F_k(max(D, 0.1)) - F_k(2), within 4 standard deviations of the
// Poisson counting noise (each rock adds its own area: compound Poisson). 4 sigma keeps a correct
// generator from failing by chance (p ~ 6e-5 per comparison) while still catching a wrong density:
// at D = 0.1 m, 4 sigma is 1.8-2.5% of F, far below the effect of e.g. a wrong q(k).
class CfaFit : public ::testing::TestWithParam<double> {};

TEST_P(CfaFit, ReproducesFk) {
  rg::RandomTerrainParams p;
  p.cfa = GetParam();
  p.seed = 2024;
  const double side = 300.0, area = side * side;
  const auto rocks = rg::place_rocks(p, 0, side, 0, side);
  const rg::CfaModel m{p.cfa};
  EXPECT_NEAR(static_cast<double>(rocks.size()), m.rocks_per_m2(0.1, 2.0) * area,
              4 * std::sqrt(m.rocks_per_m2(0.1, 2.0) * area));
  for (double d : {0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5}) {
    const double want = m.truncated_cfa_at(d, p.d_min_m, p.d_max_m);
    const double got = rg::measured_cfa(rocks, d, area);
    const double sigma = std::sqrt(m.measured_cfa_variance(d, p.d_min_m, p.d_max_m, area));
    std::printf("k=%.2f D=%.2f  F_k=%.5f  truncated=%.5f  measured=%.5f  (%+.2f sigma, %+.2f%%)\n",
                p.cfa, d, m.cfa_at(d), want, got, (got - want) / sigma, 100 * (got - want) / want);
    EXPECT_NEAR(got, want, 4 * sigma) << "k = " << p.cfa << ", D = " << d;
    // The truncation at 2 m changes F_k by at most F_k(2 m): < 0.13% absolute for k <= 0.2.
    EXPECT_LT(m.cfa_at(d) - want, 0.0013 + (d < 0.1 ? m.cfa_at(d) - m.cfa_at(0.1) : 0));
  }
}

INSTANTIATE_TEST_SUITE_P(GolombekK, CfaFit, ::testing::Values(0.05, 0.10, 0.20));
