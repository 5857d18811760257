#pragma once
// A campaign's results from its trials (whatever ran them: the local pool, Slurm, an earlier
// session): OUT/trials.csv, one row per trial, and OUT/campaign.json, per class and variant the
// paper's metrics unweighted and weighted with 95 % Wilson intervals (docs/scenario-format.md,
// "Campaigns"). Only trials that ran count; the others are counted apart and make the campaign
// incomplete. Nothing here depends on host time or paths, so an interrupted and resumed campaign
// gives the same bytes as an uninterrupted one.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/ops/campaign_file.hpp"
#include "tools/campaign/trial.hpp"

namespace rp::tools::campaign {

struct Results {
  nlohmann::ordered_json json;  // campaign.json
  std::string trials_csv;
  std::string table;  // the per-class, per-variant table printed on stdout
  int not_run = 0;
  bool complete() const { return not_run == 0; }
};

Results aggregate(const ground::Campaign& c, const std::vector<Trial>& trials,
                  const std::vector<TrialResult>& results);

}  // namespace rp::tools::campaign
