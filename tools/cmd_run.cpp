// roverpil run SCENARIO.yaml: the ground (this process) and the flight (a second process) over
// DDS, in lockstep (ground/ops/run.hpp). Prints the outcome line; exit codes 0 met expectations,
// 1 did not, 2 bad input, 3 infrastructure (e.g. the flight stopped answering).
#include <cstdio>
#include <filesystem>

#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/run_report.hpp"
#include "tools/scenario_run.hpp"

namespace {

int cmd_run(int argc, char** argv) {
  rp::tools::ScenarioRunOptions o;
  std::string path;
  double seed = -1, domain = -1;
  rp::tools::Cli cli("run",
                     "Runs a scenario: ground and flight as two processes over DDS (loopback). "
                     "Writes OUT/summary.json, cycles.csv, trajectory.csv, path.png and "
                     "planning_time.png (docs/scenario-format.md).");
  auto& app = cli.app();
  app.add_option("scenario", path, "the scenario file (YAML)")->required()->type_name("FILE");
  cli.choice("--flight", o.flight, {"native", "emulated"},
             "flight build: native (host, ACE-count clock) or emulated (PowerPC under the RAD750 "
             "emulator)")
      ->default_str("the scenario's");
  cli.number("--seed", seed, 0, 9007199254740992.0, "random seed of terrain, noise and slip", true)
      ->default_str("the scenario's");
  app.add_option("--out", o.out_dir, "output folder")->type_name("DIR")->default_str("out/NAME");
  cli.number("--domain", domain, 1, 100, "DDS domain id", true)->default_str("first free");
  app.add_flag("--quiet", o.quiet, "no progress lines on stderr");
  cli.number("--clock-hz", o.clock_hz, 1e6, 1e10,
             "emulated core clock, replacing the timing profile's [Hz]")
      ->default_str("the profile's");
  cli.number("--nav-cpu-share", o.nav_cpu_share, 0.01, 1,
             "share of the CPU given to navigation, for the whole run (set steps included)")
      ->default_str("the scenario's");
  app.add_option("--record-frames", o.record_frames,
                 "also write every SensorFrame sent, framed, to FILE (for replays)")
      ->type_name("FILE");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  o.seed = static_cast<long long>(seed);
  o.domain = static_cast<long long>(domain);
  std::string out;
  const int rc = rp::tools::run_scenario_file(path, o, "run", &out);
  if (!out.empty() && std::filesystem::exists(out + "/summary.json")) {
    rp::tools::print_outcome_line(out, stdout);
    std::printf("%s: wrote %s/{summary.json,cycles.csv,trajectory.csv}\n", path.c_str(),
                out.c_str());
  }
  return rc;
}

}  // namespace

RP_REGISTER_COMMAND("run", "run a scenario: ground and flight as two processes over DDS", cmd_run);
