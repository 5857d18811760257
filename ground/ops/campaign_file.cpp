#include "ground/ops/campaign_file.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "ground/ops/strict_yaml.hpp"
#include "ground/terrain/terrain.hpp"

namespace rp::ground {

namespace {

Range range(const YamlFile& f, const YAML::Node& n, const std::string& key, double lo, double hi) {
  if (!n.IsSequence() || n.size() != 2) f.fail(n, key, "expected [low, high]");
  const Range r{number(f, n[0], key, lo, hi), number(f, n[1], key, lo, hi)};
  if (r.lo > r.hi) f.fail(n, key, "low above high");
  return r;
}

void check_name(const YamlFile& f, const YAML::Node& at, const std::string& key,
                const std::string& name) {
  check_file_name(f, at, key, name);  // they become file names
}

// A mapping of named entries (`terrain_classes`, `variants`), each read by `read`.
template <class T, class F>
std::vector<T> named(const YamlFile& f, const YAML::Node& n, const std::string& key, F&& read) {
  if (!n.IsMap() || n.size() == 0) f.fail(n, key, "expected a mapping of named entries");
  std::vector<T> out;
  std::set<std::string> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) f.fail(kv.first, key, "a name must be a plain word");
    const std::string name = kv.first.Scalar(), at = key + "." + name;
    check_name(f, kv.first, at, name);
    if (!seen.insert(name).second) f.fail(kv.first, at, "given twice");
    out.push_back(read(name, at, kv.second));
  }
  return out;
}

CampaignClass terrain_class(const YamlFile& f, const std::string& name, const std::string& at,
                            const YAML::Node& n) {
  CampaignClass c;
  c.name = name;
  walk(f, n, at,
       {{"cfa", [&](const YAML::Node& v) { c.cfa = range(f, v, at + ".cfa", 0, 0.3); }},
        {"slope_deg",
         [&](const YAML::Node& v) { c.slope_deg = range(f, v, at + ".slope_deg", 0, 30); }},
        {"class",
         [&](const YAML::Node& v) {
           c.paper_class = v.as<std::string>();
           if (c.paper_class != "benign" && c.paper_class != "complex")
             f.fail(v, at + ".class", "expected benign or complex");
         }},
        {"cfa_scale",
         [&](const YAML::Node& v) { c.cfa_scale = number(f, v, at + ".cfa_scale", 1e-3, 1.0); }},
        {"slope_scale_deg",
         [&](const YAML::Node& v) {
           c.slope_scale_deg = number(f, v, at + ".slope_scale_deg", 0.1, 90.0);
         }}},
       {"cfa", "slope_deg"});
  // The ranges must be able to produce the class, or the draw would never end.
  const bool complex_possible = c.cfa.hi > 0.07 || c.slope_deg.hi > 15.0;
  const bool benign_possible = c.cfa.lo <= 0.07 && c.slope_deg.lo <= 15.0;
  if ((c.paper_class == "complex" && !complex_possible) ||
      (c.paper_class == "benign" && !benign_possible))
    f.fail(n, at + ".class", "the cfa and slope_deg ranges hold no " + c.paper_class + " terrain");
  return c;
}

Variant variant(const YamlFile& f, const std::string& name, const std::string& at,
                const YAML::Node& n) {
  Variant v;
  v.name = name;
  walk(f, n, at,
       {{"heuristic",
         [&](const YAML::Node& x) {
           v.heuristic = text(f, x, at + ".heuristic", {"none", "gradient", "learned"});
         }},
        {"tree",
         [&](const YAML::Node& x) {
           v.tree = text(f, x, at + ".tree", {"baseline", "broad", "deep"});
         }},
        {"min_evaluations",
         [&](const YAML::Node& x) {
           v.min_evaluations =
               static_cast<int>(whole_number(f, x, at + ".min_evaluations", 0, 1e6));
         }},
        {"first_feasible",
         [&](const YAML::Node& x) { v.first_feasible = boolean(f, x, at + ".first_feasible"); }}});
  return v;
}

// A whole number as trial_name writes an index below `trials` ("0", "17"; not "07").
bool is_index(const std::string& s, int trials) {
  if (s.empty() || s.size() > 9 || (s.size() > 1 && s[0] == '0')) return false;
  for (char ch : s)
    if (ch < '0' || ch > '9') return false;
  return std::stoi(s) < trials;
}

