#pragma once
// Timing budgets (docs/scenario-format.md, "Timing budgets"): the limits a scenario's
// `expect.budgets` sets on its planning cycles — per phase p50/p95/max, total planning p95/max,
// slack min/p5, the overthink rate by emulated time and the total stopped time — and their check
// against a run's cycles. The same check runs at the end of a run (ground/ops/run.cpp) and again,
// from cycles.csv, in `roverpil budget`, so the two cannot disagree.
#include <cstdint>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace rp::ground {

class YamlFile;

// The planner's phases in CycleReport::phase_s order (interfaces/codec/messages.hpp), as the
// cycles.csv columns `NAME_s` and the budget keys name them.
constexpr const char* kPhaseNames[] = {"map", "terrain_analysis", "ranking", "ace", "heuristic"};
constexpr int kPhases = static_cast<int>(sizeof kPhaseNames / sizeof kPhaseNames[0]);
int phase_index(const std::string& name);  // -1 when not a phase

// One limit from the scenario. `quantity` is a phase name, "planning", "slack",
// "overthink_rate_time" or "stopped_time_s"; `statistic` is p50, p95, max (an upper limit), min or
// p5 (slack: a lower limit), or "" for the run-wide quantities.
struct BudgetSpec {
  std::string quantity, statistic;
  double limit = 0;
  int line = 0;               // where the scenario wrote it (0: not from a file)
  std::string name() const;   // "map p95", "slack min", "stopped_time_s"
  std::string key() const;    // as the scenario writes it: "expect.budgets.map.p95_s"
  bool lower_limit() const;   // true: the value must stay at or above the limit
  bool needs_phases() const;  // a phase budget
  const char* unit() const;   // "s" or "" (a share)
};

struct BudgetSet {
  std::vector<BudgetSpec> budgets;
  // The native flight has no emulated clock: its planning times are the ACE-count model
  // (n_ACE × ace_seconds + overhead). A scenario must allow that model for its budgets to be
  // checked in a native run; the model has no map, terrain-analysis or ranking phase at all.
  bool allow_ace_count_clock = false;
};

// Reads `expect.budgets` (strictly: unknown keys and out-of-range limits are errors).
void parse_budgets(const YamlFile& c, const YAML::Node& n, BudgetSet& out);

// Why the run's clock cannot measure the budget ("" when it can): every budget needs emulated
// time unless the scenario allows the ACE-count clock, and that clock has no map,
// terrain-analysis or ranking phase.
std::string clock_refusal(const BudgetSpec& b, const BudgetSet& set, bool emulated);

// A cycle as the budgets see it: seconds on the clock of the run (emulated, or the ACE-count
// model natively), phases already stretched by the navigation's CPU share.
struct TimingRow {
  std::uint32_t cycle = 0;
  bool counted = false;  // false for a segment's first cycle: the rover was standing anyway
  double planning_s = 0, budget_s = 0, stopped_s = 0;
  double phase_s[kPhases] = {};
  int ace_evaluations = 0;
};

struct TimingSeries {
  std::vector<TimingRow> rows;
  bool emulated = true;    // false: the native flight's ACE-count clock
  double ace_seconds = 0;  // the ACE-count model's cost of one evaluation (native runs)
};

struct BudgetResult {
  BudgetSpec spec;
  bool measured = false;       // false: the run cannot measure it (why says so; see clock_refused)
  bool clock_refused = false;  // unmeasured because of the clock: bad input, not a failure
  bool met = false;
  double value = 0, margin = 0;  // margin: how far inside the limit (negative: over it)
  std::uint32_t cycle = 0;       // the cycle that sets the value (0: none)
  std::string why;               // unmeasured: the reason; failed: the message
};

// Every budget checked against the series. A budget the run's clock cannot measure comes back
// unmeasured (a native run without allow_ace_count_clock, or a phase budget natively).
std::vector<BudgetResult> check_budgets(const BudgetSet& set, const TimingSeries& series);

// "budget map p95: 0.612 s at cycle 7 is over its limit 0.5 s by 0.112 s".
std::string failure_message(const BudgetResult& r);
// What an unmet budget says in expectations_failed: its failure message, or why it could not be
// measured ("budget slack min: no cycle to measure it on").
std::string unmet_text(const BudgetResult& r);

}  // namespace rp::ground
