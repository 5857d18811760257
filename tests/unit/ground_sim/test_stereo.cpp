// NavCam stereo: noise model on a known plane, occlusion behind a rock, frames and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ground/sensors/stereo.hpp"
#include "ground/terrain/terrain.hpp"
#include "sim_test_util.hpp"

namespace rg = rp::ground;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

rg::StereoParams noiseless() {
  rg::StereoParams p;
  p.disparity_sigma_px = 0;
  return p;
}

}  // namespace

TEST(Stereo, DepthSigmaFollowsFactsFormula) {
  // sigma_Z = Z^2 sigma_d / (f b); f = 400 px / 96 deg = 238.73 px.
  const rg::StereoParams p;
  const double f = 400 / (96 * kDeg);
  EXPECT_NEAR(p.focal_px(), f, 1e-9);
  EXPECT_NEAR(p.depth_sigma_m(5.0), 25 * 0.32 / (f * 0.424), 1e-12);  // 0.0790 m
  EXPECT_NEAR(p.depth_sigma_m(5.0), 0.07904, 1e-4);
}

TEST(Stereo, NoiselessFlatGroundIsExactAndAbout100kPoints) {
  const rg::HeightGrid g = rg::make_terrain("flat", {-15, 15, -15, 15, 0.05});
  const rg::StereoCamera cam(noiseless());
  const rg::StereoFrame f = cam.capture(g, rg::test::flat_state({0, 0, 0}), 0);
  EXPECT_GT(f.points.size(), 90000u);
  EXPECT_LT(f.points.size(), 110000u);
  EXPECT_EQ(f.rays, 400 * 304);
  EXPECT_EQ(f.occluded_right, 0);
  double min_x = 1e9;
  for (const auto& q : f.points) {
    ASSERT_NEAR(q.z, 0.0, 1e-5);
    const double r = std::hypot(q.x - 0.70, q.y - 0.212);  // from the left camera
    ASSERT_LE(std::hypot(r, 1.83), 12.0 + 1e-3);
    if (std::fabs(q.y - 0.212) < 0.05) min_x = std::min(min_x, double(q.x));
  }
  // The lowest row of the centre column looks 35 + 36.4 deg down (151.5 px of 4.19 mrad below
  // the axis): 1.83 / tan(71.4 deg) = 0.62 m ahead of the mast. (The bottom corners look sideways
  // and see the ground nearer.)
  EXPECT_NEAR(min_x, 0.70 + 1.83 / std::tan((35 + 151.5 * 0.0041888 / kDeg) * kDeg), 0.01);
}

TEST(Stereo, FlatPlaneHeightRecoveredWithinTheNoiseModel) {
  // Level ground at 0.4 m, the rover resting on it: each point's height error scaled by its
  // predicted sigma (sigma_Z of FACTS §4 projected on the vertical) should be N(0, 1).
  const rg::HeightGrid g = rg::make_terrain("step:0.4@-100", {-15, 15, -15, 15, 0.05});
  rg::SettledState rover = rg::test::flat_state({1.0, -2.0, 0.4});
  rover.z_m = 0.4;
  const rg::StereoFrame f = rg::StereoCamera(rg::StereoParams{}, 11).capture(g, rover, 3);
  ASSERT_GT(f.points.size(), 80000u);
  double sum = 0, sum2 = 0, worst = 0;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    const double r = (f.points[i].z - 0.4) / f.sigma_z_m[i];
    sum += r, sum2 += r * r, worst = std::max(worst, std::fabs(r));
  }
  const double n = static_cast<double>(f.points.size());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(n));  // four standard errors
  EXPECT_NEAR(sd, 1.0, 0.01);                  // ~100k samples: sd known to ~0.2 %
  EXPECT_LT(worst, 6.0);
}

