#pragma once
// Scenario files (docs/scenario-format.md): YAML, versioned, strict. An unknown key, a missing
// required key or a bad value is a ScenarioError naming the file, the line and the key.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rp::ground {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SequenceStep {
  enum class Kind { kAutonav, kTurn, kArc, kStraight };
  Kind kind = Kind::kAutonav;
  double x_m = 0, y_m = 0, tolerance_m = 1.0;  // autonav_to
  double turn_deg = 0;                         // turn
  double curvature_1pm = 0, length_m = 0;      // arc, straight
  int line = 0;                                // where it was written, for reports
};

struct Scenario {
  std::string path;
  int version = 1;
  std::string name;
  std::uint64_t seed = 1;
  std::string terrain = "flat";
  double start_x_m = 0, start_y_m = 0, start_heading_deg = 0;
  struct Planner {
    std::string heuristic = "none";  // none | gradient
    std::string tree = "baseline";   // baseline | broad | deep
    int min_evaluations = 250;       // FACTS §1 [A]
    bool first_feasible = false;
  } planner;
  struct Timing {
    double drive_speed_mps = 0.042;  // FACTS §1
    double turn_rate_deg_s = 1.5;    // FACTS §1
    double stereo_latency_s = 10.0;  // FACTS §1
    double ace_seconds = 0.015;      // FACTS §1: 10-20 ms per ACE on the RAD750 (native model)
    double overhead_seconds = 0.5;   // [A] non-ACE planning time (native model)
    double nav_cpu_share = 1.0;      // share of the CPU given to navigation (0, 1]
    double watchdog_s = 120.0;       // host seconds to wait for a command
  } timing;
  std::string flight = "native";  // native | emulated
  std::string emulator_profile = "rad750-200";
  double time_limit_s = 7200.0;
  std::vector<SequenceStep> sequence;
  struct Expect {
    std::string outcome;             // "" = any
    double max_planning_p95_s = -1;  // < 0 = unchecked
    double max_overthink_rate = -1;
  } expect;
};

Scenario load_scenario(const std::string& path);

}  // namespace rp::ground
