#include "tools/budget/report.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ground/ops/run_files.hpp"
#include "ground/ops/run_timing.hpp"
#include "ground/ops/strict_yaml.hpp"
#include "tools/command.hpp"

namespace rp::tools::budget {

namespace fs = std::filesystem;
using ground::BudgetResult;

namespace {

std::string num(double v, const char* unit = "") {
  char buf[48];
  std::snprintf(buf, sizeof buf, *unit ? "%.4g %s" : "%.4g", v, unit);
  return buf;
}

std::string value_text(const BudgetResult& r) {
  return r.measured ? num(r.value, r.spec.unit()) : "—";
}

// "+1.2 s (9 %)": the margin, and as a share of the limit where that means something.
std::string margin_text(const BudgetResult& r) {
  if (!r.measured) return "—";
  std::string t = (r.margin >= 0 ? "+" : "") + num(r.margin, r.spec.unit());
  if (r.spec.limit > 0) t += " (" + num(100 * r.margin / r.spec.limit) + " %)";
  return t;
}

std::string verdict(const BudgetResult& r) {
  if (r.met) return "met";
  if (r.clock_refused) return "not measurable: " + r.why;
  return r.measured ? "**FAILED**" : "**FAILED**: " + r.why;
}

std::string clock_text(const RunCheck& run) {
  if (!run.series.emulated)
    return "the native flight's ACE-count model (" + num(run.series.ace_seconds, "s") +
           " an evaluation)";
  const auto& e = run.summary.value("emulator", nlohmann::json::object());
  std::string t = "emulated";
  if (e.contains("profile")) t += ", profile " + e.value("profile", std::string());
  if (e.value("clock_hz", 0.0) > 0) t += " at " + num(e.value("clock_hz", 0.0) / 1e6) + " MHz";
  return t;
}

}  // namespace

std::vector<std::string> result_folders(const std::string& dir) {
  std::error_code ec;
  if (fs::is_regular_file(dir + "/summary.json", ec)) return {dir};
  std::vector<std::string> out;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory() && fs::is_regular_file(e.path() / "summary.json", ec))
        out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (out.empty())
    throw UsageError{dir +
                     ": neither a run's output (no summary.json) nor a suite's (no "
                     "sub-folder with one)"};
  return out;
}

RunCheck recheck(const std::string& dir, const ground::BudgetSet* limits) {
  RunCheck run;
  run.dir = dir;
  std::ifstream f(dir + "/summary.json");
  run.summary = nlohmann::json::parse(f, nullptr, false);
  if (run.summary.is_discarded() || !run.summary.is_object())
    throw std::runtime_error(dir + "/summary.json: not JSON");
  run.name = run.summary.value("scenario", std::string());
  if (run.name.empty()) run.name = fs::path(dir).filename().string();
  run.series = ground::read_timing_series(dir);
  run.stored_limits = limits == nullptr;
  run.limits = limits ? *limits : ground::budgets_from_json(run.summary);
  run.results = ground::check_budgets(run.limits, run.series);
  if (run.stored_limits && run.summary.contains("budgets")) {
    const auto& stored = run.summary["budgets"]["checked"];
    for (std::size_t i = 0; i < run.results.size() && i < stored.size(); ++i)
      if (stored[i].value("met", false) != run.results[i].met)
        run.disagree.push_back(run.results[i].spec.name());
  }
  return run;
}

