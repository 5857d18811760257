// roverpil campaign CAMPAIGN.yaml [--jobs N] [--out DIR]
// Monte Carlo trials in the paper's manner (its "Experiments"): for each terrain class, `trials`
// random terrains (CFA, slope and aspect drawn from the class's ranges with the campaign's seed),
// each run once per planner variant on the same terrain, start and goal. Writes OUT/trials.csv
// (one row per run), OUT/campaign.json (per class and variant: success rate with its 95 % margin
// of error, path inefficiency, overthink rates, ACE evaluations, planning p95) and prints the
// table. Deterministic: the same file gives the same trials and, run after run, the same results.
// Exit 0 when every run ran, 3 if any could not, 2 on a malformed campaign.
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tools/args.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace {

using rp::tools::UsageError;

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

// "FILE:LINE: key 'K': what", as scenario errors read.
[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& key,
                       const std::string& what) {
  throw UsageError{file + ":" + std::to_string(at.Mark().line + 1) + ": key '" + key +
                   "': " + what};
}

double number(const std::string& file, const YAML::Node& n, const std::string& key, double lo,
              double hi) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) || v < lo ||
      v > hi)
    fail(file, n, key,
         "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

Range range(const std::string& file, const YAML::Node& n, const std::string& key, double lo,
            double hi) {
  if (!n.IsSequence() || n.size() != 2) fail(file, n, key, "expected [low, high]");
  const Range r{number(file, n[0], key, lo, hi), number(file, n[1], key, lo, hi)};
  if (r.lo > r.hi) fail(file, n, key, "low above high");
  return r;
}

template <class F>
void each_key(const std::string& file, const YAML::Node& map, const std::string& where,
              const std::set<std::string>& keys, F&& f) {
  if (!map.IsMap()) fail(file, map, where, "expected a mapping");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!keys.count(k)) fail(file, kv.first, where.empty() ? k : where + "." + k, "unknown key");
    f(k, kv.second);
  }
}

// Class and variant names become file names: letters, digits, '_' and '-' only.
void check_name(const std::string& file, const YAML::Node& at, const std::string& where,
                const std::string& name) {
  bool ok = !name.empty();
  for (char ch : name)
    ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
  if (!ok) fail(file, at, where + "." + name, "names may hold only letters, digits, '_' and '-'");
}

TerrainClass terrain_class(const std::string& file, const std::string& name, const YAML::Node& n) {
  check_name(file, n, "terrain_classes", name);
  TerrainClass c;
  c.name = name;
  bool cfa = false, slope = false;
  const std::string at = "terrain_classes." + name;
  each_key(file, n, at, {"cfa", "slope_deg"}, [&](const std::string& k, const YAML::Node& v) {
    if (k == "cfa") {
      c.cfa = range(file, v, at + ".cfa", 0, 0.3);
      cfa = true;
    } else {
      c.slope_deg = range(file, v, at + ".slope_deg", 0, 30);
      slope = true;
    }
  });
  if (!cfa || !slope) fail(file, n, at, "needs cfa and slope_deg");
  return c;
}

Variant variant(const std::string& file, const std::string& name, const YAML::Node& n) {
  check_name(file, n, "variants", name);
  Variant v;
  v.name = name;
  const std::string at = "variants." + name;
  each_key(file, n, at, {"heuristic", "tree", "min_evaluations", "first_feasible"},
           [&](const std::string& k, const YAML::Node& x) {
             if (k == "heuristic") v.heuristic = x.as<std::string>();
             if (k == "tree") v.tree = x.as<std::string>();
             if (k == "min_evaluations")
               v.min_evaluations = static_cast<int>(number(file, x, at + "." + k, 0, 1e6));
             if (k == "first_feasible") v.first_feasible = x.as<bool>();
           });
  if (v.heuristic != "none" && v.heuristic != "gradient")
    fail(file, n, at + ".heuristic", "none or gradient");
  if (v.tree != "baseline" && v.tree != "broad" && v.tree != "deep")
    fail(file, n, at + ".tree", "baseline, broad or deep");
  return v;
}

Campaign parse_campaign(const std::string& file, const YAML::Node& root);

