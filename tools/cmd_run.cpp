// roverpil run SCENARIO.yaml [--flight native|emulated] [--seed N] [--out DIR] [--domain N]
// [--quiet]
//                            [--record-frames FILE]
// Starts the ground (this process) and the flight (a second process) over DDS and runs the
// scenario in lockstep (ground/ops/run.hpp). Exit codes: 0 met expectations, 1 did not,
// 2 bad input, 3 infrastructure (e.g. the flight stopped answering).
#include <cstdio>
#include <filesystem>

#include "tools/args.hpp"
#include "tools/command.hpp"
#include "tools/scenario_run.hpp"

namespace {

int cmd_run(int argc, char** argv) {
  rp::tools::ScenarioRunOptions o;
  std::string path;
  try {
    rp::tools::Args a(argc, argv, {"flight", "seed", "out", "domain", "record-frames"}, {"quiet"});
    if (a.positional().size() != 1) throw rp::tools::UsageError{"expected one SCENARIO.yaml"};
    path = a.positional()[0];
    o.flight = a.get("flight", "");
    o.out_dir = a.get("out", "");
    o.seed = static_cast<long long>(a.number("seed", -1));
    o.domain = static_cast<long long>(a.number("domain", -1));
    o.quiet = a.flag("quiet");
    o.record_frames = a.get("record-frames", "");
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil run: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  }
  std::string out;
  const int rc = rp::tools::run_scenario_file(path, o, "run", &out);
  if (!out.empty() && std::filesystem::exists(out + "/summary.json"))
    std::printf("%s: wrote %s/{summary.json,cycles.csv,trajectory.csv}\n", path.c_str(),
                out.c_str());
  return rc;
}

}  // namespace

RP_REGISTER_COMMAND("run", "run a scenario: ground and flight as two processes over DDS", cmd_run);
