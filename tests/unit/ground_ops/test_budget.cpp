// Timing budgets (ground/ops/budget.hpp): each statistic, the cycle it names, the margin, the
// failure message, and the clocks that cannot measure a budget — on hand-made cycles whose
// answers are worked out below.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ground/ops/budget.hpp"
#include "ground/ops/scenario.hpp"

namespace rp::ground {

namespace {

// Ten cycles: planning 1..10 s in the order below, budget 8 s each, cycle 1 uncounted (the rover
// stood at the start); the ACE phase is half the planning time, the map phase 0.1 s.
TimingSeries ten_cycles() {
  const double planning[10] = {3, 1, 9, 2, 10, 4, 5, 6, 7, 8};
  TimingSeries s;
  for (int i = 0; i < 10; ++i) {
    TimingRow r;
    r.cycle = static_cast<std::uint32_t>(i + 1);
    r.counted = i > 0;
    r.planning_s = planning[i];
    r.budget_s = 8;
    r.stopped_s = planning[i] > 8 ? planning[i] - 8 : 0;  // cycles 3 (9 s) and 5 (10 s) stop
    r.phase_s[phase_index("map")] = 0.1;
    r.phase_s[phase_index("ace")] = planning[i] / 2;
    r.ace_evaluations = static_cast<int>(100 * planning[i]);
    s.rows.push_back(r);
  }
  return s;
}

BudgetResult one(const std::string& quantity, const std::string& stat, double limit,
                 const TimingSeries& s, bool allow = false) {
  BudgetSet set;
  set.allow_ace_count_clock = allow;
  set.budgets.push_back({quantity, stat, limit, 0});
  return check_budgets(set, s).front();
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(Budget, PlanningPercentilesNameTheCycleBeyondThem) {
  const TimingSeries s = ten_cycles();
  // Sorted planning 1..10: p95 lies at rank 8.55, between 9 s (cycle 3) and 10 s (cycle 5).
  const BudgetResult p95 = one("planning", "p95", 9.5, s);
  EXPECT_TRUE(p95.measured);
  EXPECT_DOUBLE_EQ(p95.value, 9.55);
  EXPECT_EQ(p95.cycle, 5u);
  EXPECT_NEAR(p95.margin, -0.05, 1e-12);
  EXPECT_FALSE(p95.met);
  const BudgetResult max = one("planning", "max", 10, s);
  EXPECT_TRUE(max.met);  // at the limit is inside it
  EXPECT_EQ(max.cycle, 5u);
  EXPECT_DOUBLE_EQ(max.margin, 0);
}

TEST(Budget, PhaseStatistics) {
  const TimingSeries s = ten_cycles();
  // ACE sorted: 0.5 (cycle 2) 1 (4) 1.5 (1) 2 (6) 2.5 (7) 3 (8) 3.5 (9) 4 (10) 4.5 (3) 5 (5).
  const BudgetResult p50 = one("ace", "p50", 3, s);  // rank 4.5: 2.75 s, next rank up cycle 8
  EXPECT_DOUBLE_EQ(p50.value, 2.75);
  EXPECT_EQ(p50.cycle, 8u);
  EXPECT_DOUBLE_EQ(p50.margin, 0.25);
  EXPECT_TRUE(p50.met);
  const BudgetResult map = one("map", "max", 0.05, s);
  EXPECT_DOUBLE_EQ(map.value, 0.1);
  EXPECT_EQ(map.cycle, 1u);  // all equal: the first cycle
  EXPECT_FALSE(map.met);
}

TEST(Budget, SlackAndStopsCountOnlyDrivenCycles) {
  const TimingSeries s = ten_cycles();
  // Slack of cycles 2..10 (8 s - planning): 7 -1 6 -2 4 3 2 1 0; sorted -2 (5) -1 (3) 0 (10) ...
  const BudgetResult min = one("slack", "min", -1, s);
  EXPECT_DOUBLE_EQ(min.value, -2);
  EXPECT_EQ(min.cycle, 5u);
  EXPECT_DOUBLE_EQ(min.margin, -1);
  EXPECT_FALSE(min.met);
  const BudgetResult p5 = one("slack", "p5", -2, s);  // rank 0.4: -1.6 s, next rank down cycle 5
  EXPECT_DOUBLE_EQ(p5.value, -1.6);
  EXPECT_EQ(p5.cycle, 5u);
  EXPECT_TRUE(p5.met);
  const BudgetResult rate = one("overthink_rate_time", "", 0.2, s);  // 2 of 9 stopped
  EXPECT_DOUBLE_EQ(rate.value, 2.0 / 9.0);
  EXPECT_EQ(rate.cycle, 5u);  // the longest stop
  EXPECT_FALSE(rate.met);
  const BudgetResult total = one("stopped_time_s", "", 3, s);  // 1 s + 2 s
  EXPECT_DOUBLE_EQ(total.value, 3);
  EXPECT_TRUE(total.met);
}

TEST(Budget, FailureMessageNamesBudgetValueLimitAndCycle) {
  const BudgetResult r = one("planning", "p95", 9.5, ten_cycles());
  EXPECT_EQ(r.why, "budget planning p95: 9.55 s at cycle 5 is over its limit 9.5 s by 0.05 s");
  EXPECT_EQ(failure_message(one("slack", "min", -1, ten_cycles())),
            "budget slack min: -2 s at cycle 5 is under its limit -1 s by 1 s");
}

TEST(Budget, NativeClockNeedsPermissionAndHasNoMapPhase) {
  TimingSeries s = ten_cycles();
  s.emulated = false;
  const BudgetResult refused = one("planning", "p95", 20, s);
  EXPECT_FALSE(refused.measured);
  EXPECT_TRUE(refused.clock_refused);
  EXPECT_FALSE(refused.met);
  EXPECT_NE(refused.why.find("allow_ace_count_clock"), std::string::npos) << refused.why;
  EXPECT_TRUE(one("planning", "p95", 20, s, true).met);
  EXPECT_TRUE(one("ace", "max", 20, s, true).met);
  const BudgetResult map = one("map", "max", 20, s, true);
  EXPECT_TRUE(map.clock_refused);
  EXPECT_NE(map.why.find("no map phase"), std::string::npos) << map.why;
}

TEST(Budget, NoCycleToMeasureIsAFailureNotAPass) {
  TimingSeries s = ten_cycles();
  for (auto& r : s.rows) r.counted = false;
  const BudgetResult r = one("slack", "min", 0, s);
  EXPECT_FALSE(r.measured);
  EXPECT_FALSE(r.clock_refused);
  EXPECT_FALSE(r.met);
}

TEST(Budget, ScenarioBudgetsParse) {
  const Scenario sc = load_scenario(
      write("budgets.yaml",
            "version: 1\nterrain: flat\nsequence:\n  - autonav_to: {x: 5, y: 0}\nexpect:\n"
            "  budgets:\n    allow_ace_count_clock: true\n    ace: {p95_s: 4, max_s: 6}\n"
            "    planning: {p95_s: 13.8}\n    slack: {min_s: -2.5}\n"
            "    overthink_rate_time: 0.1\n    stopped_time_s: 30\n"));
  const BudgetSet& b = sc.expect.budgets;
  EXPECT_TRUE(b.allow_ace_count_clock);
  ASSERT_EQ(b.budgets.size(), 6u);
  EXPECT_EQ(b.budgets[0].name(), "ace p95");
  EXPECT_EQ(b.budgets[0].key(), "expect.budgets.ace.p95_s");
  EXPECT_EQ(b.budgets[0].line, 8);
  EXPECT_EQ(b.budgets[3].name(), "slack min");
  EXPECT_TRUE(b.budgets[3].lower_limit());
  EXPECT_DOUBLE_EQ(b.budgets[3].limit, -2.5);
  EXPECT_EQ(b.budgets[5].key(), "expect.budgets.stopped_time_s");
}

TEST(Budget, BudgetMistakesNameLineAndKey) {
  const std::string head =
      "version: 1\nterrain: flat\nsequence:\n  - autonav_to: {x: 5, y: 0}\nexpect:\n  budgets:\n";
  auto error_of = [&](const std::string& tail) {
    try {
      load_scenario(write("bad_budget.yaml", head + tail));
    } catch (const ScenarioError& e) {
      const std::string m = e.what();
      return m.substr(m.find(".yaml") + 5);
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("    map: {p99_s: 1}\n"), ":7: key 'expect.budgets.map.p99_s': unknown key");
  EXPECT_EQ(error_of("    inference: {p95_s: 1}\n"),
            ":7: key 'expect.budgets.inference': unknown key");
  EXPECT_EQ(error_of("    overthink_rate_time: 1.5\n"),
            ":7: key 'expect.budgets.overthink_rate_time': 1.5 is outside [0, 1]");
  EXPECT_EQ(error_of("    planning: {max_s: -1}\n"),
            ":7: key 'expect.budgets.planning.max_s': -1 is outside [0, 1000000]");
}

}  // namespace rp::ground