Campaign load_campaign(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw UsageError{file + ": cannot read the file"};
  } catch (const YAML::Exception& e) {
    throw UsageError{file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg};
  }
  try {
    return parse_campaign(file, root);
  } catch (const YAML::Exception& e) {  // a value of the wrong type
    throw UsageError{file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
}

Campaign parse_campaign(const std::string& file, const YAML::Node& root) {
  Campaign c;
  const std::set<std::string> keys = {"version", "name",         "flight", "trials",
                                      "goal_m",  "time_limit_s", "seed",   "terrain_classes",
                                      "variants"};
  each_key(file, root, "", keys, [&](const std::string& k, const YAML::Node& v) {
    if (k == "version" && v.as<std::string>() != "1")
      fail(file, v, k, "this build reads version 1");
    if (k == "name") c.name = v.as<std::string>();
    if (k == "flight") c.flight = v.as<std::string>();
    if (k == "trials") c.trials = static_cast<int>(number(file, v, k, 1, 10000));
    if (k == "goal_m") c.goal_m = number(file, v, k, 2, 90);
    if (k == "time_limit_s") c.time_limit_s = number(file, v, k, 1, 1e7);
    if (k == "seed") c.seed = static_cast<std::uint64_t>(number(file, v, k, 0, 1e15));
    if (k == "terrain_classes" && v.IsMap())
      for (const auto& kv : v)
        c.classes.push_back(terrain_class(file, kv.first.as<std::string>(), kv.second));
    if (k == "variants" && v.IsMap())
      for (const auto& kv : v)
        c.variants.push_back(variant(file, kv.first.as<std::string>(), kv.second));
  });
  if (c.flight != "native" && c.flight != "emulated")
    fail(file, root, "flight", "native or emulated");
  if (c.classes.empty()) fail(file, root, "terrain_classes", "required: at least one class");
  if (c.variants.empty()) fail(file, root, "variants", "required: at least one variant");
  return c;
}

// SplitMix64: a fixed, portable sequence (std:: distributions differ between libraries).
struct Draw {
  std::uint64_t state;
  double uniform(const Range& r) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return r.lo + (r.hi - r.lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

struct Trial {
  std::string cls, variant;
  int index = 0;
  std::string terrain;
  std::uint64_t seed = 0;
};

// One scenario file per (class, trial, variant); the terrain depends on (class, trial) only, so
// the variants meet the same ground.
std::vector<Trial> make_trials(const Campaign& c) {
  std::vector<Trial> out;
  Draw draw{c.seed};
  std::uint64_t terrain_index = 0;
  for (const TerrainClass& tc : c.classes)
    for (int i = 0; i < c.trials; ++i) {
      char spec[160];
      const std::uint64_t seed = c.seed * 100003u + ++terrain_index;
      std::snprintf(spec, sizeof spec, "random:cfa=%.4f,slope=%.2f,aspect=%.1f,seed=%llu,clear=3",
                    draw.uniform(tc.cfa), draw.uniform(tc.slope_deg), draw.uniform({0, 360}),
                    static_cast<unsigned long long>(seed % 1000000007u));
      for (const Variant& v : c.variants) out.push_back({tc.name, v.name, i, spec, seed});
    }
  return out;
}

std::string scenario_text(const Campaign& c, const Trial& t, const Variant& v) {
  std::ostringstream o;
  o << "version: 1\nname: " << t.cls << "_" << t.index << "_" << t.variant << "\nseed: " << t.seed
    << "\nterrain: \"" << t.terrain << "\"\nflight: " << c.flight
    << "\nplanner: {heuristic: " << v.heuristic << ", tree: " << v.tree
    << ", min_evaluations: " << v.min_evaluations
    << ", first_feasible: " << (v.first_feasible ? "true" : "false")
    << "}\ntime_limit_s: " << c.time_limit_s << "\nsequence:\n  - autonav_to: {x: " << c.goal_m
    << ", y: 0, tolerance: 1.0}\n";
  return o.str();
}

struct Tally {
  int n = 0, success = 0, cycles = 0;
  double inefficiency = 0, over_ace = 0, over_time = 0, ace = 0, p95 = 0;
  std::map<std::string, int> outcomes;
};

void add(Tally& t, const nlohmann::json& s) {
  ++t.n;
  if (!s.is_object() || !s.contains("outcome")) {
    ++t.outcomes["not_run"];
    return;
  }
  ++t.outcomes[s["outcome"].get<std::string>()];
  const int cycles = s["cycles"].get<int>();
  if (s["success"].get<bool>()) {
    ++t.success;
    t.inefficiency += s["path_inefficiency"].get<double>();
  }
  // Pooled over cycles, as the paper's rates are shares of planning cycles.
  t.cycles += cycles;
  t.over_ace += s["overthink_rate_ace"].get<double>() * cycles;
  t.over_time += s["overthink_rate_time"].get<double>() * cycles;
  t.ace += s["ace_evaluations_mean"].get<double>() * cycles;
  t.p95 += s["planning_time_s"]["p95"].get<double>();
}

nlohmann::ordered_json aggregate(const Tally& t) {
  const double p = t.n ? double(t.success) / t.n : 0.0, cyc = t.cycles ? t.cycles : 1;
  nlohmann::ordered_json j;
  j["trials"] = t.n;
  j["success_rate"] = p;
  j["success_moe95"] = t.n ? 1.96 * std::sqrt(p * (1 - p) / t.n) : 0.0;
  j["path_inefficiency_mean"] = t.success ? t.inefficiency / t.success : 0.0;
  j["overthink_rate_ace"] = t.over_ace / cyc;
  j["overthink_rate_time"] = t.over_time / cyc;
  j["ace_evaluations_mean"] = t.ace / cyc;
  j["planning_p95_mean_s"] = t.n ? t.p95 / t.n : 0.0;
  j["cycles"] = t.cycles;
  j["outcomes"] = t.outcomes;
  return j;
}

void write_atomically(const std::string& path, const std::string& text) {
  std::ofstream(path + ".partial") << text;
  std::filesystem::rename(path + ".partial", path);
}

std::string trials_csv(const std::vector<Trial>& trials, const std::vector<rp::tools::PoolRun>& r) {
  std::ostringstream o;
  o.precision(10);
  o << "class,trial,variant,terrain,exit_code,outcome,cycles,path_length_m,path_inefficiency,"
       "ace_evaluations_mean,overthink_rate_ace,overthink_rate_time,planning_p95_s\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& s = r[i].summary;
    const bool ok = s.is_object() && s.contains("outcome");
    o << trials[i].cls << ',' << trials[i].index << ',' << trials[i].variant << ",\""
      << trials[i].terrain << "\"," << r[i].exit_code << ','
      << (ok ? s["outcome"].get<std::string>() : "not_run");
    if (ok) {
      o << ',' << s["cycles"].get<int>() << ',' << s["path_length_m"].get<double>() << ',';
      if (s["path_inefficiency"].is_number()) o << s["path_inefficiency"].get<double>();
      o << ',' << s["ace_evaluations_mean"].get<double>() << ','
        << s["overthink_rate_ace"].get<double>() << ',' << s["overthink_rate_time"].get<double>()
        << ',' << s["planning_time_s"]["p95"].get<double>();
    } else {
      o << ",,,,,,,";
    }
    o << '\n';
  }
  return o.str();
}

int cmd_campaign(int argc, char** argv) {
  try {
    rp::tools::Args a(argc, argv, {"jobs", "out"}, {});
    if (a.positional().size() != 1) throw UsageError{"expected one CAMPAIGN.yaml"};
    const Campaign c = load_campaign(a.positional()[0]);
    const int jobs = std::max(1, static_cast<int>(a.number("jobs", 2)));
    const std::string out = a.get("out", "out/campaign/" + c.name);
    std::filesystem::create_directories(out + "/trials");
    for (const char* f : {"trials.csv", "campaign.json"}) std::filesystem::remove(out + "/" + f);
    const std::vector<Trial> trials = make_trials(c);
    std::map<std::string, const Variant*> by_name;
    for (const Variant& v : c.variants) by_name[v.name] = &v;
    std::vector<rp::tools::PoolRun> runs;
    for (const Trial& t : trials) {
      rp::tools::PoolRun r;
      r.name = t.cls + "_" + std::to_string(t.index) + "_" + t.variant;
      r.scenario = out + "/trials/" + r.name + ".yaml";
      r.out = out + "/trials/" + r.name;
      write_atomically(r.scenario, scenario_text(c, t, *by_name[t.variant]));
      runs.push_back(r);
    }
    std::fprintf(stderr, "campaign %s: %zu runs, %d at a time\n", c.name.c_str(), runs.size(),
                 jobs);
    rp::tools::run_all(runs, "", jobs);
    std::map<std::pair<std::string, std::string>, Tally> tally;
    int worst = rp::tools::kOk;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      add(tally[{trials[i].cls, trials[i].variant}], runs[i].summary);
      if (runs[i].exit_code > 1) worst = rp::tools::kInfrastructure;
    }
    nlohmann::ordered_json j;
    j["campaign"] = c.name;
    j["flight"] = c.flight;
    j["seed"] = c.seed;
    j["goal_m"] = c.goal_m;
    std::printf("%-10s %-16s %6s %14s %12s %14s %15s %9s\n", "class", "variant", "trials",
                "success", "inefficiency", "overthink ACE", "overthink time", "ACE mean");
    for (const TerrainClass& tc : c.classes)
      for (const Variant& v : c.variants) {
        const auto agg = aggregate(tally[{tc.name, v.name}]);
        j["results"][tc.name][v.name] = agg;
        std::printf("%-10s %-16s %6d %7.1f%% ±%4.1f %11.1f%% %13.1f%% %14.1f%% %9.0f\n",
                    tc.name.c_str(), v.name.c_str(), agg["trials"].get<int>(),
                    100 * agg["success_rate"].get<double>(),
                    100 * agg["success_moe95"].get<double>(),
                    100 * agg["path_inefficiency_mean"].get<double>(),
                    100 * agg["overthink_rate_ace"].get<double>(),
                    100 * agg["overthink_rate_time"].get<double>(),
                    agg["ace_evaluations_mean"].get<double>());
      }
    write_atomically(out + "/trials.csv", trials_csv(trials, runs));
    write_atomically(out + "/campaign.json", j.dump(2) + "\n");
    std::printf("wrote %s/{campaign.json,trials.csv}\n", out.c_str());
    return worst;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil campaign: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND(
    "campaign", "Monte Carlo trials per terrain class and planner variant (paper's experiments)",
    cmd_campaign);
