#include "ground/ops/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include "ground/ops/strict_yaml.hpp"
#include "ground/sim/sequence.hpp"

namespace rp::ground {

namespace {

// The planner keys; in a `set` step (`in_set`) the tree, fixed at boot, is refused.
Handlers planner_keys(const YamlFile& c, PlannerConfig& p, const std::string& at, bool in_set) {
  return {
      {"heuristic",
       [&, at](const YAML::Node& v) {
         p.heuristic = text(c, v, at + ".heuristic", {"none", "gradient", "learned"});
       }},
      {"tree",
       [&, at, in_set](const YAML::Node& v) {
         if (in_set) c.fail(v, at + ".tree", "the path tree is fixed at boot; set it in planner");
         p.tree = text(c, v, at + ".tree", {"baseline", "broad", "deep"});
       }},
      {"min_evaluations",
       [&, at](const YAML::Node& v) {
         p.min_evaluations = static_cast<int>(whole_number(c, v, at + ".min_evaluations", 0, 1e6));
       }},
      {"first_feasible",
       [&, at](const YAML::Node& v) { p.first_feasible = boolean(c, v, at + ".first_feasible"); }}};
}

// The timing keys; a `set` step may change only what the ground applies per cycle.
Handlers timing_keys(const YamlFile& c, TimingConfig& t, const std::string& at, bool in_set) {
  auto field = [&c, at, in_set](double& into, const char* key, double lo, double hi,
                                bool settable) {
    return [&c, &into, at, key, lo, hi, settable, in_set](const YAML::Node& v) {
      if (in_set && !settable)
        c.fail(v, at + "." + key, "fixed for the whole run; set it in timing");
      into = number(c, v, at + "." + key, lo, hi);
    };
  };
  return {{"drive_speed_mps", field(t.drive_speed_mps, "drive_speed_mps", 0.001, 1, false)},
          {"turn_rate_deg_s", field(t.turn_rate_deg_s, "turn_rate_deg_s", 0.01, 90, false)},
          {"stereo_latency_s", field(t.stereo_latency_s, "stereo_latency_s", 0, 600, true)},
          {"ace_seconds", field(t.ace_seconds, "ace_seconds", 0, 10, false)},
          {"overhead_seconds", field(t.overhead_seconds, "overhead_seconds", 0, 600, false)},
          {"nav_cpu_share", field(t.nav_cpu_share, "nav_cpu_share", 0.01, 1, true)},
          {"watchdog_s", field(t.watchdog_s, "watchdog_s", 1, 3600, false)}};
}

// `[[x, y], ...]` with 3..16 vertices, or `none` (an empty zone: clear).
ZonePolygon zone(const YamlFile& c, const YAML::Node& n, const std::string& key) {
  if (n.IsScalar() && n.Scalar() == "none") return {};
  if (!n.IsSequence() || n.size() < 3 || n.size() > static_cast<std::size_t>(kMaxZoneVertices))
    c.fail(n, key,
           "expected a polygon: a list of 3 to 16 [x, y] vertices (world frame, m), or none");
  ZonePolygon out;
  for (const auto& v : n) {
    if (!v.IsSequence() || v.size() != 2) c.fail(v, key, "each vertex is [x, y]");
    out.emplace_back(number(c, v[0], key, -1e5, 1e5), number(c, v[1], key, -1e5, 1e5));
  }
  return out;
}

// The sequence as the run executes it; `set` steps record the settings in force after them.
class StepParser {
 public:
  StepParser(const YamlFile& c, const Scenario& s)
      : c_(c), planner_(s.planner), timing_(s.timing) {}

  SequenceStep parse(const YAML::Node& n) {
    if (!n.IsMap() || n.size() != 1)
      c_.fail(n, "sequence", "each step is a mapping with one command");
    SequenceStep s;
    SequenceCommand drive;
    try {
      if (parse_drive_command(n, c_.file(), drive)) {
        s.kind = SequenceStep::Kind::kDrive;
        s.maneuver = drive.maneuver;
        s.line = drive.line;
        s.text = drive.text;
        return s;
      }
    } catch (const SequenceError& e) {
      throw ScenarioError(e.what());
    }
    if (!n.begin()->first.IsScalar())
      c_.fail(n.begin()->first, "sequence", "a command must be a plain word");
    const std::string cmd = n.begin()->first.Scalar();
    const YAML::Node v = n.begin()->second;
    s.line = n.Mark().line + 1;
    s.text = cmd;
    if (cmd == "autonav_to")
      autonav(s, v);
    else if (cmd == "keep_out" || cmd == "keep_in")
      zone_step(s, cmd, v);
    else if (cmd == "set")
      set(s, v);
    else
      c_.fail(n.begin()->first, "sequence." + cmd,
              "unknown command (expected autonav_to, turn, arc, straight, keep_out, keep_in, set)");
    return s;
  }

