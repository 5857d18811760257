#pragma once
// The run's CSV files (columns documented in docs/link.md, "Outputs") and the atomic write that
// every result file goes through: a half-written file never carries its final name.
#include <string>

#include "ground/ops/run_record.hpp"

namespace rp::ground {

void write_atomically(const std::string& path, const std::string& text);
std::string cycles_csv(const RunRecord& r);      // one row per planning cycle
std::string trajectory_csv(const RunRecord& r);  // one row per dynamics output step

}  // namespace rp::ground
