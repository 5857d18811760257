// roverpil budget RESULT_DIR|SUITE_DIR [--expect FILE] [--out DIR]
// roverpil budget --sweep SCENARIO [--clock-mhz LO:HI] [--share LO:HI] [--jobs N | --slurm
// [--partition P]] [--out DIR] Timing budget verification (docs/validation.md, "Timing budgets"):
// re-checks stored runs' budgets from their cycles.csv, writes a Markdown report with figures; or
// finds the minimum clock and CPU share that still meet every budget (tools/budget/sweep.hpp).
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "ground/ops/run_files.hpp"
#include "ground/ops/scenario.hpp"
#include "ground/ops/suite_file.hpp"
#include "tools/budget/report.hpp"
#include "tools/budget/sweep.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

namespace budget = rp::tools::budget;
namespace fs = std::filesystem;

// "LO:HI" with both parts numbers.
void range(const std::string& flag, const std::string& text, double& lo, double& hi, double scale) {
  const std::size_t colon = text.find(':');
  double a = 0, b = 0;
  if (colon == std::string::npos || !rp::tools::parse_finite(text.substr(0, colon), a) ||
      !rp::tools::parse_finite(text.substr(colon + 1), b) || !(a > 0) || !(a < b))
    throw rp::tools::UsageError{flag + ": '" + text + "' is not LO:HI with 0 < LO < HI"};
  lo = a * scale;
  hi = b * scale;
}

// A suite file lists scenarios; a scenario has a sequence.
bool is_suite(const std::string& file) {
  try {
    return static_cast<bool>(YAML::LoadFile(file)["scenarios"]);
  } catch (const YAML::Exception&) {
    return false;  // the scenario loader reports what is wrong with it
  }
}

// The limits of --expect for the run named `name`: the scenario itself, or a suite's entry.
const rp::ground::BudgetSet* limits_for(const std::string& file, const std::string& name,
                                        std::vector<rp::ground::Scenario>& loaded) {
  if (file.empty()) return nullptr;
  if (loaded.empty()) {
    if (is_suite(file)) {
      const rp::ground::Suite suite = rp::ground::load_suite(file);
      for (const auto& s : suite.scenarios) loaded.push_back(rp::ground::load_scenario(s));
    } else {
      loaded = {rp::ground::load_scenario(file)};
    }
  }
  for (const auto& s : loaded)
    if (s.name == name) return &s.expect.budgets;
  if (loaded.size() == 1) return &loaded[0].expect.budgets;
  throw rp::tools::UsageError{"--expect " + file + ": no scenario named " + name};
}

int report(const std::string& dir, const std::string& expect, std::string out) {
  std::vector<rp::ground::Scenario> loaded;
  std::vector<budget::RunCheck> runs;
  for (const std::string& d : budget::result_folders(dir)) {
    try {
      budget::RunCheck probe = budget::recheck(d, nullptr);
      const rp::ground::BudgetSet* limits = limits_for(expect, probe.name, loaded);
      runs.push_back(limits ? budget::recheck(d, limits) : probe);
    } catch (const std::runtime_error& e) {  // a result folder missing or garbling a file
      throw rp::tools::UsageError{e.what()};
    }
  }
  if (out.empty()) out = dir + "/budget_report";
  fs::create_directories(out);
  std::vector<std::string> figures;
  for (const auto& r : runs) figures.push_back(budget::draw_figure(r, out));
  rp::ground::write_atomically(out + "/budget.md", budget::markdown(runs, figures));
  int code = rp::tools::kOk;
  for (const auto& run : runs) {
    int met = 0, failed = 0;
    for (const auto& r : run.results) {
      if (r.clock_refused)
        code = std::max<int>(code, rp::tools::kBadInput);
      else if (!r.met)
        code = std::max<int>(code, rp::tools::kExpectationFailed);
      (r.met ? met : failed)++;
    }
    const bool cut_short = !run.summary.value("complete", true);
    if (!run.disagree.empty() || cut_short)
      code = std::max<int>(code, rp::tools::kExpectationFailed);
    std::printf("%-22s %d budgets met, %d not%s%s\n", run.name.c_str(), met, failed,
                run.disagree.empty() ? "" : " (re-check disagrees with the stored verdict)",
                cut_short ? " (the run was cut short: over the cycles it had)" : "");
    for (const auto& r : run.results)
      if (!r.met) std::printf("  %s\n", rp::ground::unmet_text(r).c_str());
  }
  std::printf("wrote %s/budget.md and %zu figure(s)\n", out.c_str(), figures.size());
  return code;
}

