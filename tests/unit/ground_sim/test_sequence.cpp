// Drive sequences: the three commands, and every kind of bad input named by file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ground/sim/sequence.hpp"

namespace rg = rp::ground;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The message of the SequenceError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    rg::parse_sequence(text, "seq.yaml");
  } catch (const rg::SequenceError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Sequence, ParsesTheThreeCommands) {
  const auto s = rg::parse_sequence(
      "# a comment\n- turn: 30\n- arc: {curvature: 0.1, length: 3}\n- straight: -1.5\n"
      "- arc:\n    length: 2\n    curvature: -0.05\n",
      "seq.yaml");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].maneuver.kind, rg::Maneuver::Kind::kTurn);
  EXPECT_NEAR(s[0].maneuver.turn_rad, 30 * kDeg, 1e-15);
  EXPECT_EQ(s[0].line, 2);
  EXPECT_DOUBLE_EQ(s[1].maneuver.curvature_1pm, 0.1);
  EXPECT_DOUBLE_EQ(s[1].maneuver.length_m, 3.0);
  EXPECT_EQ(s[2].maneuver.curvature_1pm, 0.0);
  EXPECT_DOUBLE_EQ(s[2].maneuver.length_m, -1.5);
  EXPECT_EQ(s[2].text, "straight -1.5 m");
  EXPECT_DOUBLE_EQ(s[3].maneuver.curvature_1pm, -0.05);
  EXPECT_EQ(s[3].line, 5);
}

TEST(Sequence, BadInputNamesFileLineAndKey) {
  EXPECT_EQ(error_of("- turn: 30\n- drive: 3\n"),
            "seq.yaml:2: key 'drive': unknown command (expected turn, arc, straight)");
  EXPECT_EQ(error_of("- turn: 30\n- straight: 3 m\n"),
            "seq.yaml:2: key 'straight': '3 m' is not a number");
  EXPECT_EQ(error_of("- arc: {curvature: 0.1, length: 3, speed: 2}\n"),
            "seq.yaml:1: key 'arc.speed': unknown key (expected curvature, length)");
  EXPECT_EQ(error_of("- straight: 1\n- arc: {length: 3}\n"),
            "seq.yaml:2: key 'arc.curvature': missing (arc needs curvature and length)");
  EXPECT_EQ(error_of("- turn: 400\n"), "seq.yaml:1: key 'turn': 400 is out of range [-360, 360]");
  EXPECT_EQ(error_of("- arc: {curvature: 11, length: 1}\n"),
            "seq.yaml:1: key 'arc.curvature': 11 is out of range [-10, 10]");
  EXPECT_EQ(error_of("- straight: .nan\n"),
            "seq.yaml:1: key 'straight': '.nan' is not a finite number");
  EXPECT_EQ(error_of("- straight: [1, 2]\n"), "seq.yaml:1: key 'straight': expected a number");
  EXPECT_EQ(error_of("- arc: 3\n"), "seq.yaml:1: key 'arc': expected {curvature: 1/M, length: M}");
  EXPECT_EQ(error_of("- turn: 10\n  straight: 2\n"),
            "seq.yaml:1: each item must be one command: turn, arc or straight");
  EXPECT_EQ(error_of("turn: 10\n"), "seq.yaml:1: expected a list of commands (- turn: DEG, ...)");
  EXPECT_EQ(error_of(""), "seq.yaml:1: no commands");
  EXPECT_EQ(error_of("- arc: {curvature: 0.1, length: 3, length: 4}\n"),
            "seq.yaml:1: key 'arc.length': given twice");
}

TEST(Sequence, MalformedYamlNamesTheLine) {
  const std::string e = error_of("- turn: 10\n- arc: {curvature: 0.1, length: 3\n- straight: 1\n");
  EXPECT_EQ(e.rfind("seq.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST(Sequence, AMissingFileIsNamed) {
  try {
    rg::load_sequence("/nonexistent/seq.yaml");
    FAIL();
  } catch (const rg::SequenceError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/seq.yaml: cannot be read");
  }
}

TEST(Sequence, TheShippedExampleLoads) {
  const auto s =
      rg::load_sequence(std::string(RP_SOURCE_DIR) + "/scenarios/sequences/example.yaml");
  EXPECT_GE(s.size(), 3u);
}
