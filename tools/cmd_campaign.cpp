// roverpil campaign CAMPAIGN.yaml [--jobs N] [--out DIR]
// Monte Carlo trials in the paper's manner (its "Experiments"): for each terrain class, `trials`
// random terrains (CFA, slope and aspect drawn from the class's ranges with the campaign's seed),
// each run once per planner variant on the same terrain, start and goal. Writes OUT/trials.csv
// (one row per run), OUT/campaign.json (per class and variant: success rate with its 95 % margin
// of error, path inefficiency, overthink rates, ACE evaluations, planning p95) and prints the
// table. Deterministic: the same file gives the same trials and, run after run, the same results.
// Exit 0 when every run ran, 3 if any could not, 2 on a malformed campaign.
#include <algorithm>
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
#include "tools/campaign_trials.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace {

using rp::tools::UsageError;

using rp::ground::Campaign;
using rp::ground::CampaignClass;
using rp::ground::Variant;
using rp::ground::wilson95;
using rp::tools::make_trials;
using rp::tools::scenario_text;
using rp::tools::Trial;

// Sums for one (class, variant), once with every trial weighing 1 and once with the terrain
// weights; trials that did not run are counted apart.
struct Sums {
  double n = 0, n2 = 0, success = 0, inefficiency = 0, cycles = 0, over_ace = 0, over_time = 0,
         ace = 0, p95 = 0;
  void add(double w, const nlohmann::json& s) {
    const double cyc = s["cycles"].get<int>();
    n += w, n2 += w * w;
    if (s["success"].get<bool>()) {
      success += w;
      inefficiency += w * s["path_inefficiency"].get<double>();
    }
    // Pooled over cycles, as the paper's rates are shares of planning cycles.
    cycles += w * cyc;
    over_ace += w * s["overthink_rate_ace"].get<double>() * cyc;
    over_time += w * s["overthink_rate_time"].get<double>() * cyc;
    ace += w * s["ace_evaluations_mean"].get<double>() * cyc;
    p95 += w * s["planning_time_s"]["p95"].get<double>();
  }
};

struct Tally {
  int n = 0, ran = 0, cycles = 0;
  Sums plain, weighted;
  std::map<std::string, int> outcomes;
};

void add(Tally& t, const nlohmann::json& s, double weight) {
  ++t.n;
  if (!s.is_object() || !s.contains("outcome")) {
    ++t.outcomes["not_run"];
    return;
  }
  ++t.ran;
  ++t.outcomes[s["outcome"].get<std::string>()];
  t.cycles += s["cycles"].get<int>();
  t.plain.add(1.0, s);
  t.weighted.add(weight, s);
}

nlohmann::ordered_json metrics(const Sums& s, double effective_n) {
  const double p = s.n > 0 ? s.success / s.n : 0.0, cyc = s.cycles > 0 ? s.cycles : 1;
  const auto [lo, hi] = wilson95(p, effective_n);
  nlohmann::ordered_json j;
  j["success_rate"] = p;
  j["success_ci95"] = {lo, hi};
  j["success_moe95"] = 0.5 * (hi - lo);
  j["effective_trials"] = effective_n;
  // A mean over no successes does not exist: null, not 0 (which would read as a perfect path).
  j["path_inefficiency_mean"] = s.success > 0 ? nlohmann::ordered_json(s.inefficiency / s.success)
                                              : nlohmann::ordered_json(nullptr);
  j["overthink_rate_ace"] = s.over_ace / cyc;
  j["overthink_rate_time"] = s.over_time / cyc;
  j["ace_evaluations_mean"] = s.ace / cyc;
  j["planning_p95_mean_s"] = s.n > 0 ? s.p95 / s.n : 0.0;
  return j;
}

nlohmann::ordered_json aggregate(const Tally& t) {
  nlohmann::ordered_json j;
  j["trials"] = t.n;
  j["trials_run"] = t.ran;
  j["trials_not_run"] = t.n - t.ran;
  j["unweighted"] = metrics(t.plain, t.plain.n);
  j["weighted"] =
      metrics(t.weighted, t.weighted.n2 > 0 ? t.weighted.n * t.weighted.n / t.weighted.n2 : 0);
  // The unweighted figures also under the names earlier readers used.
  for (const char* k :
       {"success_rate", "success_moe95", "path_inefficiency_mean", "overthink_rate_ace",
        "overthink_rate_time", "ace_evaluations_mean", "planning_p95_mean_s"})
    j[k] = j["unweighted"][k];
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
  o << "class,trial,variant,terrain,cfa,slope_deg,weight,exit_code,outcome,cycles,path_length_m,"
       "path_inefficiency,ace_evaluations_mean,overthink_rate_ace,overthink_rate_time,"
       "planning_p95_s\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& s = r[i].summary;
    const bool ok = s.is_object() && s.contains("outcome");
    o << trials[i].cls << ',' << trials[i].index << ',' << trials[i].variant << ",\""
      << trials[i].terrain << "\"," << trials[i].cfa << ',' << trials[i].slope_deg << ','
      << trials[i].weight << ',' << r[i].exit_code << ','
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
      add(tally[{trials[i].cls, trials[i].variant}], runs[i].summary, trials[i].weight);
      if (runs[i].exit_code > 1) worst = rp::tools::kInfrastructure;
    }
    nlohmann::ordered_json j;
    j["campaign"] = c.name;
    j["flight"] = c.flight;
    j["seed"] = c.seed;
    j["goal_m"] = c.goal_m;
    std::printf("%-10s %-16s %-10s %6s %22s %12s %14s %15s %9s\n", "class", "variant", "mean",
                "trials", "success [95% Wilson]", "inefficiency", "overthink ACE", "overthink time",
                "ACE mean");
    for (const CampaignClass& tc : c.classes)
      for (const Variant& v : c.variants) {
        const auto agg = aggregate(tally[{tc.name, v.name}]);
        j["results"][tc.name][v.name] = agg;
        for (const char* kind : {"unweighted", "weighted"}) {
          const auto& m = agg[kind];
          char ineff[32] = "-";  // no success: no inefficiency
          if (m["path_inefficiency_mean"].is_number())
            std::snprintf(ineff, sizeof ineff, "%.1f%%",
                          100 * m["path_inefficiency_mean"].get<double>());
          std::printf("%-10s %-16s %-10s %6d %7.1f%% [%5.1f, %5.1f] %12s %13.1f%% %14.1f%% %9.0f\n",
                      tc.name.c_str(), v.name.c_str(), kind, agg["trials_run"].get<int>(),
                      100 * m["success_rate"].get<double>(),
                      100 * m["success_ci95"][0].get<double>(),
                      100 * m["success_ci95"][1].get<double>(), ineff,
                      100 * m["overthink_rate_ace"].get<double>(),
                      100 * m["overthink_rate_time"].get<double>(),
                      m["ace_evaluations_mean"].get<double>());
        }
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
