#pragma once
// Campaign files (docs/scenario-format.md, "Campaigns"): Monte Carlo trials per terrain class and
// planner variant. Strict like scenarios: each mistake is a ScenarioError naming file:line:key.
#include <cstdint>
#include <string>
#include <vector>

namespace rp::ground {

struct Range {
  double lo = 0, hi = 0;
};

struct TerrainClass {
  std::string name;
  Range cfa, slope_deg;
};

struct Variant {
  std::string name, heuristic = "none", tree = "baseline";
  int min_evaluations = 250;
  bool first_feasible = false;
};

struct Campaign {
  std::string name = "campaign", flight = "native";
  int trials = 10;
  double goal_m = 30, time_limit_s = 3600;
  std::uint64_t seed = 1;
  std::vector<TerrainClass> classes;
  std::vector<Variant> variants;
};

Campaign load_campaign(const std::string& file);

}  // namespace rp::ground
