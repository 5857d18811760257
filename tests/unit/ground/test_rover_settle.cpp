// Rocker-bogie settling pinned to hand-computed cases (FACTS §3 geometry).
#include <gtest/gtest.h>

#include <cmath>

#include "ground/rover/settle.hpp"
#include "ground/terrain/terrain.hpp"

namespace rg = rp::ground;
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

rg::TerrainExtent extent() {
  rg::TerrainExtent e;
  e.x_min_m = -6, e.x_max_m = 6, e.y_min_m = -6, e.y_max_m = 6, e.res_m = 0.05;
  return e;
}

void expect_all_in_contact(const rg::SettledState& s) {
  for (int w = 0; w < rg::kWheels; ++w) {
    EXPECT_TRUE(s.in_contact[w]) << rg::wheel_name(w) << " gap " << s.gap_m[w];
  }
}

// Every field bit for bit (exact comparisons on purpose).
void expect_same_state(const rg::SettledState& a, const rg::SettledState& b, int i) {
  EXPECT_EQ(a.z_m, b.z_m) << i;
  EXPECT_EQ(a.roll_rad, b.roll_rad) << i;
  EXPECT_EQ(a.pitch_rad, b.pitch_rad) << i;
  EXPECT_EQ(a.tilt_rad, b.tilt_rad) << i;
  EXPECT_EQ(a.rocker_diff_rad, b.rocker_diff_rad) << i;
  EXPECT_EQ(a.bogie_left_rad, b.bogie_left_rad) << i;
  EXPECT_EQ(a.bogie_right_rad, b.bogie_right_rad) << i;
  EXPECT_EQ(a.belly_clearance_m, b.belly_clearance_m) << i;
  EXPECT_EQ(a.iterations, b.iterations) << i;
  for (int w = 0; w < rg::kWheels; ++w) {
    EXPECT_EQ(a.axle_m[w].x, b.axle_m[w].x) << i;
    EXPECT_EQ(a.axle_m[w].z, b.axle_m[w].z) << i;
    EXPECT_EQ(a.contact_m[w].x, b.contact_m[w].x) << i;
    EXPECT_EQ(a.contact_m[w].y, b.contact_m[w].y) << i;
    EXPECT_EQ(a.contact_m[w].z, b.contact_m[w].z) << i;
    EXPECT_EQ(a.gap_m[w], b.gap_m[w]) << i;
    EXPECT_EQ(a.in_contact[w], b.in_contact[w]) << i;
    EXPECT_EQ(a.wheel_drop_m[w], b.wheel_drop_m[w]) << i;
  }
}

}  // namespace

TEST(RoverGeometry, LinkLengthsMatchFacts) {
  const rg::RoverGeometry g;
  EXPECT_NEAR(g.rocker_front_link_m(), 1.083, 1e-3);  // FACTS §3
  EXPECT_NEAR(g.rocker_bogie_link_m(), 0.788, 1e-3);
  EXPECT_NEAR(g.bogie_middle_link_m(), 0.602, 1e-3);
  EXPECT_NEAR(g.bogie_rear_link_m(), 0.742, 1e-3);
}

TEST(RoverSettle, FlatGroundGivesNominalState) {
  const rg::HeightGrid flat = rg::make_terrain("flat", extent());
  rg::RoverSettler settler;
  const rg::SettledState s = settler.settle(flat, {0.3, -0.2, 0.7});
  EXPECT_NEAR(s.z_m, 0.0, 1e-9);
  EXPECT_NEAR(s.roll_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.pitch_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.rocker_diff_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.bogie_left_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.bogie_right_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.belly_clearance_m, 0.60, 1e-9);  // FACTS §3: nominal clearance ~0.60 m
  for (int w = 0; w < rg::kWheels; ++w) EXPECT_EQ(s.wheel_drop_m[w], 0.0);
  for (int w = 0; w < rg::kWheels; ++w) EXPECT_NEAR(s.axle_m[w].z, 0.2625, 1e-9);
  expect_all_in_contact(s);
}

TEST(RoverSettle, PlaneAheadGivesThatPitch) {
  const rg::HeightGrid g = rg::make_terrain("plane:12", extent());
  rg::RoverSettler settler;
  const rg::SettledState s = settler.settle(g, {0, 0, 0});
  EXPECT_NEAR(s.pitch_rad, -12 * kDeg, 1e-6);  // climbing: nose up (REP 103: negative)
  EXPECT_NEAR(s.roll_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.tilt_rad, 12 * kDeg, 1e-6);
  EXPECT_NEAR(s.rocker_diff_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.bogie_left_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.bogie_right_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.z_m, 0.0, 1e-6);  // body origin on the plane, which passes through the origin
  // Perpendicular clearance over a plane is the nominal one.
  EXPECT_NEAR(s.belly_clearance_m, 0.60, 1e-6);
  expect_all_in_contact(s);
}