TEST(Stereo, TiltedPlaneSeenFromTheSettledAttitude) {
  // Settled on a 10 deg plane (nose up, z on the plane), heading 0.2 rad: without noise every
  // point lies on the plane, which checks the attitude and altitude applied to the cameras; with
  // noise the mean height residual stays within a few millimetres.
  const double slope = 10 * kDeg;
  const rg::HeightGrid g = rg::make_terrain("plane:10", {-5, 25, -15, 15, 0.05});
  const rg::SettledState rover = rg::test::plane_settle(slope)({2.0, 1.0, 0.2});
  const double c = std::cos(0.2), s = std::sin(0.2);
  auto residuals = [&](const rg::StereoParams& p, double* mean) {
    const rg::StereoFrame f = rg::StereoCamera(p, 11).capture(g, rover, 3);
    double sum = 0, worst = 0;
    for (const auto& q : f.points) {
      const double wx = 2.0 + c * q.x - s * q.y;  // back to the world
      const double r = q.z - std::tan(slope) * wx;
      sum += r, worst = std::max(worst, std::fabs(r));
    }
    *mean = sum / f.points.size();
    return worst;
  };
  double mean = 0;
  EXPECT_LT(residuals(noiseless(), &mean), 1e-4);
  residuals(rg::StereoParams{}, &mean);
  EXPECT_LT(std::fabs(mean), 0.005);
}

TEST(Stereo, TheRegionBehindARockIsEmpty) {
  // A 1 m rock, 0.5 m high, 4 m ahead. From the left camera (x 0.70, height 1.83) the sight line
  // over its top (x 4, 0.5 m) reaches the ground at x = 0.70 + 1.83 * 3.30 / 1.33 = 5.24 m, so
  // ground just behind the rock, x in [4.55, 5.1] m on its centre line, is hidden.
  const rg::HeightGrid g = rg::make_terrain("rock:1.0@4,0.2", {-15, 15, -15, 15, 0.05});
  const rg::StereoCamera cam(noiseless());
  const rg::StereoFrame f = cam.capture(g, rg::test::flat_state({0, 0, 0}), 0);
  int behind = 0, beside = 0, on_rock = 0;
  for (const auto& q : f.points) {
    const bool band = q.x > 4.55 && q.x < 5.1;
    if (band && std::fabs(q.y - 0.2) < 0.15) ++behind;
    if (band && std::fabs(q.y - 0.2) > 1.0 && std::fabs(q.y - 0.2) < 1.3) ++beside;
    if (std::hypot(q.x - 4.0, q.y - 0.2) < 0.4 && q.z > 0.2) ++on_rock;
  }
  EXPECT_EQ(behind, 0);
  EXPECT_GT(beside, 50);   // the same band off the rock's shadow is densely covered
  EXPECT_GT(on_rock, 50);  // and the rock's face is seen
}

TEST(Stereo, TheRightCameraAloneCanHideAPoint) {
  const rg::HeightGrid g = rg::make_terrain("rock:1.0@4,0.2", {-15, 15, -15, 15, 0.05});
  rg::StereoParams one = noiseless();
  one.both_views = false;
  const auto a = rg::StereoCamera(noiseless()).capture(g, rg::test::flat_state({0, 0, 0}), 0);
  const auto b = rg::StereoCamera(one).capture(g, rg::test::flat_state({0, 0, 0}), 0);
  EXPECT_GT(a.occluded_right, 0);
  EXPECT_EQ(b.points.size(), a.points.size() + a.occluded_right);
}

TEST(Stereo, PointsAreInTheRoverLevelFrame) {
  // Rover at (5, -3) facing +y on flat ground raised 0.25 m: points lie ahead (x > 0), heights
  // 0.25.
  const rg::HeightGrid g = rg::make_terrain("step:0.25@-100", {-15, 25, -20, 20, 0.05});
  rg::SettledState st = rg::test::flat_state({5, -3, 90 * kDeg});
  st.z_m = 0.25;
  const auto f = rg::StereoCamera(noiseless()).capture(g, st, 0);
  ASSERT_GT(f.points.size(), 50000u);
  for (const auto& q : f.points) {
    ASSERT_GT(q.x, 0.5f);
    ASSERT_NEAR(q.z, 0.25, 1e-5);
  }
}

