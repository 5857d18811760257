#include "ground/ops/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>

namespace rp::ground {

namespace {

// Errors carry "FILE:LINE: key 'K': what".
class Ctx {
 public:
  explicit Ctx(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw ScenarioError(file_ + ":" + std::to_string(line) + ": key '" + key + "': " + what);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

using Handlers = std::map<std::string, std::function<void(const YAML::Node&)>>;

// Visits a mapping: every key must have a handler; `required` keys must appear.
void walk(const Ctx& c, const YAML::Node& map, const std::string& where, const Handlers& h,
          const std::set<std::string>& required = {}) {
  if (!map.IsMap()) c.fail(map, where, "expected a mapping");
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    const auto it = h.find(key);
    if (it == h.end()) c.fail(kv.first, where.empty() ? key : where + "." + key, "unknown key");
    if (!seen.insert(key).second) c.fail(kv.first, key, "given twice");
    it->second(kv.second);
  }
  for (const auto& r : required)
    if (!seen.count(r)) c.fail(map, where.empty() ? r : where + "." + r, "required key missing");
}

double number(const Ctx& c, const YAML::Node& n, const std::string& key, double lo, double hi) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    c.fail(n, key,
           "'" + (n.IsScalar() ? n.Scalar() : std::string("<not a scalar>")) + "' is not a number");
  if (v < lo || v > hi)
    c.fail(
        n, key,
        std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::string text(const Ctx& c, const YAML::Node& n, const std::string& key,
                 const std::set<std::string>& allowed = {}) {
  if (!n.IsScalar()) c.fail(n, key, "expected a string");
  const std::string s = n.Scalar();
  if (!allowed.empty() && !allowed.count(s)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    c.fail(n, key, "'" + s + "' is not one of " + list);
  }
  return s;
}

bool boolean(const Ctx& c, const YAML::Node& n, const std::string& key) {
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) c.fail(n, key, "expected true or false");
  return b;
}

SequenceStep step(const Ctx& c, const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1) c.fail(n, "sequence", "each step is a mapping with one command");
  const std::string cmd = n.begin()->first.as<std::string>();
  const YAML::Node v = n.begin()->second;
  SequenceStep s;
  s.line = n.Mark().line + 1;
  if (cmd == "autonav_to") {
    s.kind = SequenceStep::Kind::kAutonav;
    walk(c, v, "autonav_to",
         {{"x", [&](const YAML::Node& x) { s.x_m = number(c, x, "autonav_to.x", -1e5, 1e5); }},
          {"y", [&](const YAML::Node& x) { s.y_m = number(c, x, "autonav_to.y", -1e5, 1e5); }},
          {"tolerance",
           [&](const YAML::Node& x) {
             s.tolerance_m = number(c, x, "autonav_to.tolerance", 0.1, 100);
           }}},
         {"x", "y"});
  } else if (cmd == "turn") {
    s.kind = SequenceStep::Kind::kTurn;
    s.turn_deg = number(c, v, "turn", -360, 360);
  } else if (cmd == "straight") {
    s.kind = SequenceStep::Kind::kStraight;
    s.length_m = number(c, v, "straight", 0, 1000);
  } else if (cmd == "arc") {
    s.kind = SequenceStep::Kind::kArc;
    walk(c, v, "arc",
         {{"curvature",
           [&](const YAML::Node& x) { s.curvature_1pm = number(c, x, "arc.curvature", -10, 10); }},
          {"length",
           [&](const YAML::Node& x) { s.length_m = number(c, x, "arc.length", 0, 1000); }}},
         {"curvature", "length"});
  } else {
    c.fail(n.begin()->first, "sequence." + cmd,
           "unknown command (expected autonav_to, turn, arc, straight)");
  }
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const Ctx c(path);
  YAML::Node root;
  {
    std::ifstream probe(path);
    if (!probe) throw ScenarioError(path + ": cannot read the file");
  }
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) +
                        ": malformed YAML: " + e.msg);
  }
  Scenario s;
  s.path = path;
  Scenario::Planner& p = s.planner;
  Scenario::Timing& t = s.timing;
  walk(c, root, "",
       {{"version",
         [&](const YAML::Node& n) {
           s.version = static_cast<int>(number(c, n, "version", 1, 1e9));
           if (s.version != 1) c.fail(n, "version", "this build reads version 1");
         }},
        {"name", [&](const YAML::Node& n) { s.name = text(c, n, "name"); }},
        {"seed",
         [&](const YAML::Node& n) {
           s.seed = static_cast<std::uint64_t>(number(c, n, "seed", 0, 9007199254740992.0));
         }},
        {"terrain", [&](const YAML::Node& n) { s.terrain = text(c, n, "terrain"); }},
        {"flight",
         [&](const YAML::Node& n) {
           s.flight = text(c, n, "flight", {"native", "emulated"});
         }},
        {"emulator_profile",
         [&](const YAML::Node& n) { s.emulator_profile = text(c, n, "emulator_profile"); }},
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
           walk(c, n, "planner",
                {{"heuristic",
                  [&](const YAML::Node& v) {
                    p.heuristic = text(c, v, "planner.heuristic", {"none", "gradient"});
                  }},
                 {"tree",
                  [&](const YAML::Node& v) {
                    p.tree = text(c, v, "planner.tree", {"baseline", "broad", "deep"});
                  }},
                 {"min_evaluations",
                  [&](const YAML::Node& v) {
                    p.min_evaluations =
                        static_cast<int>(number(c, v, "planner.min_evaluations", 0, 1e6));
                  }},
                 {"first_feasible", [&](const YAML::Node& v) {
                    p.first_feasible = boolean(c, v, "planner.first_feasible");
                  }}});
         }},
        {"timing",
         [&](const YAML::Node& n) {
           walk(c, n, "timing",
                {{"drive_speed_mps",
                  [&](const YAML::Node& v) {
                    t.drive_speed_mps = number(c, v, "timing.drive_speed_mps", 0.001, 1);
                  }},
                 {"turn_rate_deg_s",
                  [&](const YAML::Node& v) {
                    t.turn_rate_deg_s = number(c, v, "timing.turn_rate_deg_s", 0.01, 90);
                  }},
                 {"stereo_latency_s",
                  [&](const YAML::Node& v) {
                    t.stereo_latency_s = number(c, v, "timing.stereo_latency_s", 0, 600);
                  }},
                 {"ace_seconds",
                  [&](const YAML::Node& v) {
                    t.ace_seconds = number(c, v, "timing.ace_seconds", 0, 10);
                  }},
                 {"overhead_seconds",
                  [&](const YAML::Node& v) {
                    t.overhead_seconds = number(c, v, "timing.overhead_seconds", 0, 600);
                  }},
                 {"nav_cpu_share",
                  [&](const YAML::Node& v) {
                    t.nav_cpu_share = number(c, v, "timing.nav_cpu_share", 0.01, 1);
                  }},
                 {"watchdog_s", [&](const YAML::Node& v) {
                    t.watchdog_s = number(c, v, "timing.watchdog_s", 1, 3600);
                  }}});
         }},
        {"sequence",
         [&](const YAML::Node& n) {
           if (!n.IsSequence() || n.size() == 0)
             c.fail(n, "sequence", "expected a non-empty list of steps");
           for (const auto& st : n) s.sequence.push_back(step(c, st));
         }},
        {"expect",
         [&](const YAML::Node& n) {
           walk(c, n, "expect",
                {{"outcome",
                  [&](const YAML::Node& v) {
                    s.expect.outcome = text(c, v, "expect.outcome",
                                            {"reached_goal", "no_feasible_path", "timeout",
                                             "safety_violation", "flight_unresponsive"});
                  }},
                 {"max_planning_p95_s",
                  [&](const YAML::Node& v) {
                    s.expect.max_planning_p95_s = number(c, v, "expect.max_planning_p95_s", 0, 1e6);
                  }},
                 {"max_overthink_rate", [&](const YAML::Node& v) {
                    s.expect.max_overthink_rate = number(c, v, "expect.max_overthink_rate", 0, 1);
                  }}});
         }}},
       {"version", "terrain", "sequence"});
  return s;
}

}  // namespace rp::ground