TEST(RoverSettle, CrossSlopeGivesThatRoll) {
  const rg::HeightGrid g = rg::make_terrain("plane:15", extent());  // uphill toward +x
  rg::RoverSettler settler;
  // Heading +y: the uphill side is the rover's right, so the left side is down (roll < 0).
  const rg::SettledState s = settler.settle(g, {0.5, 0.5, 90 * kDeg});
  EXPECT_NEAR(s.roll_rad, -15 * kDeg, 1e-6);
  EXPECT_NEAR(s.pitch_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.rocker_diff_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.bogie_left_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.bogie_right_rad, 0.0, 1e-6);
  expect_all_in_contact(s);
}

// Both front wheels on a step of height H, middle and rear on the ground. By hand: the bogies stay
// level on the ground, so each bogie pivot is at its nominal 0.663 m; the rocker turns nose-up by
// gamma about it until the front axle reaches H + r:
//   L = |bogie pivot -> front axle| = hypot(1.185 + 0.450, 0.663 - 0.2625) = 1.68334 m
//   gamma = asin((H - 0.4005) / L) - atan2(-0.4005, 1.635)
// The differential is symmetric (0), the body pitches with the rockers (pitch = -gamma, nose up),
// and each bogie joint opens by +gamma relative to its rocker. H = 0.20 m: gamma = 6.923 deg.
TEST(RoverSettle, StepUnderFrontWheelsGivesHandComputedAngles) {
  const double h = 0.20;
  const rg::HeightGrid g = rg::make_terrain("step:0.2@0.6", extent());
  rg::RoverSettler settler;
  const rg::SettledState s = settler.settle(g, {0, 0, 0});
  const double len = std::hypot(1.185 + 0.450, 0.663 - 0.2625);
  const double gamma = std::asin((h - 0.4005) / len) - std::atan2(-0.4005, 1.635);
  EXPECT_NEAR(gamma / kDeg, 6.923, 1e-3);
  EXPECT_NEAR(s.pitch_rad, -gamma, 1e-6);
  EXPECT_NEAR(s.roll_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.rocker_diff_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.bogie_left_rad, gamma, 1e-6);
  EXPECT_NEAR(s.bogie_right_rad, gamma, 1e-6);
  EXPECT_NEAR(s.axle_m[rg::kLeftFront].z, h + 0.2625, 1e-6);
  EXPECT_NEAR(s.axle_m[rg::kLeftRear].z, 0.2625, 1e-6);
  // On the flat top, away from the edge: the drop is only the 2 m fit's tilt (the fit takes the
  // step in) across the footprint's cells: centres from x = 0.95 to 1.40 m (the footprint is
  // 1.185 ± 0.2625 m on the 0.05 m grid), 0.45 m.
  const rg::LocalPlane plane = rg::fit_local_plane(g, 0.0, 0.0);
  const double fit_sin = plane.slope_x / std::hypot(1.0, plane.slope_x);
  EXPECT_GT(fit_sin, 0.03);
  EXPECT_NEAR(s.wheel_drop_m[rg::kLeftFront], 0.45 * fit_sin, 1e-3);
  expect_all_in_contact(s);
}

