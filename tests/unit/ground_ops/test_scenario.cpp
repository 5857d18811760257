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
  for (const char* name : {"demo", "benign", "complex", "operator_sequence"}) {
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
  EXPECT_DOUBLE_EQ(s.sequence[0].turn_deg, -30);
  EXPECT_DOUBLE_EQ(s.sequence[1].length_m, 2);
  EXPECT_DOUBLE_EQ(s.sequence[2].curvature_1pm, 0.1);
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
            ":4: key 'sequence.hop': unknown command (expected autonav_to, turn, arc, straight)");
  EXPECT_EQ(error_of("version: 1\nterrain: flat\nsequence:\n  - arc: {length: 3}\n"),
            ":4: key 'arc.curvature': required key missing");
  EXPECT_NE(error_of("version: 1\nterrain: [flat\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(error_of(kMinimal + "time_limit_s: -5\n").find("key 'time_limit_s': "),
            std::string::npos);
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), ScenarioError);
}

}  // namespace rp::ground
