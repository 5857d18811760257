#include "tools/campaign/results.hpp"

#include <cstdio>
#include <map>
#include <sstream>

namespace rp::tools::campaign {

namespace {

using ground::wilson95;

// Sums for one (class, variant), once with every trial weighing 1 and once with the terrain
// weights; only trials that ran are added.
struct Sums {
  double n = 0, n2 = 0, success = 0, inefficiency = 0, cycles = 0, over_ace = 0, over_time = 0,
         ace = 0, p95 = 0, planning = 0;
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
    planning += w * s["planning_time_s"].value("mean", 0.0) * cyc;
    p95 += w * s["planning_time_s"]["p95"].get<double>();
  }
};

struct Tally {
  int n = 0, ran = 0, cycles = 0;
  Sums plain, weighted;
  std::map<std::string, int> outcomes;
};

void add(Tally& t, const TrialResult& r, double weight) {
  ++t.n;
  if (!r.ran()) return;
  const auto& s = r.summary;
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
  j["planning_mean_s"] = s.planning / cyc;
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
        "overthink_rate_time", "ace_evaluations_mean", "planning_mean_s", "planning_p95_mean_s"})
    j[k] = j["unweighted"][k];
  j["cycles"] = t.cycles;
  j["outcomes"] = t.outcomes;
  return j;
}

std::string trials_csv(const std::vector<Trial>& trials, const std::vector<TrialResult>& r) {
  std::ostringstream o;
  o.precision(10);
  // planning_*: emulated RAD750 seconds in an emulated campaign, the ACE-count clock in a native
  // one (campaign.json's planning_clock).
  o << "class,trial,variant,terrain,cfa,slope_deg,weight,exit_code,outcome,cycles,path_length_m,"
       "path_inefficiency,ace_evaluations_mean,overthink_rate_ace,overthink_rate_time,"
       "planning_p95_s,planning_p50_s,planning_mean_s,planning_max_s,stopped_time_s\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& s = r[i].summary;
    const bool ran = r[i].ran();
    o << trials[i].cls << ',' << trials[i].index << ',' << trials[i].variant << ",\""
      << trials[i].terrain << "\"," << trials[i].cfa << ',' << trials[i].slope_deg << ','
      << trials[i].weight << ',' << r[i].exit_code << ','
      << (ran ? s["outcome"].get<std::string>() : "not_run");
    if (ran) {
      const auto& p = s["planning_time_s"];
      o << ',' << s["cycles"].get<int>() << ',' << s["path_length_m"].get<double>() << ',';
      if (s["path_inefficiency"].is_number()) o << s["path_inefficiency"].get<double>();
      o << ',' << s["ace_evaluations_mean"].get<double>() << ','
        << s["overthink_rate_ace"].get<double>() << ',' << s["overthink_rate_time"].get<double>()
        << ',' << p["p95"].get<double>() << ',' << p["p50"].get<double>() << ','
        << p.value("mean", 0.0) << ',' << p["max"].get<double>() << ','
        << s["stopped_time_s"].get<double>();
    } else {
      o << ",,,,,,,,,,,";
    }
    o << '\n';
  }
  return o.str();
}

std::string table_row(const std::string& cls, const std::string& variant, const char* kind,
                      const nlohmann::ordered_json& agg) {
  const auto& m = agg[kind];
  char ineff[32] = "-";  // no success: no inefficiency
  if (m["path_inefficiency_mean"].is_number())
    std::snprintf(ineff, sizeof ineff, "%.1f%%", 100 * m["path_inefficiency_mean"].get<double>());
  char row[256];
  std::snprintf(
      row, sizeof row,
      "%-10s %-16s %-10s %6d %7.1f%% [%5.1f, %5.1f] %12s %13.1f%% %14.1f%% %9.0f\n", cls.c_str(),
      variant.c_str(), kind, agg["trials_run"].get<int>(), 100 * m["success_rate"].get<double>(),
      100 * m["success_ci95"][0].get<double>(), 100 * m["success_ci95"][1].get<double>(), ineff,
      100 * m["overthink_rate_ace"].get<double>(), 100 * m["overthink_rate_time"].get<double>(),
      m["ace_evaluations_mean"].get<double>());
  return row;
}

}  // namespace

Results aggregate(const ground::Campaign& c, const std::vector<Trial>& trials,
                  const std::vector<TrialResult>& results) {
  std::map<std::pair<std::string, std::string>, Tally> tally;
  Results out;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    add(tally[{trials[i].cls, trials[i].variant}], results[i], trials[i].weight);
    out.not_run += !results[i].ran();
  }
  nlohmann::ordered_json& j = out.json;
  j["campaign"] = c.name;
  j["flight"] = c.flight;
  j["planning_clock"] = c.flight == "native" ? "ace_count_model" : "emulated";
  j["seed"] = c.seed;
  j["goal_m"] = c.goal_m;
  j["complete"] = out.complete();
  j["trials"] = trials.size();
  j["trials_run"] = trials.size() - out.not_run;
  j["trials_not_run"] = out.not_run;
  for (const ground::Variant& v : c.variants)
    j["variants"][v.name] = {{"heuristic", v.heuristic},
                             {"tree", v.tree},
                             {"min_evaluations", v.min_evaluations},
                             {"first_feasible", v.first_feasible}};
  char head[256];
  std::snprintf(head, sizeof head, "%-10s %-16s %-10s %6s %22s %12s %14s %15s %9s\n", "class",
                "variant", "mean", "trials", "success [95% Wilson]", "inefficiency",
                "overthink ACE", "overthink time", "ACE mean");
  out.table = head;
  for (const ground::CampaignClass& tc : c.classes)
    for (const ground::Variant& v : c.variants) {
      const auto agg = aggregate(tally[{tc.name, v.name}]);
      j["results"][tc.name][v.name] = agg;
      for (const char* kind : {"unweighted", "weighted"})
        out.table += table_row(tc.name, v.name, kind, agg);
    }
  out.trials_csv = trials_csv(trials, results);
  return out;
}

}  // namespace rp::tools::campaign