// One wheel (left front) on a block of small height H. By hand, to first order in the angles
// (docs/rover-model.md, "Hand check: one wheel on a block"): each axle's world height is
// z0 - x pitch + y roll + (its body-frame rise from the rocker and bogie rotations), and the six
// contact equations split into a symmetric and an antisymmetric 3 x 3 system:
//   pitch = -H / 3.27, roll = 0.209482 H, rocker_diff = -0.314898 H,
//   bogie_left = 0.644482 H, bogie_right = -0.032862 H  (radians for H in metres).
// The neglected terms are second order, ~1 % of each value at H = 0.05 m: tolerance 3 %.
TEST(RoverSettle, BlockUnderOneWheelMatchesLinearisedHandSolution) {
  const double h = 0.05;
  rg::HeightGrid g = rg::make_terrain("flat", extent());
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      const double x = g.cell_x_m(ix), y = g.cell_y_m(iy);
      if (x > 0.6 && x < 1.8 && y > 0.6 && y < 1.6) g.at(ix, iy) = static_cast<float>(h);
    }
  }
  rg::RoverSettler settler;
  const rg::SettledState s = settler.settle(g, {0, 0, 0});
  auto near = [](double got, double want) {
    EXPECT_NEAR(got, want, 0.03 * std::fabs(want) + 1e-6);
  };
  near(s.pitch_rad, -h / 3.27);
  near(s.roll_rad, 0.209482 * h);
  near(s.rocker_diff_rad, -0.314898 * h);
  near(s.bogie_left_rad, 0.644482 * h);
  near(s.bogie_right_rad, -0.032862 * h);
  // A cylinder, not a point: rolled left-up, the wheel's inner edge touches first. Axis slope
  // a_z = cos(pitch) sin(roll); the edge slice's lowest point lies r sqrt(1 - a_z^2) below it.
  const double az = std::cos(s.pitch_rad) * std::sin(s.roll_rad);
  EXPECT_NEAR(s.axle_m[rg::kLeftFront].z, h + 0.5 * 0.33 * az + 0.2625 * std::sqrt(1 - az * az),
              1e-6);
  expect_all_in_contact(s);
}

TEST(RoverSettle, RockUnderBellyLowersClearance) {
  const rg::HeightGrid g =
      rg::make_terrain("rock:0.5@0.05,0", extent());  // 0.25 m high, on a cell centre
  rg::RoverSettler settler;
  const rg::SettledState s = settler.settle(g, {0, 0, 0});
  EXPECT_NEAR(s.belly_clearance_m, 0.60 - 0.25, 1e-6);
  EXPECT_NEAR(s.pitch_rad, 0.0, 1e-9);
}

TEST(RoverSettle, WheelUpAWallHasNoSettledState) {
  rg::RoverSettler settler;
  for (const char* spec : {"step:2@0.6", "step:3@0.6"}) {
    const rg::HeightGrid g = rg::make_terrain(spec, extent());
    try {
      settler.settle(g, {0, 0, 0});
      FAIL() << spec << " settled";
    } catch (const rg::SettleError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("settle at x=0.000 m, y=0.000 m"), std::string::npos) << what;
      EXPECT_NE(what.find("no settled state"), std::string::npos) << what;
    }
  }
  // The same settler still works afterwards.
  EXPECT_NEAR(settler.settle(rg::make_terrain("flat", extent()), {0, 0, 0}).z_m, 0.0, 1e-9);
}

TEST(RoverSettle, WheelDropIsTheHeightRangeUnderTheFootprint) {
  // Step edge under the middle of the left front wheel's footprint: range = the step (level
  // plane; axle at wheel-radius height).
  const rg::HeightGrid g = rg::make_terrain("step:0.1@1.19", extent());
  const rg::RoverGeometry geo;
  const rg::LocalPlane level;
  EXPECT_FLOAT_EQ(rg::footprint_drop_m(geo, g, level, {1.185, 1.0625, 0.2625}, 0.0), 0.1f);
  EXPECT_FLOAT_EQ(rg::footprint_drop_m(geo, g, level, {0.0, 1.0625, 0.2625}, 0.0), 0.0f);
  // Turned 90 degrees the footprint is 0.33 m along x: still straddles the edge.
  EXPECT_FLOAT_EQ(rg::footprint_drop_m(geo, g, level, {1.185, 1.0625, 0.2625}, 1.5708), 0.1f);
}

TEST(RoverSettle, WheelDropIsMeasuredFromTheLocalPlane) {
  // On a uniform 16 deg slope the ground under every footprint lies in the plane: no drop,
  // where the vertical range across a footprint is 0.525·tan 16° = 0.15 m.
  rg::RoverSettler settler;
  const rg::HeightGrid g = rg::make_terrain("plane:16", extent());
  const rg::LocalPlane plane = rg::fit_local_plane(g, 0.3, -0.2);
  EXPECT_NEAR(std::hypot(plane.slope_x, plane.slope_y), std::tan(16 * M_PI / 180), 1e-5);
  for (double h : {0.0, 0.7, 2.0}) {
    const rg::SettledState s = settler.settle(g, {0.3, -0.2, h});
    for (int w = 0; w < rg::kWheels; ++w) EXPECT_LT(s.wheel_drop_m[w], 1e-5) << h << " " << w;
  }
}

