// Motion with CVODE: hand-computed end poses and durations, slip in expectation, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "ground/dynamics/motion.hpp"
#include "ground/terrain/terrain.hpp"
#include "sim_test_util.hpp"

namespace rg = rp::ground;
using rg::Maneuver;
using rg::RoverMotion;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

RoverMotion no_slip_motion() {
  return RoverMotion(rg::test::flat_state, rg::MotionParams{}, rg::SlipParams::none(), 1);
}

}  // namespace

TEST(Motion, FastestWheelFactorByHand) {
  const rg::RoverGeometry g;
  EXPECT_DOUBLE_EQ(rg::fastest_wheel_factor(g, 0.0), 1.0);
  // kappa = 0.2: the outer (right) middle wheel is fastest, at 1 + 0.2 * 1.1845.
  EXPECT_NEAR(rg::fastest_wheel_factor(g, 0.2), 1.2369, 1e-12);
  EXPECT_NEAR(rg::fastest_wheel_factor(g, -0.2), 1.2369, 1e-12);
  // Corner wheels are farthest from the turn centre: hypot(1.185, 1.0625).
  EXPECT_NEAR(rg::turn_radius_m(g), std::hypot(1.185, 1.0625), 1e-12);
}

TEST(Motion, StraightFiveMetresOnFlatGroundWithoutSlip) {
  RoverMotion m = no_slip_motion();
  m.reset({0, 0, 0});
  ASSERT_TRUE(m.execute(Maneuver::straight(5.0)));
  const auto& s = m.state();
  EXPECT_NEAR(s.pose.x_m, 5.0, 1e-3);  // the requirement
  EXPECT_NEAR(s.pose.x_m, 5.0, 1e-8);  // what CVODE gives (odometry ends at 5 m exactly)
  EXPECT_NEAR(s.pose.y_m, 0.0, 1e-12);
  EXPECT_NEAR(s.pose.heading_rad, 0.0, 1e-12);
  // A first-order lag from rest loses v * tau of distance: t = L / v + tau.
  EXPECT_NEAR(s.t_s, 5.0 / 0.042 + 0.5, 1e-6);
  EXPECT_NEAR(m.samples().back().distance_m, 5.0, 1e-8);
  // Samples every 4.2 cm of odometry (1 s at full speed) from the start, plus the end: the first
  // one after the wheels' lag, at t with 0.042 (t - tau (1 - exp(-t / tau))) = 0.042 m.
  EXPECT_EQ(m.samples().size(), 1u + 119u + 1u);
  EXPECT_NEAR(m.samples()[1].distance_m, 0.042, 1e-12);
  const double t1 = m.samples()[1].t_s;
  EXPECT_NEAR(t1 - 0.5 * (1 - std::exp(-t1 / 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(m.samples()[2].t_s - t1, 1.0, 0.03);  // within 3 % of full speed by then
}

TEST(Motion, ArcEndsAtTheAnalyticPose) {
  RoverMotion m = no_slip_motion();
  m.reset({1.0, 2.0, 0.5});
  const double k = 0.2, len = 3.0;
  ASSERT_TRUE(m.execute(Maneuver::arc(k, len)));
  const double h0 = 0.5, h1 = h0 + k * len;
  // 1 um: CVODE's local tolerances (rel 1e-10) accumulate over ~90 one-second intervals.
  const auto& s = m.state();
  EXPECT_NEAR(s.pose.heading_rad, h1, 1e-8);
  EXPECT_NEAR(s.pose.x_m, 1.0 + (std::sin(h1) - std::sin(h0)) / k, 1e-6);
  EXPECT_NEAR(s.pose.y_m, 2.0 - (std::cos(h1) - std::cos(h0)) / k, 1e-6);
  // The fastest wheel at 4.2 cm/s sets the body speed.
  EXPECT_NEAR(s.t_s, len / (0.042 / 1.2369) + 0.5, 1e-6);
}

TEST(Motion, ReverseArcRetracesTheArc) {
  RoverMotion m = no_slip_motion();
  m.reset({0, 0, 0});
  ASSERT_TRUE(m.execute(Maneuver::arc(0.1, 2.0)));
  ASSERT_TRUE(m.execute(Maneuver::arc(0.1, -2.0)));
  EXPECT_NEAR(m.state().pose.x_m, 0.0, 1e-6);
  EXPECT_NEAR(m.state().pose.y_m, 0.0, 1e-6);
  EXPECT_NEAR(m.state().pose.heading_rad, 0.0, 1e-8);
}

TEST(Motion, TurnInPlaceAtThePublishedRate) {
  RoverMotion m = no_slip_motion();
  m.reset({3.0, -1.0, 0.0});
  ASSERT_TRUE(m.execute(Maneuver::turn(-90 * kDeg)));
  EXPECT_NEAR(m.state().pose.heading_rad, -kPi / 2, 1e-8);
  EXPECT_DOUBLE_EQ(m.state().pose.x_m, 3.0);
  EXPECT_DOUBLE_EQ(m.state().pose.y_m, -1.0);
  // 1.5 deg/s (the corner wheels would allow 1.51 deg/s at 4.2 cm/s).
  EXPECT_NEAR(m.state().t_s, 60.0 + 0.5, 1e-6);
  EXPECT_NEAR(m.samples().back().turned_deg, 90.0, 1e-6);
}

TEST(Motion, SameKindFlowsOnAndAChangeOfKindStops) {
  RoverMotion a = no_slip_motion(), b = no_slip_motion();
  a.reset({0, 0, 0});
  b.reset({0, 0, 0});
  ASSERT_TRUE(a.execute(Maneuver::straight(5.0)));
  ASSERT_TRUE(b.execute(Maneuver::straight(2.0)));
  ASSERT_TRUE(b.execute(Maneuver::straight(3.0)));  // no stop in between: same end time
  EXPECT_NEAR(b.state().t_s, a.state().t_s, 1e-6);
  EXPECT_NEAR(b.state().pose.x_m, 5.0, 1e-8);
  ASSERT_TRUE(b.execute(Maneuver::turn(10 * kDeg)));  // from rest again: + tau
  EXPECT_NEAR(b.state().t_s, a.state().t_s + 10.0 / 1.5 + 0.5, 1e-6);
}

TEST(Motion, SlipOnASlopeShortensProgressByTheModelledFraction) {
  // Uphill on a 10 deg plane: mean slip 0.010/deg * 10 deg = 10 %, so 3 m of wheel odometry
  // cover 0.9 * 3 m along the ground, 0.9 * 3 * cos(10 deg) m horizontally. The noise has zero
  // mean; over 40 seeds the standard error of the mean is ~0.005 m (per-run sd measured 0.034 m),
  // so the stated tolerance of 0.015 m is about three standard errors.
  const double slope = 10 * kDeg, wheel = 3.0;
  const rg::SlipParams slip;
  EXPECT_DOUBLE_EQ(slip.mean(10.0), 0.10);
  const double expected = (1 - 0.10) * wheel * std::cos(slope);
  const int seeds = 40;
  double sum = 0, sum2 = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    RoverMotion m(rg::test::plane_settle(slope), rg::MotionParams{}, slip, seed);
    m.reset({0, 0, 0});
    ASSERT_TRUE(m.execute(Maneuver::straight(wheel)));
    const double x = m.state().pose.x_m;
    sum += x, sum2 += x * x;
  }
  const double mean = sum / seeds, sd = std::sqrt(sum2 / seeds - mean * mean);
  RecordProperty("sd_per_run_m", std::to_string(sd));
  RecordProperty("mean_minus_expected_m", std::to_string(mean - expected));
  EXPECT_NEAR(mean, expected, 0.015) << "sd per run " << sd;
  EXPECT_GT(sd, 0.002);  // it is stochastic
  EXPECT_LT(sd, 0.08);
  // Downhill the rover skids ahead: -0.003/deg * 10 deg = -3 %.
  EXPECT_DOUBLE_EQ(rg::SlipParams{}.mean(-10.0), -0.03);
}

TEST(Motion, TurnSlipGrowsWithTilt) {
  // Turning in place on a 10 deg plane: mean slip 0.005/deg * 10 deg tilt = 5 %, so a commanded
  // 90 deg turn achieves 0.95 * 90 = 85.5 deg in the mean. Noise sd 0.03 over 2.5 m of corner-wheel
  // travel (5 lattice values) gives ~1.2 deg per run, so over 40 seeds the standard error is
  // ~0.2 deg; the tolerance of 0.8 deg is four of them (measured: sd 1.1 deg per run).
  const double slope = 10 * kDeg;
  double sum = 0, sum2 = 0;
  const int seeds = 40;
  for (int seed = 1; seed <= seeds; ++seed) {
    RoverMotion m(rg::test::plane_settle(slope), rg::MotionParams{}, rg::SlipParams{}, seed);
    m.reset({0, 0, 0});
    ASSERT_TRUE(m.execute(Maneuver::turn(90 * kDeg)));
    const double h = m.state().pose.heading_rad / kDeg;
    sum += h, sum2 += h * h;
  }
  const double mean = sum / seeds, sd = std::sqrt(sum2 / seeds - mean * mean);
  RecordProperty("sd_per_run_deg", std::to_string(sd));
  EXPECT_NEAR(mean, 0.95 * 90.0, 0.8) << "sd per run " << sd;
  EXPECT_GT(sd, 0.3);
  EXPECT_LT(sd, 3.0);
}

TEST(Motion, SlopeWithoutSlipOnlyProjectsTheDistance) {
  const double slope = 15 * kDeg;
  RoverMotion m(rg::test::plane_settle(slope), rg::MotionParams{}, rg::SlipParams::none(), 1);
  m.reset({0, 0, 0});
  ASSERT_TRUE(m.execute(Maneuver::straight(2.0)));
  EXPECT_NEAR(m.state().pose.x_m, 2.0 * std::cos(slope), 1e-8);
  EXPECT_NEAR(m.samples().back().distance_m, 2.0, 1e-8);
}

namespace {

void expect_identical(const std::vector<rg::TrajectorySample>& a,
                      const std::vector<rg::TrajectorySample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double va[] = {a[i].t_s,  a[i].pose.x_m,  a[i].pose.y_m,  a[i].pose.heading_rad,
                         a[i].slip, a[i].speed_mps, a[i].distance_m};
    const double vb[] = {b[i].t_s,  b[i].pose.x_m,  b[i].pose.y_m,  b[i].pose.heading_rad,
                         b[i].slip, b[i].speed_mps, b[i].distance_m};
    for (int k = 0; k < 7; ++k) {
      ASSERT_EQ(std::memcmp(&va[k], &vb[k], sizeof(double)), 0)
          << "sample " << i << " value " << k << ": " << std::hexfloat << va[k] << " vs " << vb[k];
    }
  }
}

std::vector<rg::TrajectorySample> drive(std::uint64_t seed) {
  RoverMotion m(rg::test::plane_settle(8 * kDeg), rg::MotionParams{}, rg::SlipParams{}, seed);
  m.reset({0, 0, 0.3});
  m.execute(Maneuver::straight(1.0));
  m.execute(Maneuver::turn(20 * kDeg));
  m.execute(Maneuver::arc(-0.15, 1.5));
  return m.samples();
}

}  // namespace

TEST(Motion, SameSeedGivesABitIdenticalTrajectory) {
  const auto a = drive(7), b = drive(7), c = drive(7);
  expect_identical(a, b);
  expect_identical(a, c);
  const auto d = drive(8);
  ASSERT_FALSE(d.empty());
  EXPECT_NE(a.back().pose.x_m, d.back().pose.x_m);
}

TEST(Motion, UsesTheKinsolSettlerAlongTheWay) {
  const rg::HeightGrid g = rg::make_terrain("flat", {-5, 5, -5, 5, 0.05});
  rg::RoverSettler settler;
  RoverMotion m(rg::settle_on(settler, g), rg::MotionParams{}, rg::SlipParams::none(), 1);
  m.reset({0, 0, 0});
  ASSERT_TRUE(m.execute(Maneuver::straight(0.2)));
  for (const auto& s : m.samples()) {
    ASSERT_TRUE(s.settled) << s.settle_error;
    EXPECT_NEAR(s.state.belly_clearance_m, 0.60, 1e-6);
    EXPECT_NEAR(s.state.pose.x_m, s.pose.x_m, 1e-12);
  }
}

TEST(Motion, ASettleFailureIsRecordedNotThrown) {
  auto settle = [](const rg::Pose2& p) -> rg::SettledState {
    if (p.x_m > 0.1) throw rg::SettleError("settle: no settled state (test)");
    return rg::test::flat_state(p);
  };
  RoverMotion m(settle, rg::MotionParams{}, rg::SlipParams::none(), 1);
  m.reset({0, 0, 0});
  ASSERT_TRUE(m.execute(Maneuver::straight(0.2)));
  EXPECT_TRUE(m.samples().front().settled);
  EXPECT_FALSE(m.samples().back().settled);
  EXPECT_NE(m.samples().back().settle_error.find("test"), std::string::npos);
}

TEST(Motion, TheObserverCanStopTheDrive) {
  RoverMotion m = no_slip_motion();
  m.reset({0, 0, 0});
  EXPECT_FALSE(m.execute(Maneuver::straight(1.0),
                         [](const rg::TrajectorySample& s) { return s.t_s < 5.0; }));
  EXPECT_GE(m.state().t_s, 5.0);  // the first sample at or after 5 s, about a second apart
  EXPECT_LT(m.state().t_s, 6.0);
  EXPECT_LT(m.state().pose.x_m, 0.25);
}

TEST(Motion, BadInputsAreErrorsNamingTheProblem) {
  rg::MotionParams p;
  p.wheel_time_constant_s = 0;
  try {
    RoverMotion m(rg::test::flat_state, p);
    FAIL();
  } catch (const rg::MotionError& e) {
    EXPECT_NE(std::string(e.what()).find("wheel_time_constant_s"), std::string::npos);
  }
  RoverMotion m = no_slip_motion();
  m.reset({0, 0, 0});
  EXPECT_THROW(m.execute(Maneuver::arc(50.0, 1.0)), rg::MotionError);
  EXPECT_THROW(m.execute(Maneuver::straight(NAN)), rg::MotionError);
  EXPECT_TRUE(m.execute(Maneuver::straight(0.0)));  // nothing to do
}

TEST(Motion, ASolverFailureIsAnErrorWithContext) {
  // A settle function that returns a NaN attitude poisons the right-hand side: CVODE must fail,
  // and the error must say which call, when and during which maneuver.
  auto broken = [](const rg::Pose2& p) {
    rg::SettledState s = rg::test::flat_state(p);
    if (p.x_m > 0.05) s.pitch_rad = NAN;
    return s;
  };
  RoverMotion m(broken, rg::MotionParams{}, rg::SlipParams{}, 1);
  m.reset({0, 0, 0});
  try {
    m.execute(Maneuver::straight(1.0));
    FAIL() << "no error";
  } catch (const rg::MotionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CVode failed at t="), std::string::npos) << what;
    EXPECT_NE(what.find("maneuver 0 (straight 1 m)"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_"), std::string::npos) << what;
  }
}

namespace {

// Rolling ground: the attitude changes along the way, so the slope the slip model holds depends
// on where each sample falls (the test that the timeline stays out of the geometry needs that).
rg::SettledState rolling_ground(const rg::Pose2& p) {
  rg::SettledState s = rg::test::flat_state(p);
  s.pitch_rad = 6 * kDeg * std::sin(p.x_m / 0.7 + p.y_m);
  s.roll_rad = 3 * kDeg * std::cos(p.x_m / 0.9);
  s.tilt_rad = std::acos(std::cos(s.roll_rad) * std::cos(s.pitch_rad));
  return s;
}

// The demo's kind of cycle sequence: a turn, arcs that flow into each other, a reverse. When the
// rover stands (a late plan) before maneuver `stop_before`, it waits `wait_s` at rest there.
std::vector<rg::TrajectorySample> drive_from(double t0_s, int stop_before = -1, double wait_s = 0) {
  RoverMotion m(rolling_ground, rg::MotionParams{}, rg::SlipParams{}, 5);
  m.reset({0.3, -0.2, 0.1}, t0_s);
  const Maneuver seq[] = {Maneuver::turn(15 * kDeg), Maneuver::arc(0.05, 1.0),
                          Maneuver::arc(-0.1, 1.0), Maneuver::straight(1.0),
                          Maneuver::arc(0.2, -0.6)};
  for (int i = 0; i < 5; ++i) {
    if (i == stop_before) m.rest_until(m.state().t_s + wait_s);
    EXPECT_TRUE(m.execute(seq[i]));
  }
  return m.samples();
}

// Pose, slip, distance and settled attitude bit for bit; times to 1 ns after the shift.
void expect_same_geometry(const std::vector<rg::TrajectorySample>& a,
                          const std::vector<rg::TrajectorySample>& b, double shift_s) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double va[] = {a[i].pose.x_m, a[i].pose.y_m,   a[i].pose.heading_rad,
                         a[i].slip,     a[i].distance_m, a[i].state.pitch_rad};
    const double vb[] = {b[i].pose.x_m, b[i].pose.y_m,   b[i].pose.heading_rad,
                         b[i].slip,     b[i].distance_m, b[i].state.pitch_rad};
    for (int k = 0; k < 6; ++k) {
      ASSERT_EQ(std::memcmp(&va[k], &vb[k], sizeof(double)), 0)
          << "sample " << i << " value " << k << ": " << std::hexfloat << va[k] << " vs " << vb[k];
    }
    if (shift_s >= 0) {
      ASSERT_NEAR(b[i].t_s - a[i].t_s, shift_s, 1e-9) << "sample " << i;
    }
  }
}

}  // namespace

// A slower processor starts the traverse later: the same maneuvers must give the same motion.
TEST(Motion, TheAbsoluteStartTimeDoesNotReachTheGeometry) {
  const auto a = drive_from(0.0), b = drive_from(15.28), c = drive_from(1234.5678);
  ASSERT_GT(a.size(), 100u);
  expect_same_geometry(a, b, 15.28);
  expect_same_geometry(a, c, 1234.5678);
}

// A late plan makes the rover stop and start again from rest: the wheels lag (the maneuver takes
// longer), but the ground it covers is the same, sample for sample.
TEST(Motion, AStopBeforeAManeuverChangesItsTimeNotItsPath) {
  const auto flowing = drive_from(0.0), stopped = drive_from(0.0, 2, 7.25);
  expect_same_geometry(flowing, stopped, -1);
  EXPECT_GT(stopped.back().t_s, flowing.back().t_s + 7.25);  // the wait plus the restart
}
