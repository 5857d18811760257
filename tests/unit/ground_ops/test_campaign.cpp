// Campaign statistics: the paper's class predicate, the terrain weights and the Wilson interval,
// against hand-computed values (docs/validation.md, "Terrain weights").
#include <gtest/gtest.h>

#include <cmath>

#include "ground/ops/campaign_file.hpp"

namespace rg = rp::ground;

TEST(Campaign, PaperClassesSplitAtCfa7PercentAndSlope15Deg) {
  rg::CampaignClass complex, benign, any;
  complex.paper_class = "complex";
  benign.paper_class = "benign";
  EXPECT_TRUE(rg::in_paper_class(complex, 0.08, 0.0));   // CFA above 7 %
  EXPECT_TRUE(rg::in_paper_class(complex, 0.02, 16.0));  // slope above 15 deg
  EXPECT_FALSE(rg::in_paper_class(complex, 0.07, 15.0));
  EXPECT_TRUE(rg::in_paper_class(benign, 0.07, 15.0));
  EXPECT_FALSE(rg::in_paper_class(benign, 0.05, 15.5));
  EXPECT_TRUE(rg::in_paper_class(any, 0.3, 30.0));
}

TEST(Campaign, WeightsFallOffBeyondTheBenignLimits) {
  rg::CampaignClass c;  // cfa_scale 0.05, slope_scale_deg 5
  EXPECT_DOUBLE_EQ(rg::terrain_weight(c, 0.05, 10.0), 1.0);
  EXPECT_NEAR(rg::terrain_weight(c, 0.12, 10.0), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(rg::terrain_weight(c, 0.05, 25.0), std::exp(-2.0), 1e-12);
  EXPECT_NEAR(rg::terrain_weight(c, 0.17, 20.0), std::exp(-3.0), 1e-12);
}

TEST(Campaign, WilsonIntervalByHand) {
  // p = 0 of n = 40: [0, z^2 / (n + z^2)] = [0, 3.8415 / 43.8415] = [0, 0.08762].
  const auto none = rg::wilson95(0.0, 40);
  EXPECT_DOUBLE_EQ(none.first, 0.0);
  EXPECT_NEAR(none.second, 0.087622, 1e-6);
  // p = 1 mirrors it.
  const auto all = rg::wilson95(1.0, 40);
  EXPECT_NEAR(all.first, 1.0 - 0.087622, 1e-6);
  EXPECT_DOUBLE_EQ(all.second, 1.0);
  // p = 0.7, n = 40: centre (0.7 + 1.9208/40) / 1.09604 = 0.68248, half width
  // 1.96·sqrt(0.21/40 + 0.96040/1600) / 1.09604 = 0.13678.
  const auto mid = rg::wilson95(0.7, 40);
  EXPECT_NEAR(mid.first, 0.68248 - 0.13678, 2e-5);
  EXPECT_NEAR(mid.second, 0.68248 + 0.13678, 2e-5);
  const auto empty = rg::wilson95(0.5, 0);
  EXPECT_EQ(empty.first, 0.0);
  EXPECT_EQ(empty.second, 1.0);
}
