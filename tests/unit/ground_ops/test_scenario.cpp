// Scenario loading: every shipped scenario parses; each kind of mistake names file, line and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "ground/ops/scenario.hpp"

namespace rp::ground {

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  const std::string path = write("scenario_under_test.yaml", text);
  try {
    load_scenario(path);
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    return msg.substr(msg.find(".yaml") + 5);  // drop the temp directory
  }
  return "no error";
}

const std::string kMinimal = "version: 1\nterrain: flat\nsequence:\n  - autonav_to: {x: 5, y: 0}\n";
}  // namespace

TEST(Scenario, ShippedScenariosParse) {
  for (const char* name : {"demo", "benign", "complex", "operator_sequence", "keep_out_detour"}) {
    const Scenario s =
        load_scenario(std::string(ROVERPIL_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.sequence.empty());
  }
}

TEST(Scenario, MinimalScenarioTakesTheDefaults) {
  const Scenario s = load_scenario(write("minimal.yaml", kMinimal));
  EXPECT_EQ(s.flight, "native");
  EXPECT_EQ(s.planner.min_evaluations, 250);
  EXPECT_DOUBLE_EQ(s.timing.drive_speed_mps, 0.042);
  ASSERT_EQ(s.sequence.size(), 1u);
  EXPECT_EQ(s.sequence[0].kind, SequenceStep::Kind::kAutonav);
  EXPECT_DOUBLE_EQ(s.sequence[0].tolerance_m, 1.0);
  EXPECT_EQ(s.sequence[0].line, 4);
}

TEST(Scenario, BlindStepsParse) {
  const Scenario s =
      load_scenario(write("blind.yaml",
                          "version: 1\nterrain: flat\nsequence:\n  - turn: -30\n  - straight: 2\n"
                          "  - arc: {curvature: 0.1, length: 3}\n"));
  ASSERT_EQ(s.sequence.size(), 3u);
  EXPECT_EQ(s.sequence[0].kind, SequenceStep::Kind::kDrive);
  EXPECT_EQ(s.sequence[0].maneuver.kind, Maneuver::Kind::kTurn);
  EXPECT_NEAR(s.sequence[0].maneuver.turn_rad, -30 * 3.14159265358979 / 180, 1e-12);
  EXPECT_DOUBLE_EQ(s.sequence[1].maneuver.length_m, 2);
  EXPECT_DOUBLE_EQ(s.sequence[2].maneuver.curvature_1pm, 0.1);
  EXPECT_EQ(s.sequence[2].text, "arc 0.1 1/m for 3 m");
}

TEST(Scenario, ZoneAndSetStepsParse) {
  const Scenario s = load_scenario(
      write("zones.yaml",
            "version: 1\nterrain: flat\nplanner: {min_evaluations: 300, tree: broad}\n"
            "timing: {nav_cpu_share: 0.5}\nsequence:\n"
            "  - keep_out: [[1, 1], [2, 1], [2, 2]]\n"
            "  - keep_in: [[-10, -10], [10, -10], [10, 10], [-10, 10]]\n"
            "  - set: {planner: {first_feasible: true}}\n"
            "  - set: {planner: {heuristic: gradient}, timing: {stereo_latency_s: 4}}\n"
            "  - keep_out: none\n"
            "  - autonav_to: {x: 5, y: 0}\n"));
  ASSERT_EQ(s.sequence.size(), 6u);
  EXPECT_EQ(s.sequence[0].kind, SequenceStep::Kind::kKeepOut);
  ASSERT_EQ(s.sequence[0].zone.size(), 3u);
  EXPECT_DOUBLE_EQ(s.sequence[0].zone[2].second, 2);
  EXPECT_EQ(s.sequence[1].kind, SequenceStep::Kind::kKeepIn);
  EXPECT_EQ(s.sequence[1].zone.size(), 4u);
  // Each set step holds the settings in force after it: the file's, then each change in turn.
  EXPECT_TRUE(s.sequence[2].planner.first_feasible);
  EXPECT_EQ(s.sequence[2].planner.min_evaluations, 300);
  EXPECT_EQ(s.sequence[2].planner.heuristic, "none");
  EXPECT_TRUE(s.sequence[3].planner.first_feasible);
  EXPECT_EQ(s.sequence[3].planner.heuristic, "gradient");
  EXPECT_DOUBLE_EQ(s.sequence[3].timing.stereo_latency_s, 4);
  EXPECT_DOUBLE_EQ(s.sequence[3].timing.nav_cpu_share, 0.5);
  EXPECT_TRUE(s.sequence[4].zone.empty());
}

TEST(Scenario, ZoneAndSetMistakesNameLineAndKey) {
  const std::string head = "version: 1\nterrain: flat\nsequence:\n";
  EXPECT_EQ(error_of(head + "  - keep_out: [[1, 1], [2, 1]]\n"),
            ":4: key 'keep_out': expected a polygon: a list of 3 to 16 [x, y] vertices (world "
            "frame, m), or none");
  EXPECT_EQ(error_of(head + "  - keep_in: [[1, 1], [2, 1], [2]]\n"),
            ":4: key 'keep_in': each vertex is [x, y]");
  std::string nine;
  for (int i = 0; i < 9; ++i) nine += "  - keep_out: [[0, 0], [1, 0], [0, 1]]\n";
  EXPECT_EQ(error_of(head + nine),
            ":12: key 'keep_out': more than 8 keep-out zones in force (clear them with keep_out: "
            "none)");
  EXPECT_EQ(error_of(head + "  - set: {planner: {tree: broad}}\n"),
            ":4: key 'set.planner.tree': the path tree is fixed at boot; set it in planner");
  EXPECT_EQ(error_of(head + "  - set: {timing: {drive_speed_mps: 0.1}}\n"),
            ":4: key 'set.timing.drive_speed_mps': fixed for the whole run; set it in timing");
  EXPECT_EQ(error_of(head + "  - set: {planner: {min_evaluations: -1}}\n").substr(0, 39),
            ":4: key 'set.planner.min_evaluations': ");
  EXPECT_EQ(error_of(head + "  - set: {colour: red}\n"), ":4: key 'set.colour': unknown key");
  EXPECT_EQ(error_of(head + "  - {turn: 5, straight: 1}\n"),
            ":4: key 'sequence': each step is a mapping with one command");
}

TEST(Scenario, MistakesNameLineAndKey) {
  EXPECT_EQ(error_of(kMinimal + "colour: red\n"), ":5: key 'colour': unknown key");
  EXPECT_EQ(error_of("version: 1\nterrain: flat\n"), ":1: key 'sequence': required key missing");
  EXPECT_EQ(error_of("version: 2\nterrain: flat\nsequence: [{turn: 1}]\n"),
            ":1: key 'version': this build reads version 1");
  EXPECT_EQ(error_of(kMinimal + "planner: {tree: wide}\n"),
            ":5: key 'planner.tree': 'wide' is not one of baseline, broad, deep");
  EXPECT_EQ(error_of(kMinimal + "timing:\n  drive_speed_mps: fast\n"),
            ":6: key 'timing.drive_speed_mps': 'fast' is not a number");
  EXPECT_EQ(error_of("version: 1\nterrain: flat\nsequence:\n  - hop: 3\n"),
            ":4: key 'sequence.hop': unknown command (expected autonav_to, turn, arc, straight, "
            "keep_out, keep_in, set)");
  EXPECT_EQ(error_of("version: 1\nterrain: flat\nsequence:\n  - arc: {length: 3}\n"),
            ":4: key 'arc.curvature': missing (arc needs curvature and length)");
  EXPECT_NE(error_of("version: 1\nterrain: [flat\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(error_of(kMinimal + "time_limit_s: -5\n").find("key 'time_limit_s': "),
            std::string::npos);
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), ScenarioError);
}

}  // namespace rp::ground