 private:
  void autonav(SequenceStep& s, const YAML::Node& v) {
    s.kind = SequenceStep::Kind::kAutonav;
    walk(c_, v, "autonav_to",
         {{"x", [&](const YAML::Node& x) { s.x_m = number(c_, x, "autonav_to.x", -1e5, 1e5); }},
          {"y", [&](const YAML::Node& x) { s.y_m = number(c_, x, "autonav_to.y", -1e5, 1e5); }},
          {"tolerance",
           [&](const YAML::Node& x) {
             s.tolerance_m = number(c_, x, "autonav_to.tolerance", 0.1, 100);
           }},
          {"max_distance_m",
           [&](const YAML::Node& x) {
             s.max_distance_m = number(c_, x, "autonav_to.max_distance_m", 0.1, 1e5);
           }}},
         {"x", "y"});
  }

  void zone_step(SequenceStep& s, const std::string& cmd, const YAML::Node& v) {
    s.zone = zone(c_, v, cmd);
    if (cmd == "keep_in") {
      s.kind = SequenceStep::Kind::kKeepIn;
      return;
    }
    s.kind = SequenceStep::Kind::kKeepOut;
    keep_outs_ = s.zone.empty() ? 0 : keep_outs_ + 1;
    if (keep_outs_ > kMaxKeepOutZones)
      c_.fail(v, cmd, "more than 8 keep-out zones in force (clear them with keep_out: none)");
  }

  void set(SequenceStep& s, const YAML::Node& v) {
    s.kind = SequenceStep::Kind::kSet;
    walk(c_, v, "set",
         {{"planner",
           [&](const YAML::Node& x) {
             walk(c_, x, "set.planner", planner_keys(c_, planner_, "set.planner", true));
           }},
          {"timing", [&](const YAML::Node& x) {
             walk(c_, x, "set.timing", timing_keys(c_, timing_, "set.timing", true));
           }}});
    s.planner = planner_;
    s.timing = timing_;
  }

  const YamlFile& c_;
  PlannerConfig planner_;
  TimingConfig timing_;
  int keep_outs_ = 0;
};

}  // namespace

Scenario load_scenario(const std::string& path) {
  const YamlFile c(path);
  const YAML::Node root = c.load();
  Scenario s;
  s.path = path;
  YAML::Node sequence;
  walk(c, root, "",
       {{"version",
         [&](const YAML::Node& n) {
           s.version = static_cast<int>(whole_number(c, n, "version", 1, 1e9));
           if (s.version != 1) c.fail(n, "version", "this build reads version 1");
         }},
        {"name",
         [&](const YAML::Node& n) {
           s.name = text(c, n, "name");
           check_file_name(c, n, "name", s.name);
         }},
        {"seed",
         [&](const YAML::Node& n) {
           s.seed = static_cast<std::uint64_t>(whole_number(c, n, "seed", 0, 9007199254740992.0));
         }},
        {"terrain",
         [&](const YAML::Node& n) {
           s.terrain = text(c, n, "terrain");
           s.terrain_line = n.Mark().line + 1;
         }},
        {"flight",
         [&](const YAML::Node& n) {
           s.flight = text(c, n, "flight", {"native", "emulated"});
         }},
        {"pose_estimate",
         [&](const YAML::Node& n) {
           s.pose_estimate = text(c, n, "pose_estimate", {"visual_odometry", "perfect"});
         }},
        {"emulator_profile",
         [&](const YAML::Node& n) {
           s.emulator_profile = text(c, n, "emulator_profile");
           s.emulator_profile_line = n.Mark().line + 1;
         }},
        {"time_limit_s",
         [&](const YAML::Node& n) { s.time_limit_s = number(c, n, "time_limit_s", 1, 1e7); }},
        {"start",
         [&](const YAML::Node& n) {
           walk(c, n, "start",
                {{"x",
                  [&](const YAML::Node& v) { s.start_x_m = number(c, v, "start.x", -1e5, 1e5); }},
                 {"y",
                  [&](const YAML::Node& v) { s.start_y_m = number(c, v, "start.y", -1e5, 1e5); }},
                 {"heading_deg", [&](const YAML::Node& v) {
                    s.start_heading_deg = number(c, v, "start.heading_deg", -360, 360);
                  }}});
         }},
        {"planner",
         [&](const YAML::Node& n) {
           walk(c, n, "planner", planner_keys(c, s.planner, "planner", false));
         }},
        {"timing",
         [&](const YAML::Node& n) {
           walk(c, n, "timing", timing_keys(c, s.timing, "timing", false));
         }},
        {"sequence",
         [&](const YAML::Node& n) {
           if (!n.IsSequence() || n.size() == 0)
             c.fail(n, "sequence", "expected a non-empty list of steps");
           sequence.reset(n);
         }},
        {"expect",
         [&](const YAML::Node& n) {
           walk(c, n, "expect",
                {{"outcome",
                  [&](const YAML::Node& v) {
                    s.expect.outcome =
                        text(c, v, "expect.outcome",
                             {"reached_goal", "no_feasible_path", "timeout", "distance_limit",
                              "safety_violation", "flight_unresponsive"});
                  }},
                 {"budgets", [&](const YAML::Node& v) { parse_budgets(c, v, s.expect.budgets); }}});
         }}},
       {"version", "terrain", "sequence"});
  // The steps are read last: `set` steps start from the planner and timing sections wherever
  // those appear in the file.
  StepParser steps(c, s);
  for (const auto& st : sequence) s.sequence.push_back(steps.parse(st));
  return s;
}

}  // namespace rp::ground
