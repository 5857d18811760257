// ACE against hand-computed cases (FACTS §2-3 geometry).
#include <gtest/gtest.h>

#include <cmath>

#include "flight/ace/ace.hpp"
#include "flight/math/fmath.hpp"
#include "map_fixture.hpp"

namespace rp::flight {

namespace {
const double kDeg = fm::kPi / 180.0;
const RoverGeometry kRover;

AceResult ace_on(const test::HeightFn& h, AceParams p = {}, Pose2 pose = {}) {
  Heightmap map(MapParams{});
  test::fill(map, h);
  return Ace(p, kRover).evaluate(map, pose);
}
}  // namespace

TEST(SideKinematics, NominalHeightsGiveTheNominalLinkage) {
  const SideKinematics k(kRover);
  const double r = kRover.wheel_radius_m;
  const SideState s = k.solve(r, r, r);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.rocker_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.bogie_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.pivot_z_m, kRover.rocker_pivot_z_m, 1e-12);
  EXPECT_NEAR(s.pivot_x_m, kRover.rocker_pivot_x_m, 1e-12);
}

TEST(SideKinematics, RigidlyRotatedHeightsGiveThatPitch) {
  // Axle heights of the whole side rotated by 12 deg about the origin: the linkage must come out
  // undeflected and pitched by exactly 12 deg.
  const SideKinematics k(kRover);
  const double th = 12 * kDeg, r = kRover.wheel_radius_m;
  auto z = [&](double x) { return x * fm::sin(th) + r * fm::cos(th); };
  const SideState s = k.solve(z(kRover.front_x_m), z(kRover.middle_x_m), z(kRover.rear_x_m));
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.rocker_rad, th, 1e-12);
  EXPECT_NEAR(s.bogie_rad, 0.0, 1e-12);
  const double px = kRover.rocker_pivot_x_m, pz = kRover.rocker_pivot_z_m;
  EXPECT_NEAR(s.pivot_z_m, px * fm::sin(th) + pz * fm::cos(th), 1e-12);
}

TEST(SideKinematics, MiddleWheelOnAStepByHand) {
  // Middle wheel up h = 0.20 m, front and rear on flat ground.
  const SideKinematics k(kRover);
  const double h = 0.20, r = kRover.wheel_radius_m;
  const SideState s = k.solve(r, r + h, r);
  ASSERT_TRUE(s.valid);
  // Bogie: rear → middle axle is 1.075 m long; it tips up by asin(h / 1.075).
  const double beta = fm::asin(h / 1.075);
  // Its pivot (0.625 m ahead of, 0.4005 m above the rear axle) rotates with it.
  const double bz = r + 0.625 * fm::sin(beta) + 0.4005 * fm::cos(beta);
  // Rocker: bogie pivot → front axle, 1.6833 m nominally at atan2(-0.4005, 1.635).
  const double lr = std::sqrt((1.635) * (1.635) + (0.4005) * (0.4005));
  const double rocker = fm::asin((r - bz) / lr) - fm::atan2(-0.4005, 1.635);
  EXPECT_NEAR(beta / kDeg, 10.7222, 1e-3);  // the numbers, for a reader checking by hand
  EXPECT_NEAR(rocker / kDeg, -3.8646, 1e-3);
  EXPECT_NEAR(s.rocker_rad, rocker, 1e-12);
  EXPECT_NEAR(s.bogie_rad, beta - rocker, 1e-12);
}

TEST(SideKinematics, UnreachableHeightsAreInvalid) {
  const SideKinematics k(kRover);
  EXPECT_FALSE(k.solve(0.26, 1.5, 0.26).valid);  // middle 1.24 m above rear: beyond the bogie
}

TEST(Ace, FlatGroundIsSafeWithZeroTilt) {
  AceParams p;
  p.perception_margin_m = 0.0;
  const AceResult r = ace_on([](double, double) { return 0.0; }, p);
  ASSERT_TRUE(r.feasible()) << to_string(r.verdict);
  EXPECT_EQ(r.tilt_max_deg, 0.0);
  EXPECT_EQ(r.roll_max_deg, 0.0);
  EXPECT_EQ(r.pitch_max_deg, 0.0);
  EXPECT_EQ(r.rocker_max_deg, 0.0);
  EXPECT_EQ(r.wheel_drop_max_m, 0.0);
  EXPECT_NEAR(r.clearance_min_m, kRover.belly_clearance_m, 1e-6);
}

TEST(Ace, PerceptionMarginWidensTheBoundsConservatively) {
  const AceResult r = ace_on([](double, double) { return 0.0; });
  ASSERT_TRUE(r.feasible());
  EXPECT_GT(r.tilt_max_deg, 0.0);
  EXPECT_LT(r.tilt_max_deg, 3.0);
  EXPECT_LT(r.clearance_min_m, kRover.belly_clearance_m);
  EXPECT_GT(r.clearance_min_m, kRover.belly_clearance_m - 0.1);
}

TEST(Ace, PlaneOfKnownSlopeBoundsTiltFromAbove) {
  for (double deg : {5.0, 10.0, 20.0}) {
    AceParams p;
    p.perception_margin_m = 0.0;
    const double g = fm::tan(deg * kDeg);
    const AceResult pitch = ace_on([&](double x, double) { return g * x; }, p);
    ASSERT_TRUE(pitch.feasible()) << deg;
    // Conservative: at least the slope; the boxes' height spread adds a little, never much.
    EXPECT_GE(pitch.pitch_max_deg, deg - 1e-9);
    // Each wheel's resting height is known only within its box (0.30·tan(slope) on a plane), so
    // the corner combinations pitch beyond the plane: about 1.3 times the slope (docs/ace.md).
    EXPECT_LT(pitch.pitch_max_deg, 1.35 * deg + 1.5);
    EXPECT_GE(pitch.tilt_max_deg, deg - 1e-9);
    const AceResult roll = ace_on([&](double, double y) { return g * y; }, p);
    ASSERT_TRUE(roll.feasible()) << deg;
    EXPECT_GE(roll.roll_max_deg, deg - 1e-9);
    EXPECT_LT(roll.roll_max_deg, 1.35 * deg + 1.5);
    EXPECT_GE(roll.tilt_max_deg, roll.roll_max_deg);
  }
}