std::string markdown(const std::vector<RunCheck>& runs, const std::vector<std::string>& figures) {
  std::ostringstream o;
  o << "# Timing budgets\n\nRe-checked from each run's cycles.csv without rerunning, against ";
  o << (runs.empty() || runs.front().stored_limits ? "the limits each run was checked with"
                                                   : "the limits of the file given")
    << ". Margin: how far inside its limit a budget stayed (negative: over it).\n\n";
  // The worst case of each budget across the runs: the smallest margin.
  std::map<std::string, std::pair<const RunCheck*, const BudgetResult*>> worst;
  std::vector<std::string> order;
  for (const RunCheck& run : runs)
    for (const BudgetResult& r : run.results) {
      const std::string k = r.spec.name();
      if (!worst.count(k)) order.push_back(k), worst[k] = {nullptr, nullptr};
      auto& w = worst[k];
      if (r.measured && (!w.second || r.margin < w.second->margin)) w = {&run, &r};
    }
  if (runs.size() > 1) {
    o << "## Worst case per budget (" << runs.size() << " runs)\n\n"
      << "| budget | scenario | cycle | value | limit | margin | verdict |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const std::string& k : order) {
      const auto& [run, r] = worst[k];
      if (!r) {
        o << "| " << k << " | — | — | — | — | — | not measured in any run |\n";
        continue;
      }
      o << "| " << k << " | " << run->name << " | " << (r->cycle ? std::to_string(r->cycle) : "—")
        << " | " << value_text(*r) << " | " << num(r->spec.limit, r->spec.unit()) << " | "
        << margin_text(*r) << " | " << verdict(*r) << " |\n";
    }
    o << "\n";
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunCheck& run = runs[i];
    const auto& s = run.summary;
    o << "## " << run.name << "\n\n"
      << "Outcome " << s.value("outcome", std::string("?")) << ", " << s.value("cycles", 0)
      << " cycles, " << num(s.value("elapsed_s", 0.0), "s")
      << " of traverse; clock: " << clock_text(run) << ".\n\n";
    if (!s.value("complete", true))
      o << "**The run was cut short** (" << s.value("detail", std::string())
        << "): its budgets cover only the cycles it had, and it did not meet its expectations.\n\n";
    if (run.results.empty())
      o << "No timing budget in its expectations.\n\n";
    else {
      o << "| budget | limit | value | margin | cycle | verdict |\n|---|---|---|---|---|---|\n";
      for (const BudgetResult& r : run.results)
        o << "| " << r.spec.name() << " | " << (r.spec.lower_limit() ? "≥ " : "≤ ")
          << num(r.spec.limit, r.spec.unit()) << " | " << value_text(r) << " | " << margin_text(r)
          << " | " << (r.cycle ? std::to_string(r.cycle) : "—") << " | " << verdict(r) << " |\n";
      o << "\n";
    }
    if (!run.disagree.empty()) {
      o << "**The re-check disagrees with the verdict stored in summary.json** for:";
      for (const auto& d : run.disagree) o << " " << d;
      o << " (cycles.csv or summary.json changed since the run?).\n\n";
    }
    if (i < figures.size() && !figures[i].empty())
      o << "![" << run.name << ": planning time, phases and slack](" << figures[i] << ")\n\n";
  }
  return o.str();
}

namespace {

std::string report_script() {
  const char* env = std::getenv("ROVERPIL_REPORT_DIR");
  return std::string(env ? env : RP_REPORT_DIR) + "/budget_figures.py";
}

// The limits drawn as lines: planning and slack budgets.
std::vector<std::string> limit_args(const RunCheck& run) {
  std::vector<std::string> a;
  for (const auto& b : run.limits.budgets)
    if (b.quantity == "planning" || b.quantity == "slack")
      a.insert(a.end(), {"--limit", b.quantity + ":" + b.statistic + ":" + ground::plain(b.limit)});
  return a;
}

}  // namespace

std::string draw_figure(const RunCheck& run, const std::string& out_dir) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "cycle,counted,planning_s,budget_s,stopped_s";
  for (const char* p : ground::kPhaseNames) csv << ',' << p << "_s";
  csv << '\n';
  for (const auto& r : run.series.rows) {
    csv << r.cycle << ',' << (r.counted ? 1 : 0) << ',' << r.planning_s << ',' << r.budget_s << ','
        << r.stopped_s;
    for (double p : r.phase_s) csv << ',' << p;
    csv << '\n';
  }
  const std::string stem = out_dir + "/" + run.name + "_timing";
  ground::write_atomically(stem + ".csv", csv.str());
  std::vector<std::string> args = {
      "/usr/bin/python3",
      report_script(),
      stem + ".csv",
      stem + ".png",
      "--title",
      run.name + " — " + clock_text(run) +
          (run.summary.value("complete", true) ? "" : " — run cut short")};
  for (const auto& a : limit_args(run)) args.push_back(a);
  if (!run.series.emulated) args.push_back("--ace-count-clock");
  std::string cmd;
  for (const auto& a : args) {
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    cmd += q + "' ";
  }
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !fs::exists(stem + ".png"))
    throw std::runtime_error("drawing " + stem + ".png failed (" + report_script() + ", exit " +
                             std::to_string(WEXITSTATUS(rc)) + ")");
  return fs::path(stem + ".png").filename().string();
}

std::string junit_properties(const nlohmann::json& summary) {
  if (!summary.is_object() || !summary.contains("budgets")) return "";
  std::ostringstream o;
  o.precision(6);
  o << "<properties>";
  o << "<property name=\"budget.clock\" value=\"" << summary["budgets"].value("clock", "")
    << "\"/>";
  for (const auto& b : summary["budgets"]["checked"]) {
    const std::string name =
        "budget." + b.value("key", std::string()).substr(sizeof "expect.budgets." - 1);
    auto prop = [&](const char* what, const nlohmann::json& v) {
      o << "<property name=\"" << name << "." << what << "\" value=\"";
      if (v.is_null())
        o << "";
      else if (v.is_number())
        o << v.get<double>();
      else
        o << (v.get<bool>() ? "true" : "false");
      o << "\"/>";
    };
    prop("limit", b["limit"]);
    prop("value", b["value"]);
    prop("margin", b["margin"]);
    prop("cycle", b["cycle"]);
    prop("met", b["met"]);
  }
  o << "</properties>";
  return o.str();
}

}  // namespace rp::tools::budget
