#pragma once
// A campaign folder on disk, the state that makes campaigns resumable (docs/scenario-format.md,
// "Campaigns"): OUT/trials/NAME.yaml is the trial's scenario, OUT/trials/NAME/ its run's outputs,
// and OUT/trials/NAME/exit_code the run's exit code, written atomically once the run's process has
// exited (by the local pool, or by the Slurm task script). A trial is finished when its exit code
// says it ran (0 or 1), its summary.json is complete and its scenario is the one the campaign file
// gives now; every other trial runs again when the campaign is rerun into the same folder.
#include <string>

#include "tools/campaign/trial.hpp"

namespace rp::tools::campaign {

class TrialStore {
 public:
  explicit TrialStore(std::string out_dir);
  std::string scenario_path(const std::string& name) const;
  std::string run_dir(const std::string& name) const;
  std::string exit_code_path(const std::string& name) const;
  // Whether the trial is finished with exactly this scenario. If it is not, and `write` is set,
  // its scenario file is (re)written and a stale exit code removed, so that it runs again.
  bool keep_or_reset(const std::string& name, const std::string& scenario_text, bool write) const;
  // The trial's result, if its scenario file holds `scenario_text`; none otherwise.
  TrialResult read(const std::string& name, const std::string& scenario_text) const;
  void record_exit(const std::string& name, int exit_code) const;

 private:
  TrialResult read_run(const std::string& name) const;
  std::string dir_;
};

}  // namespace rp::tools::campaign
