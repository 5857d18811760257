#pragma once
// `roverpil budget RESULT_DIR|SUITE_DIR`: the timing budgets of stored runs, re-checked from their
// cycles.csv without rerunning (ground/ops/budget.hpp does the check, as at the end of a run), a
// Markdown report and per-run figures (tools/report/budget_figures.py), and the budgets' JUnit
// properties for `roverpil suite`.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/ops/budget.hpp"

namespace rp::tools::budget {

// One stored run, re-checked.
struct RunCheck {
  std::string name, dir;
  nlohmann::json summary;
  ground::TimingSeries series;
  ground::BudgetSet limits;
  std::vector<ground::BudgetResult> results;
  bool stored_limits = true;          // the limits are those the run was checked with
  std::vector<std::string> disagree;  // budgets whose stored verdict the re-check does not repeat
};

// DIR itself when it holds a summary.json, else its sub-folders that do (a suite's output), by
// name. Throws UsageError when there is none.
std::vector<std::string> result_folders(const std::string& dir);

// Re-checks the run in `dir` against `limits`, or the limits stored in its summary.json when
// null. Throws std::runtime_error for a run whose files are missing or malformed.
RunCheck recheck(const std::string& dir, const ground::BudgetSet* limits);

// The report: per run its budgets (limit, value, margin, cycle, verdict) and figure, and across
// runs the worst case of each budget. `figures[i]` is the PNG of runs[i] ("" for none).
std::string markdown(const std::vector<RunCheck>& runs, const std::vector<std::string>& figures);

// Writes OUT/NAME_timing.csv (the cycles as the budgets saw them) and draws OUT/NAME_timing.png
// from it with /usr/bin/python3; returns the PNG's file name. Throws std::runtime_error when the
// figure cannot be drawn.
std::string draw_figure(const RunCheck& run, const std::string& out_dir);

// The JUnit <properties> of a run's budgets (value, limit, margin, cycle each), "" for none.
std::string junit_properties(const nlohmann::json& summary);

}  // namespace rp::tools::budget
