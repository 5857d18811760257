#pragma once
// The safety referee: checks the true, settled rover along a driven trajectory against the limits
// ACE enforces (FACTS §2), so that a planner's conservativeness is judged by the ground's physics,
// not by the planner's own map (docs/ground-sim.md, "Safety referee").
#include <string>
#include <vector>

#include "ground/dynamics/motion.hpp"
#include "ground/rover/geometry.hpp"
#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

struct SafetyLimits {
  double min_clearance_m = 0.25;   // FACTS §2 [S]: belly clearance
  double max_tilt_deg = 30.0;      // FACTS §2 [S]
  double max_wheel_drop_m = 0.35;  // FACTS §2 [S]: terrain height range under a wheel's
                                   // footprint, along the local plane's normal (settle.hpp)
  double max_rocker_deg = 25.0;    // FACTS §2 [A]: |rocker differential|
  double max_bogie_deg = 25.0;     // FACTS §2 [A]: |bogie joint angle|
};

// One limit broken at one sample. `limit` is a stable identifier: clearance, tilt, wheel_drop,
// rocker, bogie, no_settled_state.
struct Violation {
  double t_s = 0, x_m = 0, y_m = 0;
  int maneuver = -1;
  std::string limit;
  double value = 0, threshold = 0;  // SI units (m, deg); both 0 for no_settled_state
  std::string why;                  // one line for people
};

// What the referee measured at one sample (for the trajectory CSV).
struct SafetyMeasure {
  double wheel_drop_m = 0;   // worst wheel
  double max_bogie_deg = 0;  // |bogie| of the worse side
  double rocker_deg = 0;     // |rocker differential|
};

struct SafetySummary {
  double min_clearance_m = 0, max_tilt_deg = 0, max_wheel_drop_m = 0, max_rocker_deg = 0,
         max_bogie_deg = 0;
  int samples = 0;
  std::vector<Violation> violations;
  bool safe() const { return violations.empty(); }
};

class SafetyReferee {
 public:
  SafetyReferee(const HeightGrid& terrain, const RoverGeometry& geometry = {},
                const SafetyLimits& limits = {});
  // Checks one sample, adds it to the summary and returns the limits it broke.
  std::vector<Violation> check(const TrajectorySample& s);
  // What check() measured at the last sample.
  const SafetyMeasure& last_measure() const { return measure_; }
  const SafetySummary& summary() const { return summary_; }
  const SafetyLimits& limits() const { return limits_; }

 private:
  const HeightGrid& terrain_;
  RoverGeometry geometry_;
  SafetyLimits limits_;
  SafetyMeasure measure_;
  SafetySummary summary_;
};

}  // namespace rp::ground
