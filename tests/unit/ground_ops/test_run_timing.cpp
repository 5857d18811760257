// A stored run read back for `roverpil budget` (ground/ops/run_timing.hpp): columns by name, the
// CPU share stretching the phases, the native ACE-count model of the ACE phase, and a garbled
// cell named by file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ground/ops/run_timing.hpp"

namespace rp::ground {

namespace {

std::string run_dir(const std::string& name, const std::string& mode, const std::string& rows) {
  const std::string dir = testing::TempDir() + name;
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/summary.json")
      << "{\"flight_mode\": \"" << mode << "\", \"budgets\": {\"ace_seconds\": 0.015}}\n";
  // Columns in an order of their own: the reader goes by name.
  std::ofstream(dir + "/cycles.csv")
      << "ace_s,cycle,counted,planning_time_s,budget_s,stopped_s,ace_evaluations,map_s,"
         "terrain_analysis_s,ranking_s,nav_cpu_share,heuristic_s\n"
      << rows;
  return dir;
}

}  // namespace

TEST(RunTiming, EmulatedPhasesAreStretchedByTheCpuShare) {
  const TimingSeries s = read_timing_series(
      run_dir("emulated_run", "emulated", "1.5,7,1,4,6,0,200,0.2,0.3,0.1,0.5,0.1\n"));
  ASSERT_EQ(s.rows.size(), 1u);
  const TimingRow& r = s.rows[0];
  EXPECT_TRUE(s.emulated);
  EXPECT_EQ(r.cycle, 7u);
  EXPECT_TRUE(r.counted);
  EXPECT_DOUBLE_EQ(r.planning_s, 4);  // the ground's, already stretched
  EXPECT_DOUBLE_EQ(r.budget_s, 6);
  EXPECT_DOUBLE_EQ(r.phase_s[phase_index("map")], 0.4);  // 0.2 s of CPU at half the CPU
  EXPECT_DOUBLE_EQ(r.phase_s[phase_index("ace")], 3.0);
  EXPECT_DOUBLE_EQ(r.phase_s[phase_index("heuristic")], 0.2);
}

TEST(RunTiming, NativeAcePhaseIsTheAceCountModel) {
  const TimingSeries s =
      read_timing_series(run_dir("native_run", "native", "0,2,0,3.5,0,0,200,0,0,0,0.5,0\n"));
  EXPECT_FALSE(s.emulated);
  EXPECT_DOUBLE_EQ(s.ace_seconds, 0.015);
  EXPECT_DOUBLE_EQ(s.rows[0].phase_s[phase_index("ace")], 6.0);  // 200 x 15 ms at half the CPU
  EXPECT_FALSE(s.rows[0].counted);
}

TEST(RunTiming, GarbledCellNamesFileAndLine) {
  const std::string dir =
      run_dir("garbled_run", "emulated", "1,1,1,1,1,0,1,0,0,0,1,0\n1,2,1,fast,1,0,1,0,0,0,1,0\n");
  try {
    read_timing_series(dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/cycles.csv:3: not a number in column 4");
  }
}

}  // namespace rp::ground
