#pragma once
// Rover motion: the maneuvers of maneuver.hpp executed at the published speeds with a first-order
// wheel-speed response and slope-dependent stochastic slip (docs/ground-sim.md, "Motion"). The
// path is integrated with CVODE in wheel odometry, so it depends on the start pose, the maneuver
// and the slip draws, never on when the maneuver started or how fast the wheels were turning;
// time follows from the wheel lag in closed form. The settled body (attitude, height, suspension,
// clearance) is read at every sample through a settle function, normally RoverSettler on the
// true terrain.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ground/dynamics/maneuver.hpp"
#include "ground/rover/geometry.hpp"
#include "ground/rover/settle.hpp"

namespace rp::ground {

// A SUNDIALS failure or an unusable maneuver/parameter; what() names the call, the time and the
// maneuver.
class MotionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Settles the rover at a pose; may throw SettleError (recorded in the sample, not fatal).
using SettleFn = std::function<SettledState(const Pose2&)>;
// RoverSettler::settle on `terrain`; both must outlive the function.
SettleFn settle_on(RoverSettler& settler, const HeightGrid& terrain);

struct MotionParams {
  double wheel_speed_max_mps = 0.042;  // FACTS §1: fastest wheel at most 4.2 cm/s
  double turn_rate_max_dps = 1.5;      // FACTS §1: turn in place at most 1.5 deg/s
  double wheel_time_constant_s = 0.5;  // first-order wheel-speed response [s] (not published) [A]
  double output_dt_s = 1.0;  // sample (and settle) spacing: this long at the commanded rate [s]
  double rel_tol = 1e-10;    // CVODE relative tolerance
  double abs_tol = 1e-12;    // CVODE absolute tolerance [m, rad, m/s]
  RoverGeometry geometry;    // wheel positions set the fastest wheel (FACTS §3)
  void validate() const;     // throws MotionError naming the bad member
};

// Longitudinal slip s: the rover covers (1 - s) of what its wheels roll. Its mean grows with the
// inclination of the direction of travel, read from the settled attitude at each output step; a
// smooth seeded noise (a function of wheel travel, correlation length `correlation_m`) is added.
// None of these numbers is published for Perseverance: all are assumptions [A] of the order MER
// drives measured on firm soil (about 10 % at 10 deg uphill), so they are parameters.
struct SlipParams {
  double uphill_per_deg = 0.010;    // mean slip per degree of uphill inclination [1/deg] [A]
  double downhill_per_deg = 0.003;  // mean skid (negative slip) per degree downhill [1/deg] [A]
  double turn_per_deg = 0.005;      // turn-in-place slip per degree of tilt [1/deg] [A]
  double sigma = 0.01;              // noise standard deviation on flat ground [A]
  double sigma_per_deg = 0.002;     // growth of the noise with inclination [1/deg] [A]
  double correlation_m = 0.5;       // wheel travel between independent noise values [m] [A]
  double min_slip = -0.2, max_slip = 0.9;  // clamp: the rover never runs away or stalls
  static SlipParams none() { return {0, 0, 0, 0, 0, 0.5, -0.2, 0.9}; }
  void validate() const;                      // throws MotionError naming the bad member
  double mean(double inclination_deg) const;  // drive: + uphill, - downhill
  double sigma_at(double inclination_deg) const;
};

// One trajectory row (docs/ground-sim.md lists the CSV columns built from it).
struct TrajectorySample {
  double t_s = 0;
  int maneuver = -1;        // index of the maneuver being executed (-1: at rest before the first)
  Pose2 pose;               // true pose
  double speed_mps = 0;     // body-origin speed over the ground (slip included)
  double yaw_rate_dps = 0;  // heading rate, slip included
  double slip = 0;          // slip fraction at this instant
  double distance_m = 0;    // true distance travelled by the body origin along the ground
  double turned_deg = 0;    // total |heading change| in place
  bool settled = false;     // false: settle failed (settle_error says why)
  std::string settle_error;
  SettledState state;  // valid when settled
};

// The integrator's state between maneuvers.
struct MotionState {
  double t_s = 0;
  Pose2 pose;
  double wheel_rate = 0;  // body speed [m/s] (drive) or yaw rate [rad/s] (turn) the wheels command
  double distance_m = 0, turned_rad = 0;
};

// Construct -> reset(start) -> execute(maneuver)... Deterministic: the same seed, parameters,
// settle function and maneuvers give bit-identical samples. Not thread-safe.
class RoverMotion {
 public:
  // Called with every sample; return false to stop (e.g. the referee found a violation).
  using Observer = std::function<bool(const TrajectorySample&)>;

  RoverMotion(SettleFn settle, const MotionParams& params = {}, const SlipParams& slip = {},
              std::uint64_t seed = 1);
  ~RoverMotion();
  RoverMotion(const RoverMotion&) = delete;
  RoverMotion& operator=(const RoverMotion&) = delete;

  // At rest at `start`, time t0_s; records (and observes) the first sample.
  bool reset(const Pose2& start, double t0_s = 0, const Observer& observe = {});
  // Runs one maneuver until the wheel odometry reaches it, sampling every output_dt_s × the
  // commanded rate of odometry from its start, and at its end. A maneuver of the same kind and
  // direction as the previous one flows on at the current wheel speed; otherwise the rover stops
  // first (it cannot steer while driving). Returns false when the observer stopped it.
  bool execute(const Maneuver& m, const Observer& observe = {});
  // Brings the wheels to rest (end of a sequence, a late command). The stop is position-controlled
  // and its millimetre transient is not modelled.
  void stop();
  // Stops and stands at rest until t_s (a late command): the next maneuver starts from rest then,
  // over the same ground as had it flowed on.
  void rest_until(double t_s);

  const MotionState& state() const;
  const std::vector<TrajectorySample>& samples() const;
  const MotionParams& params() const;
  long cvode_steps() const;  // total internal steps, for benchmarks

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Speed of the fastest wheel per unit body-origin speed on an arc of curvature k (>= 1), and the
// largest wheel distance from the turn-in-place centre (the body origin) [m].
double fastest_wheel_factor(const RoverGeometry& g, double curvature_1pm);
double turn_radius_m(const RoverGeometry& g);

}  // namespace rp::ground
