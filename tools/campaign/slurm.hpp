#pragma once
// Slurm as a campaign's scale-out engine (docs/slurm.md): the trials still to run become one job
// array, each task running `roverpil run` on its trials' scenario files into the campaign folder
// (which must be on a filesystem every node sees), and a collect job that depends on the array
// runs `roverpil campaign FILE --collect` to write trials.csv and campaign.json. The tasks record
// each trial's exit code the way the local pool does (tools/campaign/trial_store.hpp), so a
// cancelled or failed array is resumed by submitting again: only what is missing runs.
#include <string>
#include <vector>

namespace rp::tools::campaign {

struct SlurmOptions {
  std::string campaign_file;  // the campaign YAML, for the collect job
  std::string out_dir;        // the campaign folder
  std::string name;           // the campaign's name (job names)
  std::string partition;      // "" = the cluster's default
  int chunk = 0;              // trials per array task; 0 = as few as keep the array <= 1000 tasks
  int cpus_per_task = 1;
};

// The jobs ("12,13") of the last Slurm submission into `out_dir` still queued or running, or "".
std::string active_slurm_jobs(const std::string& out_dir);

// Submits `names` (trials not finished); prints the job ids and returns a tools::Exit code.
int submit_to_slurm(const SlurmOptions& o, const std::vector<std::string>& names);

}  // namespace rp::tools::campaign
