#pragma once
// One campaign trial: a (class, terrain index, variant) triple and the run that measured it
// (tools/cmd_campaign.cpp draws them, tools/campaign/ stores, runs and aggregates them).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "ground/ops/campaign_file.hpp"

namespace rp::tools::campaign {

struct Trial {
  std::string cls, variant;
  int index = 0;
  std::string terrain;
  std::uint64_t seed = 0;
  double cfa = 0, slope_deg = 0, weight = 1;
  // The run's folder and scenario file under OUT/trials/ are named after it.
  std::string name() const { return ground::trial_name(cls, index, variant); }
};

// What a trial's run left: its exit code (-1 while it has none) and its summary.json.
struct TrialResult {
  int exit_code = -1;
  nlohmann::json summary;
  // Ran to an outcome: exit 0 or 1 with a complete summary. Anything else (killed, flight
  // unresponsive, bad input, never started) did not run, and is counted apart, never as a failure.
  bool ran() const;
};

}  // namespace rp::tools::campaign
