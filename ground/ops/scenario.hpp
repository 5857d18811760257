#pragma once
// Scenario files (docs/scenario-format.md): YAML, versioned, strict. An unknown key, a missing
// required key or a bad value is a ScenarioError naming the file, the line and the key.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ground/dynamics/maneuver.hpp"
#include "ground/ops/budget.hpp"

namespace rp::ground {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The planner settings a scenario chooses; `heuristic`, `min_evaluations` and `first_feasible`
// may change between segments (`set` steps), the tree is fixed at boot.
struct PlannerConfig {
  std::string heuristic = "none";  // none | gradient | learned
  std::string tree = "baseline";   // baseline | broad | deep
  int min_evaluations = 250;       // FACTS §1 [A]
  bool first_feasible = false;
};

// Timing parameters; `stereo_latency_s` and `nav_cpu_share` may change between segments.
struct TimingConfig {
  double drive_speed_mps = 0.042;  // FACTS §1
  double turn_rate_deg_s = 1.5;    // FACTS §1
  double stereo_latency_s = 10.0;  // FACTS §1
  double ace_seconds = 0.015;      // FACTS §1: 10-20 ms per ACE on the RAD750 (native model)
  double overhead_seconds = 0.5;   // [A] non-ACE planning time (native model)
  double nav_cpu_share = 1.0;      // share of the CPU given to navigation (0, 1]
  double watchdog_s = 120.0;       // host seconds to wait for a command
};

// An operator zone: a polygon in the world frame [m], 3..kMaxZoneVertices vertices.
constexpr int kMaxKeepOutZones = 8;  // in force at once (the link's limit, docs/link.md)
constexpr int kMaxZoneVertices = 16;
using ZonePolygon = std::vector<std::pair<double, double>>;

struct SequenceStep {
  enum class Kind { kAutonav, kDrive, kKeepOut, kKeepIn, kSet };
  Kind kind = Kind::kAutonav;
  double x_m = 0, y_m = 0, tolerance_m = 1.0;  // autonav_to
  double max_distance_m = -1;                  // autonav_to: drive budget of the leg; < 0 = none
  Maneuver maneuver;                           // kDrive: turn, arc or straight, driven blind
  ZonePolygon zone;  // kKeepOut adds it, kKeepIn replaces the keep-in zone; empty = `none` (clear)
  // kSet: the settings in force after this step (earlier steps and this one applied).
  PlannerConfig planner;
  TimingConfig timing;
  int line = 0;      // where it was written, for reports
  std::string text;  // the step as an operator would say it
};

struct Scenario {
  std::string path;
  int version = 1;
  std::string name;
  std::uint64_t seed = 1;
  std::string terrain = "flat";
  int terrain_line = 0, emulator_profile_line = 0;  // where they were written, for messages
  double start_x_m = 0, start_y_m = 0, start_heading_deg = 0;
  PlannerConfig planner;
  TimingConfig timing;
  std::string flight = "native";                  // native | emulated
  std::string pose_estimate = "visual_odometry";  // visual_odometry (drifts) | perfect
  std::string emulator_profile = "rad750-200";
  double time_limit_s = 7200.0;
  std::vector<SequenceStep> sequence;
  struct Expect {
    std::string outcome;  // "" = any
    BudgetSet budgets;    // timing budgets (ground/ops/budget.hpp)
  } expect;
};

Scenario load_scenario(const std::string& path);

}  // namespace rp::ground