// Driving over a 0.2 m step (shorter than the wheel radius): every pose from all six wheels
// below to all six on top settles, and the attitude changes without jumping to another branch.
// A wheel meeting the edge rises steeply at first (its contact height grows like a square root),
// so the bound is loose: 6 deg of pitch between poses 5 cm apart.
TEST(RoverSettle, DrivesOverAStep) {
  const rg::HeightGrid g = rg::make_terrain("step:0.2@0", extent());
  rg::RoverSettler settler;
  double prev_pitch = 0;
  for (int i = 0; i <= 80; ++i) {
    const double x = -2.0 + 0.05 * i;
    const rg::SettledState s = settler.settle(g, {x, 0.1, 0});
    if (i > 0) {
      EXPECT_LT(std::fabs(s.pitch_rad - prev_pitch), 6 * kDeg) << "x = " << x;
    }
    prev_pitch = s.pitch_rad;
    if (x < -1.5) {
      EXPECT_NEAR(s.z_m, 0.0, 1e-6);  // front wheels still short of the edge
    }
    if (x > 1.4) {
      EXPECT_NEAR(s.z_m, 0.2, 1e-6);  // rear wheels past it
    }
  }
}

TEST(RoverSettle, OffTheGridIsAnError) {
  rg::RoverSettler settler;
  EXPECT_THROW(settler.settle(rg::make_terrain("flat", extent()), {5.5, 0, 0}), rg::SettleError);
}

// Random poses on a complex terrain (CFA 0.2, 15 deg): every pose settles with all six wheels
// resting on the terrain, and the same pose gives the same state bit for bit.
TEST(RoverSettle, RandomPosesOnComplexTerrainSettle) {
  rg::TerrainExtent e;
  e.x_min_m = 0, e.x_max_m = 30, e.y_min_m = -10, e.y_max_m = 10;
  const rg::HeightGrid g = rg::make_terrain("random:cfa=0.2,slope=15,seed=4", e);
  rg::RoverSettler settler;
  std::uint64_t state = 12345;
  auto next = [&state] {  // a fixed LCG: reproducible poses without std:: distributions
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  rg::SettledState previous;
  for (int i = 0; i < 200; ++i) {
    const rg::Pose2 pose{3 + 24 * next(), -7 + 14 * next(), 6.283185307179586 * next()};
    const rg::SettledState s = settler.settle(g, pose);
    for (int w = 0; w < rg::kWheels; ++w) ASSERT_LE(std::fabs(s.gap_m[w]), 1e-7) << i;
    ASSERT_LT(s.tilt_rad, 45 * kDeg);
    // A settle depends on the pose and the terrain alone, not on what was settled before (a run
    // hands the last sample's state to the NavCam frame taken there): the previous pose, settled
    // again after this one, gives the same bits.
    if (i > 0) expect_same_state(previous, settler.settle(g, previous.pose), i);
    previous = s;
  }
}

// A pose from a benign campaign trial (benign_26 of scenarios/campaigns/ace_plane_baseline.yaml)
// where Newton stalls from every start 0.13 mm short of the terrain: the right middle wheel's
// lowest point jumps between rim slices on a rock's flank. Strictly it has no settled state; the
// stalled iterate rests within stall_tol_m and is accepted, so the run is not stopped by a
// "safety violation" the rover did not commit.
TEST(RoverSettle, StalledNewtonOnAKinkedContactRestsWithinTheStallTolerance) {
  rg::TerrainExtent e;
  e.x_min_m = 15, e.x_max_m = 28, e.y_min_m = -6, e.y_max_m = 6;
  const rg::HeightGrid g =
      rg::make_terrain("random:cfa=0.0258,slope=8.88,aspect=346.4,seed=900054,clear=3", e);
  const rg::Pose2 pose{21.251618418838049, 0.12428283199725708, 6.0034367191492422 * kDeg};
  rg::SettleParams strict;
  strict.stall_tol_m = strict.residual_tol_m;
  EXPECT_THROW(rg::RoverSettler(rg::RoverGeometry{}, strict).settle(g, pose), rg::SettleError);
  const rg::SettledState s = rg::RoverSettler().settle(g, pose);
  double worst = 0;
  for (int w = 0; w < rg::kWheels; ++w) worst = std::max(worst, std::fabs(s.gap_m[w]));
  EXPECT_GT(worst, 1e-7);
  EXPECT_LE(worst, rg::SettleParams{}.stall_tol_m);
}
