#include "ground/ops/budget.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "ground/ops/run_summary.hpp"
#include "ground/ops/strict_yaml.hpp"

namespace rp::ground {

int phase_index(const std::string& name) {
  for (int p = 0; p < kPhases; ++p)
    if (name == kPhaseNames[p]) return p;
  return -1;
}

std::string BudgetSpec::name() const {
  return statistic.empty() ? quantity : quantity + " " + statistic;
}
bool BudgetSpec::lower_limit() const {
  return statistic == "min" || statistic == "p5";
}
bool BudgetSpec::needs_phases() const {
  return phase_index(quantity) >= 0;
}
const char* BudgetSpec::unit() const {
  return quantity == "overthink_rate_time" ? "" : "s";
}

std::string BudgetSpec::key() const {
  if (statistic.empty()) return "expect.budgets." + quantity;
  return "expect.budgets." + quantity + "." + statistic + "_s";
}

void parse_budgets(const YamlFile& c, const YAML::Node& n, BudgetSet& out) {
  auto limit = [&](const std::string& quantity, const std::string& statistic, double lo,
                   double hi) {
    return [&, quantity, statistic, lo, hi](const YAML::Node& v) {
      BudgetSpec b{quantity, statistic, 0, static_cast<int>(v.Mark().line) + 1};
      b.limit = number(c, v, b.key(), lo, hi);
      out.budgets.push_back(b);
    };
  };
  // {p50_s: .., p95_s: .., max_s: ..} for a phase or the whole planning time.
  auto statistics = [&](const std::string& quantity, std::vector<std::string> allowed) {
    return [&, quantity, allowed](const YAML::Node& v) {
      Handlers h;
      for (const auto& s : allowed)
        h[s + "_s"] = limit(quantity, s, s == "min" || s == "p5" ? -1e6 : 0, 1e6);
      walk(c, v, "expect.budgets." + quantity, h);
    };
  };
  Handlers h = {{"allow_ace_count_clock",
                 [&](const YAML::Node& v) {
                   out.allow_ace_count_clock =
                       boolean(c, v, "expect.budgets.allow_ace_count_clock");
                 }},
                {"planning", statistics("planning", {"p95", "max"})},
                {"slack", statistics("slack", {"min", "p5"})},
                {"overthink_rate_time", limit("overthink_rate_time", "", 0, 1)},
                {"stopped_time_s", limit("stopped_time_s", "", 0, 1e7)}};
  for (const char* p : kPhaseNames) h[p] = statistics(p, {"p50", "p95", "max"});
  walk(c, n, "expect.budgets", h);
}

std::string clock_refusal(const BudgetSpec& b, const BudgetSet& set, bool emulated) {
  if (emulated) return "";
  if (!set.allow_ace_count_clock)
    return "needs emulated time, and the native flight has only the ACE-count clock (run it "
           "emulated, or allow that clock with expect.budgets.allow_ace_count_clock: true)";
  if (b.needs_phases() && b.quantity != "ace")
    return "needs emulated time: the ACE-count clock has no " + b.quantity +
           " phase (it models ACE and the whole cycle only); run the flight emulated";
  return "";
}

namespace {

// A statistic of (value, cycle) pairs and the cycle that sets it: for a percentile, the cycle at
// the rank next to it on the far side (above a p95, below a p5), as the percentile lies between.
struct Measure {
  double value = 0;
  std::uint32_t cycle = 0;
};

Measure statistic_of(std::vector<std::pair<double, std::uint32_t>> v, const std::string& stat) {
  auto by_value = [](const auto& a, const auto& b) { return a.first < b.first; };
  if (stat == "max" || stat == "min") {  // ties: the earliest cycle
    const auto m = stat == "max" ? std::max_element(v.begin(), v.end(), by_value)
                                 : std::min_element(v.begin(), v.end(), by_value);
    return {m->first, m->second};
  }
  std::stable_sort(v.begin(), v.end(), by_value);
  std::vector<double> values;
  for (const auto& x : v) values.push_back(x.first);
  const double q = stat == "p50" ? 0.5 : stat == "p95" ? 0.95 : 0.05;
  const double pos = q * (v.size() - 1);
  const bool upper = stat != "p5";  // p50 and p95 are upper limits, p5 a lower one
  const std::size_t rank = static_cast<std::size_t>(upper ? std::ceil(pos) : std::floor(pos));
  return {percentile(values, q), v[rank].second};
}

BudgetResult check(const BudgetSpec& b, const BudgetSet& set, const TimingSeries& s) {
  BudgetResult r;
  r.spec = b;
  r.why = clock_refusal(b, set, s.emulated);
  r.clock_refused = !r.why.empty();
  if (r.clock_refused) return r;
  std::vector<std::pair<double, std::uint32_t>> v;  // (value, cycle) of the cycles it covers
  const int phase = phase_index(b.quantity);
  for (const TimingRow& row : s.rows) {
    if (phase >= 0)
      v.emplace_back(row.phase_s[phase], row.cycle);
    else if (b.quantity == "planning")
      v.emplace_back(row.planning_s, row.cycle);
    else if (row.counted)  // slack and stops: only cycles the rover was driving through
      v.emplace_back(b.quantity == "slack" ? row.budget_s - row.planning_s : row.stopped_s,
                     row.cycle);
  }
  if (v.empty()) {
    r.why = "no cycle to measure it on";
    return r;
  }
  r.measured = true;
  Measure m;
  if (b.quantity == "overthink_rate_time" || b.quantity == "stopped_time_s") {
    const auto worst = std::max_element(
        v.begin(), v.end(), [](const auto& a, const auto& c) { return a.first < c.first; });
    double total = 0;
    int stopped = 0;
    for (const auto& [x, c] : v) total += x, stopped += x > 0;
    m.value = b.quantity == "stopped_time_s" ? total : double(stopped) / v.size();
    m.cycle = worst->first > 0 ? worst->second : 0;  // the longest stop
  } else {
    m = statistic_of(v, b.statistic);
  }
  r.value = m.value;
  r.cycle = m.cycle;
  r.margin = b.lower_limit() ? m.value - b.limit : b.limit - m.value;
  r.met = r.margin >= 0;
  if (!r.met) r.why = failure_message(r);
  return r;
}

std::string number_text(double v, const char* unit) {
  char buf[48];
  std::snprintf(buf, sizeof buf, *unit ? "%.4g %s" : "%.4g", v, unit);
  return buf;
}

}  // namespace

std::vector<BudgetResult> check_budgets(const BudgetSet& set, const TimingSeries& series) {
  std::vector<BudgetResult> out;
  for (const BudgetSpec& b : set.budgets) out.push_back(check(b, set, series));
  return out;
}

std::string unmet_text(const BudgetResult& r) {
  return r.measured ? r.why : "budget " + r.spec.name() + ": " + r.why;
}

std::string failure_message(const BudgetResult& r) {
  const BudgetSpec& b = r.spec;
  const char* u = b.unit();
  std::string m = "budget " + b.name() + ": " + number_text(r.value, u);
  if (r.cycle) m += " at cycle " + std::to_string(r.cycle);
  m += std::string(b.lower_limit() ? " is under" : " is over") + " its limit " +
       number_text(b.limit, u) + " by " + number_text(-r.margin, u);
  return m;
}

}  // namespace rp::ground