TEST(Ace, UniformlyRaisedSideGivesTheRollComputedByHand) {
  // Left side 0.1 m higher than the right: each side's linkage is undeflected, the pivots differ
  // by 0.1 m across the mean wheel track 2·(2·1.0625 + 1.1845)/3 = 2.2067 m: roll = 2.595 deg.
  AceParams p;
  p.perception_margin_m = 0.0;
  const AceResult r = ace_on([](double, double y) { return y > 0 ? 0.1 : 0.0; }, p);
  ASSERT_TRUE(r.feasible());
  // Heights are stored as floats: 0.1f differs from 0.1 by 1.5e-9 m.
  const double track = 2.0 * (2 * 1.0625 + 1.1845) / 3.0;
  EXPECT_NEAR(r.roll_max_deg, fm::atan(0.1 / track) / kDeg, 1e-6);
  EXPECT_NEAR(r.roll_max_deg, 2.5951, 1e-3);
  EXPECT_NEAR(r.pitch_max_deg, 0.0, 1e-9);
  EXPECT_NEAR(r.rocker_max_deg, 0.0, 1e-9);
}

TEST(Ace, StepUnderOneWheelBoundsContainTheHandComputedState) {
  // A 0.20 m block under the left middle wheel only.
  AceParams p;
  p.perception_margin_m = 0.0;
  const double h = 0.20;
  const AceResult r = ace_on(
      [&](double x, double y) { return (std::fabs(x) < 0.6 && y > 0.5 && y < 1.8) ? h : 0.0; }, p);
  ASSERT_TRUE(r.feasible()) << to_string(r.verdict);
  const SideKinematics k(kRover);
  const double rr = kRover.wheel_radius_m;
  const SideState up = k.solve(rr, rr + h, rr);
  EXPECT_GE(r.bogie_max_deg + 1e-9, std::fabs(up.bogie_rad) / kDeg);
  EXPECT_GE(r.rocker_max_deg + 1e-9, 0.5 * std::fabs(up.rocker_rad) / kDeg);
  EXPECT_NEAR(r.wheel_drop_max_m, 0.0, 1e-6);  // the block covers the whole wheel box (margin 0)
  EXPECT_GT(r.bogie_max_deg, 10.0);
}

TEST(Ace, RockTallerThanTheClearanceUnderTheBellyIsInfeasible) {
  // A 0.4 m rock between the wheels under the belly (clearance 0.60 - 0.40 < 0.25 m limit).
  const AceResult r = ace_on([](double x, double y) {
    return (std::fabs(x - 0.05) < 0.25 && std::fabs(y) < 0.25) ? 0.40 : 0.0;
  });
  EXPECT_FALSE(r.feasible());
  EXPECT_EQ(r.verdict, AceVerdict::kClearance);
  EXPECT_TRUE(std::isinf(r.cost));
  // A low one passes.
  const AceResult low = ace_on([](double x, double y) {
    return (std::fabs(x - 0.05) < 0.25 && std::fabs(y) < 0.25) ? 0.20 : 0.0;
  });
  EXPECT_TRUE(low.feasible());
  EXPECT_NEAR(low.clearance_min_m, 0.60 - 0.20 - 2 * 0.015, 0.05);
}

TEST(Ace, StepBeyondTheWheelDropLimitIsInfeasible) {
  const AceResult r = ace_on([](double x, double) { return x > kRover.front_x_m ? 0.40 : 0.0; });
  EXPECT_EQ(r.verdict, AceVerdict::kWheelDrop);
  const AceResult ok = ace_on([](double x, double) { return x > kRover.front_x_m ? 0.10 : 0.0; });
  EXPECT_TRUE(ok.feasible()) << to_string(ok.verdict);
}

TEST(Ace, UnmappedGroundUnderTheWheelsIsInfeasible) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  EXPECT_EQ(Ace(AceParams{}, kRover).evaluate(map, Pose2{}).verdict, AceVerdict::kUnknownTerrain);
}

TEST(Ace, SteepSlopeViolatesTheTiltLimit) {
  // 31 deg: the wheel boxes' height range (0.825·tan 31° = 0.50 m) alone already fails the
  // wheel-drop limit, so lift that limit to see the tilt check on its own.
  AceParams p;
  p.max_wheel_drop_m = 1.0;
  const double g = fm::tan(31 * kDeg);
  EXPECT_EQ(ace_on([&](double x, double) { return g * x; }, p).verdict, AceVerdict::kTilt);
  EXPECT_EQ(ace_on([&](double x, double) { return g * x; }).verdict, AceVerdict::kWheelDrop);
}

TEST(Ace, CostGrowsTowardTheLimits) {
  const AceResult flat = ace_on([](double, double) { return 0.0; });
  const double g = fm::tan(15 * kDeg);
  const AceResult slope = ace_on([&](double x, double) { return g * x; });
  ASSERT_TRUE(flat.feasible() && slope.feasible());
  EXPECT_GT(slope.cost, flat.cost);
}

}  // namespace rp::flight