int cmd_budget(int argc, char** argv) {
  std::string dir, expect, out, sweep, partition, clock_text = "100:200", share_text = "0.05:1";
  bool slurm = false;
  double jobs = 2, clock_step_mhz = 5, share_step = 0.02;
  rp::tools::Cli cli(
      "budget",
      "Timing budget verification. With a run's or a suite's output folder: re-checks every "
      "budget of expect.budgets from cycles.csv without rerunning and writes DIR/budget_report/"
      "budget.md with a figure per run (planning time against the budget, per-phase stacks, "
      "slack histogram) and the worst case of each budget across the runs. With --sweep "
      "SCENARIO: reruns the scenario under the emulator, bisecting the core clock and the "
      "navigation's CPU share for the lowest that still meets every expectation, and checks "
      "that the decisions, the poses and the emulator's counts stay identical (only time may "
      "change); --slurm runs each round as a Slurm job array. Exit 0 met, 1 a budget failed (or "
      "decisions changed), "
      "2 bad input, 3 a run or a figure could not be made.");
  auto& app = cli.app();
  app.add_option("dir", dir, "a run's output folder, or a suite's")->type_name("DIR");
  app.add_option("--expect", expect,
                 "re-check against this scenario's (or suite's) expect.budgets instead of the "
                 "limits stored with the runs")
      ->type_name("FILE");
  app.add_option("--out", out, "report or sweep folder")
      ->type_name("DIR")
      ->default_str("DIR/budget_report; out/sweep/NAME");
  app.add_option("--sweep", sweep, "find the minimum clock and CPU share for this scenario")
      ->type_name("SCENARIO");
  app.add_option("--clock-mhz", clock_text, "--sweep: the clock range bisected [MHz]")
      ->capture_default_str();
  cli.number("--clock-step-mhz", clock_step_mhz, 0.1, 1000,
             "--sweep: stop when the clock is bracketed this closely [MHz]");
  app.add_option("--share", share_text, "--sweep: the CPU-share range bisected")
      ->capture_default_str();
  cli.number("--share-step", share_step, 0.001, 1,
             "--sweep: stop when the share is bracketed this closely");
  cli.number("--jobs", jobs, 1, 64, "--sweep: runs at a time (here, not under Slurm)", true);
  auto* slurm_flag = app.add_flag("--slurm", slurm,
                                  "--sweep: each round's runs as one Slurm job array, waited for "
                                  "(the sweep folder must be on a filesystem the nodes share)");
  app.add_option("--partition", partition, "Slurm partition (with --slurm)")
      ->type_name("P")
      ->needs(slurm_flag);
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    if (!sweep.empty()) {
      if (!dir.empty()) throw rp::tools::UsageError{"give a DIR or --sweep SCENARIO, not both"};
      budget::SweepOptions o;
      o.scenario = sweep;
      o.out = out;
      o.jobs = static_cast<int>(jobs);
      o.slurm = slurm;
      o.partition = partition;
      range("--clock-mhz", clock_text, o.clock_lo_hz, o.clock_hi_hz, 1e6);
      range("--share", share_text, o.share_lo, o.share_hi, 1);
      if (o.share_hi > 1) throw rp::tools::UsageError{"--share: a share is at most 1"};
      o.clock_resolution_hz = clock_step_mhz * 1e6;
      o.share_resolution = share_step;
      return budget::sweep(o);
    }
    if (slurm) throw rp::tools::UsageError{"--slurm runs a --sweep's runs; a DIR is only read"};
    if (dir.empty()) throw rp::tools::UsageError{"give a DIR, or --sweep SCENARIO"};
    return report(dir, expect, out);
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil budget: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil budget: %s\n", e.what());
    return rp::tools::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil budget: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
}

}  // namespace

RP_REGISTER_COMMAND("budget",
                    "timing budgets: re-check stored runs (report, figures) or --sweep for the "
                    "minimum clock and CPU share",
                    cmd_budget);
