#pragma once
// A run's cycles as the timing budgets see them (ground/ops/budget.hpp), from the run itself or
// read back from its cycles.csv and summary.json, and the budgets' section of summary.json.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/ops/budget.hpp"
#include "ground/ops/run_record.hpp"

namespace rp::ground {

// The cycles of a run that just ended.
TimingSeries timing_series(const RunRecord& r);

// The cycles of a stored run: OUT/cycles.csv read by column name, the clock from OUT/summary.json.
// Throws std::runtime_error naming the file (and line) that is missing or malformed.
TimingSeries read_timing_series(const std::string& out_dir);

// summary.json's "budgets": the clock, and per budget its key, limit, value, margin, cycle and
// verdict (a budget with no cycle to measure it on has a null value).
nlohmann::ordered_json budgets_json(const BudgetSet& set, const TimingSeries& series,
                                    const std::vector<BudgetResult>& results);
// The limits stored in a summary.json's "budgets" (what the run was checked against).
BudgetSet budgets_from_json(const nlohmann::json& summary);

}  // namespace rp::ground
