// roverpil campaign CAMPAIGN.yaml [--jobs N] [--out DIR]
// Monte Carlo trials in the paper's manner (its "Experiments"): for each terrain class, `trials`
// random terrains (CFA, slope and aspect drawn from the class's ranges with the campaign's seed),
// each run once per planner variant on the same terrain, start and goal. Writes OUT/trials.csv
// (one row per run), OUT/campaign.json (per class and variant: success rate with its 95 % margin
// of error, path inefficiency, overthink rates, ACE evaluations, planning p95) and prints the
// table. Deterministic: the same file gives the same trials and, run after run, the same results.
// Exit 0 when every run ran, 3 if any could not, 2 on a malformed campaign.
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ground/ops/campaign_file.hpp"
#include "ground/ops/scenario.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace {

using rp::tools::UsageError;

using rp::ground::Campaign;
using rp::ground::Range;
using rp::ground::TerrainClass;
using rp::ground::Variant;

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
  // A mean over no successes does not exist: null, not 0 (which would read as a perfect path).
  j["path_inefficiency_mean"] = t.success ? nlohmann::ordered_json(t.inefficiency / t.success)
                                          : nlohmann::ordered_json(nullptr);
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
  std::string path, out;
  double jobs_arg = 2;
  rp::tools::Cli cli("campaign",
                     "Monte Carlo trials per terrain class and planner variant, as the paper's "
                     "experiments: writes OUT/trials.csv and OUT/campaign.json (success rate with "
                     "its 95 % margin of error, path inefficiency, overthink, ACE evaluations). "
                     "Exit 0 every run ran, 2 bad input, 3 a run could not run.");
  cli.app().add_option("campaign", path, "the campaign file (YAML)")->required()->type_name("FILE");
  cli.number("--jobs", jobs_arg, 1, 64, "runs at a time", true);
  cli.app()
      .add_option("--out", out, "output folder")
      ->type_name("DIR")
      ->default_str("out/campaign/NAME");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    const Campaign c = rp::ground::load_campaign(path);
    const int jobs = static_cast<int>(jobs_arg);
    if (out.empty()) out = "out/campaign/" + c.name;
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
        const auto& ineff = agg["path_inefficiency_mean"];
        char ineff_text[32] = "-";  // no success: no inefficiency
        if (ineff.is_number())
          std::snprintf(ineff_text, sizeof ineff_text, "%.1f%%", 100 * ineff.get<double>());
        std::printf("%-10s %-16s %6d %7.1f%% ±%4.1f %12s %13.1f%% %14.1f%% %9.0f\n",
                    tc.name.c_str(), v.name.c_str(), agg["trials"].get<int>(),
                    100 * agg["success_rate"].get<double>(),
                    100 * agg["success_moe95"].get<double>(), ineff_text,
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
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil campaign: %s\n", e.what());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND(
    "campaign", "Monte Carlo trials per terrain class and planner variant (paper's experiments)",
    cmd_campaign);
