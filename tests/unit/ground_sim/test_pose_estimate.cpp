// Pose estimate: exact without drift, drift that grows as modelled, repeatable.
#include <gtest/gtest.h>

#include <cmath>

#include "ground/sensors/pose_estimate.hpp"

namespace rg = rp::ground;

TEST(PoseEstimate, PerfectOdometryFollowsTheTruth) {
  rg::PoseEstimator e(rg::PoseEstimateParams::perfect(), 1);
  e.reset({1, 2, 0.3}, 0.1);
  rg::Pose2 p{1, 2, 0.3};
  for (int i = 0; i < 200; ++i) {
    p.heading_rad += 0.01;
    p.x_m += 0.05 * std::cos(p.heading_rad);
    p.y_m += 0.05 * std::sin(p.heading_rad);
    e.update(p, 0.1 + 0.001 * i);
  }
  EXPECT_NEAR(e.estimate().pose.x_m, p.x_m, 1e-9);
  EXPECT_NEAR(e.estimate().pose.y_m, p.y_m, 1e-9);
  EXPECT_NEAR(std::remainder(e.estimate().pose.heading_rad - p.heading_rad, 2 * M_PI), 0, 1e-12);
  EXPECT_NEAR(e.estimate().z_m, 0.1 + 0.199, 1e-12);
  EXPECT_NEAR(e.estimate().distance_m, 10.0, 1e-9);
}

TEST(PoseEstimate, AlongTrackDriftMatchesTheModel) {
  // 20 m straight in 0.25 m steps: along-track error = scale error * 20 m + a walk of
  // sigma_w * sqrt(20 m): sd = hypot(0.01 * 20, 0.01 * sqrt(20)) = 0.2049 m. 400 seeds give the
  // sd within ~3.5 % (1 sigma); the tolerance is 12 %.
  rg::PoseEstimateParams p;
  p.heading_walk_deg_per_sqrt_m = 0;  // keep the along-track error linear
  double s2 = 0;
  const int runs = 400;
  for (int seed = 1; seed <= runs; ++seed) {
    rg::PoseEstimator e(p, seed);
    e.reset({0, 0, 0});
    for (int i = 1; i <= 80; ++i) e.update({0.25 * i, 0, 0}, 0);
    const double err = e.estimate().pose.x_m - 20.0;
    s2 += err * err;
  }
  EXPECT_NEAR(std::sqrt(s2 / runs), std::hypot(0.2, 0.01 * std::sqrt(20.0)), 0.12 * 0.2049);
}

TEST(PoseEstimate, SameSeedSameEstimate) {
  auto run = [](std::uint64_t seed) {
    rg::PoseEstimator e({}, seed);
    e.reset({0, 0, 0});
    for (int i = 1; i <= 40; ++i) e.update({0.25 * i, 0.01 * i, 0.002 * i}, 0.0);
    return e.estimate().pose;
  };
  EXPECT_EQ(run(3).x_m, run(3).x_m);
  EXPECT_EQ(run(3).heading_rad, run(3).heading_rad);
  EXPECT_NE(run(3).x_m, run(4).x_m);
}
