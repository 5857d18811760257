// Safety referee: each limit of FACTS §2 caught where and why, on hand-built cases.
#include <gtest/gtest.h>

#include <cmath>

#include "ground/sim/drive.hpp"
#include "ground/sim/referee.hpp"
#include "ground/terrain/terrain.hpp"
#include "sim_test_util.hpp"

namespace rg = rp::ground;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

rg::TrajectorySample sample_at(const rg::SettledState& st, double t) {
  rg::TrajectorySample s;
  s.t_s = t;
  s.pose = st.pose;
  s.settled = true;
  s.state = st;
  return s;
}

rg::SettledState flat_axles(const rg::Pose2& p) {
  rg::SettledState st = rg::test::flat_state(p);
  const rg::RoverGeometry g;
  for (int w = 0; w < rg::kWheels; ++w) {
    const rg::Vec3 a = g.axle_nominal_m(w);
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    st.axle_m[w] = {p.x_m + c * a.x - s * a.y, p.y_m + s * a.x + c * a.y, a.z};
  }
  return st;
}

}  // namespace

TEST(Referee, FlatGroundIsSafe) {
  const rg::HeightGrid g = rg::make_terrain("flat", {-5, 5, -5, 5, 0.05});
  rg::SafetyReferee ref(g);
  EXPECT_TRUE(ref.check(sample_at(flat_axles({0, 0, 0.3}), 0)).empty());
  EXPECT_DOUBLE_EQ(ref.summary().min_clearance_m, 0.60);
  EXPECT_DOUBLE_EQ(ref.summary().max_tilt_deg, 0.0);
  EXPECT_DOUBLE_EQ(ref.summary().max_wheel_drop_m, 0.0);
  EXPECT_TRUE(ref.summary().safe());
}

TEST(Referee, TiltOverTheLimitSaysWhereAndWhy) {
  const rg::HeightGrid g = rg::make_terrain("flat", {-5, 5, -5, 5, 0.05});
  rg::SafetyReferee ref(g);
  rg::SettledState st = flat_axles({1.5, -0.5, 0});
  st.pitch_rad = -31 * kDeg;
  st.tilt_rad = 31 * kDeg;
  const auto v = ref.check(sample_at(st, 12.0));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].limit, "tilt");
  EXPECT_DOUBLE_EQ(v[0].t_s, 12.0);
  EXPECT_DOUBLE_EQ(v[0].x_m, 1.5);
  EXPECT_DOUBLE_EQ(v[0].y_m, -0.5);
  EXPECT_NEAR(v[0].value, 31.0, 1e-12);
  EXPECT_EQ(v[0].why, "tilt 31.00 deg over the 30.00 deg limit");
}

TEST(Referee, SuspensionLimitsAreChecked) {
  const rg::HeightGrid g = rg::make_terrain("flat", {-5, 5, -5, 5, 0.05});
  rg::SafetyReferee ref(g);
  rg::SettledState st = flat_axles({0, 0, 0});
  st.rocker_diff_rad = -26 * kDeg;
  st.bogie_right_rad = 27 * kDeg;
  const auto v = ref.check(sample_at(st, 0));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].limit, "rocker");
  EXPECT_NEAR(v[0].value, 26.0, 1e-12);
  EXPECT_EQ(v[1].limit, "bogie");
  EXPECT_NEAR(v[1].value, 27.0, 1e-12);
}