// Two trials may not share a name: class "a_0_x" with variant "v" and class "a" with variant
// "x_0_v" both give a_0_x_0_v. An index holds no '_', so within one class names differ; across
// classes C and C_REST, "C_i_V1" equals "C_REST_j_V2" exactly when REST = "i" or "i_T" and
// V1 = ["T_"] "j_" V2. Checked that way, without listing trials x classes x variants names.
void check_trial_names(const YamlFile& f, const YAML::Node& variants, const Campaign& c) {
  for (const CampaignClass& a : c.classes)
    for (const CampaignClass& b : c.classes) {
      if (b.name.size() <= a.name.size() + 1 || b.name.compare(0, a.name.size() + 1, a.name + "_"))
        continue;
      const std::string rest = b.name.substr(a.name.size() + 1);
      const std::size_t cut = rest.find('_');
      const std::string i = rest.substr(0, cut);
      const std::string prefix = cut == std::string::npos ? "" : rest.substr(cut + 1) + "_";
      if (!is_index(i, c.trials)) continue;
      for (const auto& kv : variants)
        for (const Variant& v2 : c.variants) {
          const std::string v1 = kv.first.Scalar(), tail = "_" + v2.name;
          if (v1.size() <= prefix.size() + tail.size() || v1.compare(0, prefix.size(), prefix) ||
              v1.compare(v1.size() - tail.size(), tail.size(), tail))
            continue;
          const std::string j = v1.substr(prefix.size(), v1.size() - prefix.size() - tail.size());
          if (!is_index(j, c.trials)) continue;
          f.fail(kv.first, "variants." + v1,
                 "class '" + a.name + "' with variant '" + v1 + "' and class '" + b.name +
                     "' with variant '" + v2.name + "' both name trial " +
                     trial_name(a.name, std::stoi(i), v1) + ": rename one");
        }
    }
}

}  // namespace

std::string trial_name(const std::string& cls, int index, const std::string& variant) {
  return cls + "_" + std::to_string(index) + "_" + variant;
}

Campaign load_campaign(const std::string& file) {
  const YamlFile f(file);
  const YAML::Node root = f.load();
  Campaign c;
  walk(f, root, "",
       {{"version",
         [&](const YAML::Node& v) {
           if (whole_number(f, v, "version", 1, 1e9) != 1)
             f.fail(v, "version", "this build reads version 1");
         }},
        {"name", [&](const YAML::Node& v) { c.name = text(f, v, "name"); }},
        {"flight",
         [&](const YAML::Node& v) {
           c.flight = text(f, v, "flight", {"native", "emulated"});
         }},
        {"trials",
         [&](const YAML::Node& v) {
           c.trials = static_cast<int>(whole_number(f, v, "trials", 1, 10000));
         }},
        {"goal_m", [&](const YAML::Node& v) { c.goal_m = number(f, v, "goal_m", 2, 90); }},
        {"time_limit_s",
         [&](const YAML::Node& v) { c.time_limit_s = number(f, v, "time_limit_s", 1, 1e7); }},
        {"seed",
         [&](const YAML::Node& v) {
           c.seed = static_cast<std::uint64_t>(whole_number(f, v, "seed", 0, 1e15));
         }},
        {"terrain_classes",
         [&](const YAML::Node& v) {
           c.classes = named<CampaignClass>(f, v, "terrain_classes",
                                            [&](auto&&... a) { return terrain_class(f, a...); });
         }},
        {"variants",
         [&](const YAML::Node& v) {
           c.variants =
               named<Variant>(f, v, "variants", [&](auto&&... a) { return variant(f, a...); });
         }}},
       {"version", "terrain_classes", "variants"});
  check_name(f, root, "name", c.name);  // it names the output folder
  check_trial_names(f, root["variants"], c);
  return c;
}

bool in_paper_class(const CampaignClass& tc, double cfa, double slope) {
  if (tc.paper_class.empty()) return true;
  const bool benign = classify_terrain(cfa, slope) == TerrainClass::kBenign;
  return tc.paper_class == "benign" ? benign : !benign;
}

double terrain_weight(const CampaignClass& tc, double cfa, double slope) {
  return std::exp(-std::max(0.0, cfa - 0.07) / tc.cfa_scale) *
         std::exp(-std::max(0.0, slope - 15.0) / tc.slope_scale_deg);
}

std::pair<double, double> wilson95(double p, double n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054, z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + 0.25 * z2n / n) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace rp::ground