TEST(Stereo, FramesAreRepeatableAndIndependent) {
  const rg::HeightGrid g =
      rg::make_terrain("random:cfa=0.1,slope=5,seed=2", {-15, 15, -15, 15, 0.05});
  const rg::StereoCamera cam({}, 5);
  const auto st = rg::test::flat_state({0, 0, 0});
  const auto a = cam.capture(g, st, 1), b = cam.capture(g, st, 1), c = cam.capture(g, st, 2);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    ASSERT_EQ(a.points[i].x, b.points[i].x);
    ASSERT_EQ(a.points[i].z, b.points[i].z);
  }
  ASSERT_EQ(a.points.size(), c.points.size());  // same geometry, different noise
  EXPECT_NE(a.points[100].z, c.points[100].z);
}

TEST(Stereo, PlaneWalkSeesWhatThePerRayMarchSees) {
  // Complex terrain (CFA 15 %, 12 deg): the rays walked in vertical planes a pixel apart (the
  // default) against every ray marched on its own along its exact direction (azimuth_bin_px 0).
  // Noiseless points of both lie on the terrain, and both see the same ground: point counts and
  // the points hidden from the right camera agree closely; a ray turns by at most half a pixel
  // (4.19 mrad / 2), so its point moves by about that times its range.
  const rg::HeightGrid g =
      rg::make_terrain("random:cfa=0.15,slope=12,seed=5", {-15, 15, -15, 15, 0.05});
  rg::SettledState st = rg::test::flat_state({0, 0, 0});
  st.z_m = g.height_m(0, 0);
  rg::StereoParams exact = noiseless();
  exact.azimuth_bin_px = 0;
  const auto a = rg::StereoCamera(noiseless()).capture(g, st, 0);
  const auto b = rg::StereoCamera(exact).capture(g, st, 0);
  ASSERT_GT(b.points.size(), 80000u);
  const double n_a = static_cast<double>(a.points.size()),
               n_b = static_cast<double>(b.points.size());
  EXPECT_LT(std::fabs(n_a - n_b) / n_b, 0.005);
  EXPECT_EQ(a.rays, b.rays);
  EXPECT_LT(std::abs(a.sky + a.out_of_range - b.sky - b.out_of_range), 0.005 * b.rays);
  EXPECT_GT(a.occluded_right, 0);
  EXPECT_LT(std::abs(a.occluded_right - b.occluded_right), 0.5 * b.occluded_right + 20);
  // On the terrain: the level frame is the world frame here (heading 0 at the origin).
  auto worst_of = [&](const rg::StereoFrame& f) {
    double w = 0;
    for (const auto& q : f.points) w = std::max(w, std::fabs(q.z - g.height_m(q.x, q.y)));
    return w;
  };
  const double worst = worst_of(a), worst_exact = worst_of(b);
  EXPECT_LT(worst, 1e-3);  // the bracket's secant step (4 halvings; the per-ray march has 8)
  EXPECT_LT(worst_exact, 1e-4);
  // Pixel by pixel, where both see the ground: within 1.5 half-pixels times the range (+1 cm) of
  // the exact ray's point (the half pixel sideways, and the range it changes on sloped ground).
  std::size_t j = 0, compared = 0, farther = 0;
  const double half_px = 0.5 * rg::StereoParams{}.ifov_rad();
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    while (j < b.points.size() && b.pixel[j] < a.pixel[i]) ++j;
    if (j == b.points.size() || b.pixel[j] != a.pixel[i]) continue;
    const auto &p = a.points[i], &q = b.points[j];
    const double range = std::hypot(q.x - 0.70, q.y - 0.212, q.z - st.z_m - 1.83);
    ++compared;
    if (std::hypot(p.x - q.x, p.y - q.y, p.z - q.z) > 1.5 * half_px * range + 0.01) ++farther;
  }
  EXPECT_GT(compared, 0.99 * n_b);
  // The rest: grazing rays whose bin's plane meets a rock edge the exact ray just misses (or
  // the reverse), a jump in range between neighbours.
  EXPECT_LT(farther, 0.01 * compared);
  std::printf(
      "[ measured ] points %zu vs %zu exact, occluded_right %d vs %d, sky+range %d vs %d, "
      "max |z - terrain| %.2e vs %.2e m, %zu of %zu pixels farther than 1.5 half-pixels\n",
      a.points.size(), b.points.size(), a.occluded_right, b.occluded_right, a.sky + a.out_of_range,
      b.sky + b.out_of_range, worst, worst_exact, farther, compared);
}