TEST(Referee, WheelDropIsTheHeightRangeUnderAFootprint) {
  // A 0.4 m step at x = 1.0 under the front wheels (axle x = 1.185): the footprint spans
  // x in [0.9225, 1.4475], both sides of the edge, so the drop is the full 0.4 m.
  const rg::HeightGrid g = rg::make_terrain("step:0.4@1.0", {-5, 5, -5, 5, 0.05});
  rg::SafetyReferee ref(g);
  rg::SettledState st = flat_axles({0, 0, 0});
  // Measured from the level plane (the test's choice; the settler takes the 2 m fit).
  for (int w = 0; w < rg::kWheels; ++w)
    st.wheel_drop_m[w] = rg::footprint_drop_m(rg::RoverGeometry{}, g, {}, st.axle_m[w], 0.0);
  EXPECT_NEAR(st.wheel_drop_m[rg::kLeftFront], 0.4, 1e-6);
  EXPECT_NEAR(st.wheel_drop_m[rg::kLeftMiddle], 0.0, 1e-12);
  const auto v = ref.check(sample_at(st, 0));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].limit, "wheel_drop");
}

TEST(Referee, NoSettledStateIsAViolation) {
  const rg::HeightGrid g = rg::make_terrain("flat", {-5, 5, -5, 5, 0.05});
  rg::SafetyReferee ref(g);
  rg::TrajectorySample s;
  s.t_s = 3;
  s.settle_error = "settle at x=1: no settled state (wall)";
  const auto v = ref.check(s);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].limit, "no_settled_state");
  EXPECT_EQ(v[0].why, s.settle_error);
}

TEST(Referee, DrivingOverARockUnderTheBellyEndsTheDrive) {
  // A 0.9 m rock, 0.45 m high, between the wheel tracks at x = 2: the pan (0.60 m up, 1.90 m
  // long, centred 0.055 m ahead of the middle axle) comes down to 0.15 m above its top when
  // centred over it, so the 0.25 m limit is crossed on the way: at the first sample where the
  // rock top under the pan exceeds 0.35 m.
  const rg::HeightGrid g = rg::make_terrain("rock:0.9@2,0,height=0.45", {-3, 6, -4, 4, 0.05});
  rg::DriveConfig c;
  c.slip = rg::SlipParams::none();
  const std::vector<rg::SequenceCommand> steps = {{rp::ground::Maneuver::straight(3.0), 1, ""}};
  const rg::DriveResult r = rg::run_drive(g, steps, c);
  EXPECT_EQ(r.outcome, "safety_violation");
  EXPECT_EQ(r.commands_executed, 0);
  ASSERT_FALSE(r.safety.violations.empty());
  const rg::Violation& v = r.safety.violations.front();
  EXPECT_EQ(v.limit, "clearance");
  EXPECT_LT(v.value, 0.25);
  EXPECT_GT(v.value, 0.25 - 0.042 * 1.0);  // caught within one sample (<= 4.2 cm) of the limit
  // Where: the pan's front edge (x + 0.055 + 0.95) has reached into the rock's footprint.
  EXPECT_GT(v.x_m + 0.055 + 0.95, 2.0 - 0.45);
  EXPECT_LT(v.x_m, 2.0);
  EXPECT_DOUBLE_EQ(r.rows.back().sample.t_s, v.t_s);  // the drive ended there
}

TEST(Referee, ASteepPlaneIsATiltViolationFromTheStart) {
  // The KINSOL settler on a 32 deg plane, heading uphill: the body lies parallel to it, tilt 32
  // deg > 30 deg, so the drive ends at its first sample (t = 0).
  const rg::HeightGrid g = rg::make_terrain("plane:32", {-4, 6, -4, 4, 0.05});
  rg::DriveConfig c;
  c.slip = rg::SlipParams::none();
  const std::vector<rg::SequenceCommand> steps = {{rp::ground::Maneuver::straight(1.0), 1, ""}};
  const rg::DriveResult r = rg::run_drive(g, steps, c);
  EXPECT_EQ(r.outcome, "safety_violation");
  ASSERT_EQ(r.rows.size(), 1u);
  ASSERT_EQ(r.safety.violations.size(), 1u);
  EXPECT_EQ(r.safety.violations[0].limit, "tilt");
  EXPECT_NEAR(r.safety.violations[0].value, 32.0, 1e-4);
  EXPECT_DOUBLE_EQ(r.safety.violations[0].t_s, 0.0);
}
