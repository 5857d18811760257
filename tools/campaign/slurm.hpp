#pragma once
// Slurm as a campaign's scale-out engine (docs/slurm.md): the trials still to run become one job
// array, each task running `roverpil run` on its trials' scenario files into the campaign folder
// (which must be on a filesystem every node sees), and a collect job that depends on the array
// runs `roverpil campaign FILE --collect` to write trials.csv and campaign.json. The tasks record
// each trial's exit code the way the local pool does (tools/campaign/trial_store.hpp), so a
// cancelled or failed array is resumed by submitting again: only what is missing runs.
#include <string>
#include <vector>

#include "tools/run_pool.hpp"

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

// Runs `runs` as one job array and waits for it to end (sbatch --wait), for a caller that needs
// the results before it can go on (the budget sweep's rounds): task i runs `roverpil run` on
// runs[i] (its scenario, folder and options; `flight` overrides the flight mode unless empty) and
// records its exit code in the run's folder, as a campaign's tasks do; then each run's exit_code
// and summary are read back from its folder (3 when a task left none). The scripts and logs go
// to o.out_dir/slurm/submit-N. Returns a tools::Exit code: kInfrastructure when sbatch is not
// there or refuses the array.
int run_and_wait_on_slurm(std::vector<PoolRun>& runs, const std::string& flight,
                          const SlurmOptions& o);

}  // namespace rp::tools::campaign
