#pragma once
// Campaign files (docs/scenario-format.md, "Campaigns"): Monte Carlo trials per terrain class and
// planner variant. Strict like scenarios: each mistake is a ScenarioError naming file:line:key.
#include <cstdint>
#include <string>
#include <utility>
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
struct CampaignClass {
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
  std::vector<CampaignClass> classes;
  std::vector<Variant> variants;
};

// Also refuses two (class, trial, variant) that would share a trial folder (trial_name).
Campaign load_campaign(const std::string& file);

// A trial's name, which names its scenario file and run folder: CLASS_INDEX_VARIANT.
std::string trial_name(const std::string& cls, int index, const std::string& variant);

// Whether (cfa, slope) belongs to the class's paper class (always, when it names none).
bool in_paper_class(const CampaignClass& tc, double cfa, double slope_deg);
// The trial weight of a terrain drawn for the class (the formula above).
double terrain_weight(const CampaignClass& tc, double cfa, double slope_deg);
// The Wilson score interval at 95 % for a share p of n trials: it stays inside [0, 1] and does
// not collapse to ± 0 at p = 0 or 1. For weighted trials pass Kish's effective sample size,
// (sum w)^2 / sum w^2. n <= 0 gives [0, 1].
std::pair<double, double> wilson95(double p, double n);

}  // namespace rp::ground
