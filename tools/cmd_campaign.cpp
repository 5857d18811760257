// roverpil campaign CAMPAIGN.yaml [--jobs N] [--out DIR] [--slurm [--partition P] [--chunk K]]
//                                 [--collect]
// Monte Carlo trials in the paper's manner (its "Experiments"): for each terrain class, `trials`
// random terrains (CFA, slope and aspect drawn from the class's ranges with the campaign's seed),
// each run once per planner variant on the same terrain, start and goal. Writes OUT/trials.csv
// (one row per run), OUT/campaign.json (per class and variant: success rate with its 95 % margin
// of error, path inefficiency, overthink rates, ACE evaluations, planning time) and prints the
// table. Deterministic: the same file gives the same trials and, run after run, the same results.
// Resumable: rerun into the same folder, only the trials that have not finished run again
// (tools/campaign/trial_store.hpp), here or as a Slurm job array (tools/campaign/slurm.hpp).
// Exit 0 when every run ran, 3 if any could not, 2 on a malformed campaign.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ground/ops/campaign_file.hpp"
#include "ground/ops/run_files.hpp"
#include "ground/ops/scenario.hpp"
#include "tools/campaign/progress.hpp"
#include "tools/campaign/results.hpp"
#include "tools/campaign/slurm.hpp"
#include "tools/campaign/trial_store.hpp"
#include "tools/campaign_trials.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/run_pool.hpp"

