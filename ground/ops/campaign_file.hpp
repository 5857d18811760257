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

// A terrain class: CFA and slope drawn uniformly from their ranges, redrawn until the pair
// belongs to the paper's class when `class` is set (FACTS §1: benign = CFA <= 7 % and slope
// <= 15 deg, complex otherwise). Each trial carries a weight that makes terrain beyond the
// benign limits less likely, as the paper weights its classes (its weights are unpublished [A]):
//   w = exp(-max(0, cfa - 0.07) / cfa_scale) * exp(-max(0, slope - 15) / slope_scale_deg)
// (docs/validation.md, "Terrain weights").
struct TerrainClass {
  std::string name;
  Range cfa, slope_deg;
  std::string paper_class;  // "", "benign" or "complex"
  double cfa_scale = 0.05, slope_scale_deg = 5.0;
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
