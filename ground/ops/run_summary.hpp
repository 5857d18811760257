#pragma once
// summary.json: the keys of ARCHITECTURE.md ("What every run writes") and docs/link.md.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/ops/run_record.hpp"

namespace rp::ground {

double percentile(std::vector<double> v, double q);  // linear between ranks; 0 when empty
nlohmann::ordered_json summary(const RunRecord& r, double straight_line, bool expectations_met,
                               const std::vector<std::string>& failed);

}  // namespace rp::ground