namespace {

using rp::tools::UsageError;

using rp::ground::Campaign;
using rp::ground::CampaignClass;
using rp::ground::Variant;
using rp::tools::campaign::Trial;
using rp::tools::campaign::TrialResult;
using rp::tools::campaign::TrialStore;

using rp::tools::learned_model_line;
using rp::tools::make_trials;
using rp::tools::scenario_text;

// Reads every trial's result and writes trials.csv and campaign.json (each atomically), prints
// the table. Exit 0 when every trial ran, 3 when some did not (rerun the campaign to resume).
int collect(const Campaign& c, const std::vector<Trial>& trials,
            const std::vector<std::string>& scenarios, const TrialStore& store,
            const std::string& out) {
  std::vector<TrialResult> results;
  for (std::size_t i = 0; i < trials.size(); ++i)
    results.push_back(store.read(trials[i].name(), scenarios[i]));
  const auto r = rp::tools::campaign::aggregate(c, trials, results);
  std::fputs(r.table.c_str(), stdout);
  rp::ground::write_atomically(out + "/trials.csv", r.trials_csv);
  rp::ground::write_atomically(out + "/campaign.json", r.json.dump(2) + "\n");
  std::printf("wrote %s/{campaign.json,trials.csv}\n", out.c_str());
  if (r.complete()) return rp::tools::kOk;
  std::printf(
      "campaign %s is incomplete: %d of %zu trials did not run; run it again into %s "
      "to resume\n",
      c.name.c_str(), r.not_run, trials.size(), out.c_str());
  return rp::tools::kInfrastructure;
}

// Runs the unfinished trials here, `jobs` at a time, recording each one as it ends.
// With `record_frames`, each run also records its SensorFrames in its folder (frames.rpfr), for
// `roverpil replay`.
void run_here(const Campaign& c, const std::vector<std::string>& names, int kept,
              const TrialStore& store, int jobs, bool record_frames) {
  std::vector<rp::tools::PoolRun> runs;
  for (const std::string& name : names) {
    rp::tools::PoolRun r;
    r.name = name;
    r.scenario = store.scenario_path(name);
    r.out = store.run_dir(name);
    if (record_frames) r.record_frames = r.out + "/frames.rpfr";
    runs.push_back(r);
  }
  std::fprintf(stderr, "campaign %s: %zu runs to go, %d kept, %d at a time\n", c.name.c_str(),
               runs.size(), kept, jobs);
  rp::tools::campaign::ProgressLine line("campaign " + c.name, kept);
  rp::tools::run_all(
      runs, "", jobs, [&](int d, int r, int w) { line.update(d, r, w); },
      [&](const rp::tools::PoolRun& r) { store.record_exit(r.name, r.exit_code); });
}

int cmd_campaign(int argc, char** argv) {
  std::string path, out, partition;
  double jobs_arg = 2, chunk = 0;
  bool slurm = false, collect_only = false, record_frames = false;
  rp::tools::Cli cli("campaign",
                     "Monte Carlo trials per terrain class and planner variant, as the paper's "
                     "experiments: writes OUT/trials.csv and OUT/campaign.json (success rate with "
                     "its 95 % margin of error, path inefficiency, overthink, ACE evaluations). "
                     "Rerun into the same folder to resume: finished trials are kept. "
                     "Exit 0 every run ran, 2 bad input, 3 a run could not run.");
  auto& app = cli.app();
  app.add_option("campaign", path, "the campaign file (YAML)")->required()->type_name("FILE");
  cli.number("--jobs", jobs_arg, 1, 64, "runs at a time (here, not under Slurm)", true);
  app.add_option("--out", out, "output folder")->type_name("DIR")->default_str("out/campaign/NAME");
  auto* slurm_flag = app.add_flag(
      "--slurm", slurm,
      "submit the unfinished trials to Slurm as one job array and a dependent collect job");
  app.add_option("--partition", partition, "Slurm partition (with --slurm)")
      ->type_name("P")
      ->needs(slurm_flag);
  cli.number("--chunk", chunk, 1, 1e6, "trials per Slurm array task (with --slurm)", true)
      ->default_str("as few as keep the array at 1000 tasks")
      ->needs(slurm_flag);
  auto* collect_flag =
      app.add_flag("--collect", collect_only,
                   "run nothing: aggregate the trials that finished into campaign.json")
          ->excludes(slurm_flag);
  app.add_flag("--record-frames", record_frames,
               "each trial run here also records its SensorFrames (RUN/frames.rpfr, about 40 MB "
               "a run) for roverpil replay")
      ->excludes(slurm_flag)
      ->excludes(collect_flag);
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    const Campaign c = rp::ground::load_campaign(path);
    if (out.empty()) out = "out/campaign/" + c.name;
    const std::vector<Trial> trials = make_trials(c);
    std::map<std::string, const Variant*> by_name;
    for (const Variant& v : c.variants) by_name[v.name] = &v;
    // Trials an earlier Slurm submission still runs must not run twice.
    if (const std::string jobs = rp::tools::campaign::active_slurm_jobs(out);
        !collect_only && !jobs.empty())
      throw UsageError{"jobs " + jobs + " of an earlier Slurm submission into " + out +
                       " are still queued or running (squeue -j " + jobs +
                       "): wait for them or scancel them, then run again"};
    const TrialStore store(out);
    // Results of an earlier session must not pass for this one's until it has collected.
    if (!collect_only)
      for (const char* f : {"trials.csv", "campaign.json"}) std::filesystem::remove(out + "/" + f);
    std::string model_line;
    for (const Variant& v : c.variants)
      if (v.heuristic == "learned" && model_line.empty())
        model_line = learned_model_line(rp::tools::shipped_model());
    std::vector<std::string> to_run, scenarios;
    for (const Trial& t : trials) {
      scenarios.push_back(scenario_text(c, t, *by_name[t.variant], model_line));
      if (!store.keep_or_reset(t.name(), scenarios.back(), !collect_only))
        to_run.push_back(t.name());
    }
    const int kept = static_cast<int>(trials.size() - to_run.size());
    if (slurm && !to_run.empty()) {
      rp::tools::campaign::SlurmOptions o;
      o.campaign_file = path;
      o.out_dir = out;
      o.name = c.name;
      o.partition = partition;
      o.chunk = static_cast<int>(chunk);
      o.cpus_per_task = c.flight == "emulated" ? 2 : 1;  // ground + emulator both busy
      return rp::tools::campaign::submit_to_slurm(o, to_run);
    }
    if (!collect_only) run_here(c, to_run, kept, store, static_cast<int>(jobs_arg), record_frames);
    return collect(c, trials, scenarios, store, out);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil campaign: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil campaign: %s\n", e.what());
    return rp::tools::kBadInput;
  } catch (const std::exception& e) {  // the folder cannot be written, ...
    std::fprintf(stderr, "roverpil campaign: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
}

}  // namespace

RP_REGISTER_COMMAND(
    "campaign", "Monte Carlo trials per terrain class and planner variant (paper's experiments)",
    cmd_campaign);
