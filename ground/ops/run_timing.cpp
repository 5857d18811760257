#include "ground/ops/run_timing.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rp::ground {

static_assert(sizeof msg::CycleReport{}.phase_s / sizeof(double) == kPhases,
              "kPhaseNames must name every phase the CycleReport carries");

namespace {

// One cycle, from what the flight reported and the ground applied. The phases are the flight's
// own measure (the CPU to itself), stretched by the CPU share as the ground stretches the whole
// cycle; natively the ACE-count clock has only the ACE phase: n_ACE × ace_seconds.
TimingRow make_row(std::uint32_t cycle, bool counted, double planning, double budget,
                   double stopped, const double* phase, double share, int ace_evaluations,
                   const TimingSeries& s) {
  TimingRow row;
  row.cycle = cycle;
  row.counted = counted;
  row.planning_s = planning;
  row.budget_s = budget;
  row.stopped_s = stopped;
  row.ace_evaluations = ace_evaluations;
  for (int p = 0; p < kPhases; ++p) row.phase_s[p] = phase[p] / share;
  if (!s.emulated) row.phase_s[phase_index("ace")] = ace_evaluations * s.ace_seconds / share;
  return row;
}

}  // namespace

TimingSeries timing_series(const RunRecord& r) {
  TimingSeries s;
  s.emulated = r.sc.flight == "emulated";
  s.ace_seconds = r.sc.timing.ace_seconds;
  for (const CycleRow& c : r.cycles)
    s.rows.push_back(make_row(c.cycle, c.counted, c.planning, c.budget, c.stopped, c.report.phase_s,
                              c.cpu_share, c.report.ace_evaluations, s));
  return s;
}

TimingSeries read_timing_series(const std::string& dir) {
  TimingSeries s;
  {
    std::ifstream f(dir + "/summary.json");
    const auto j = nlohmann::json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw std::runtime_error(dir + "/summary.json: missing or not JSON");
    s.emulated = j.value("flight_mode", "") == "emulated";
    if (j.contains("budgets")) s.ace_seconds = j["budgets"].value("ace_seconds", 0.0);
  }
  const std::string path = dir + "/cycles.csv";
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot be opened");
  std::string line;
  std::getline(f, line);
  std::map<std::string, std::size_t> at;
  {
    std::istringstream h(line);
    std::string name;
    for (std::size_t i = 0; std::getline(h, name, ','); ++i) at[name] = i;
  }
  auto column = [&](const std::string& name) {
    const auto it = at.find(name);
    if (it == at.end()) throw std::runtime_error(path + ":1: no column '" + name + "'");
    return it->second;
  };
  // Runs written before the CPU share had its column ran at a share of 1.
  const bool has_share = at.count("nav_cpu_share") > 0;
  const std::size_t share = has_share ? column("nav_cpu_share") : 0;
  std::vector<std::size_t> phase_col;
  for (const char* p : kPhaseNames) phase_col.push_back(column(std::string(p) + "_s"));
  const std::size_t cyc = column("cycle"), counted = column("counted"),
                    planning = column("planning_time_s"), budget = column("budget_s"),
                    stopped = column("stopped_s"), ace = column("ace_evaluations");
  for (int n = 2; std::getline(f, line); ++n) {
    std::vector<std::string> cell;
    std::istringstream l(line);
    for (std::string v; std::getline(l, v, ',');) cell.push_back(v);
    auto num = [&](std::size_t i) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = i < cell.size() ? std::stod(cell[i], &used) : 0;
      } catch (const std::exception&) {
      }
      if (i >= cell.size() || used != cell[i].size())
        throw std::runtime_error(path + ":" + std::to_string(n) + ": not a number in column " +
                                 std::to_string(i + 1));
      return v;
    };
    double phase[kPhases];
    for (int p = 0; p < kPhases; ++p) phase[p] = num(phase_col[p]);
    s.rows.push_back(make_row(static_cast<std::uint32_t>(num(cyc)), num(counted) != 0,
                              num(planning), num(budget), num(stopped), phase,
                              has_share ? num(share) : 1.0, static_cast<int>(num(ace)), s));
  }
  return s;
}

nlohmann::ordered_json budgets_json(const BudgetSet& set, const TimingSeries& series,
                                    const std::vector<BudgetResult>& results) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const BudgetResult& r : results) {
    nlohmann::ordered_json b = {{"budget", r.spec.name()},
                                {"key", r.spec.key()},
                                {"unit", r.spec.unit()},
                                {"limit", r.spec.limit},
                                {"lower_limit", r.spec.lower_limit()}};
    b["value"] = r.measured ? nlohmann::ordered_json(r.value) : nullptr;
    b["margin"] = r.measured ? nlohmann::ordered_json(r.margin) : nullptr;
    b["cycle"] = r.cycle ? nlohmann::ordered_json(r.cycle) : nullptr;
    b["met"] = r.met;
    if (!r.why.empty()) b["why"] = r.why;
    list.push_back(b);
  }
  return {{"clock", series.emulated ? "emulated" : "ace_count_model"},
          {"allow_ace_count_clock", set.allow_ace_count_clock},
          {"ace_seconds", series.ace_seconds},
          {"checked", list}};
}

BudgetSet budgets_from_json(const nlohmann::json& summary) {
  BudgetSet set;
  if (!summary.contains("budgets")) return set;
  const auto& b = summary["budgets"];
  set.allow_ace_count_clock = b.value("allow_ace_count_clock", false);
  for (const auto& r : b["checked"]) {
    // The key names the quantity and the statistic: expect.budgets.QUANTITY[.STAT_s].
    std::string key = r["key"].get<std::string>().substr(sizeof "expect.budgets." - 1);
    BudgetSpec spec;
    const std::size_t dot = key.find('.');
    spec.quantity = key.substr(0, dot);
    if (dot != std::string::npos) spec.statistic = key.substr(dot + 1, key.size() - dot - 3);
    spec.limit = r["limit"].get<double>();
    set.budgets.push_back(spec);
  }
  return set;
}

}  // namespace rp::ground
