// roverpil demo: the demo scenario as a processor-in-the-loop run — the ground in this process,
// the flight (PowerPC build) under the emulated RAD750 in a second one, linked over DDS — then one
// planning cycle with each heuristic (none, gradient, learned) with the paper's Figure 2 panels.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/plan_run.hpp"
#include "tools/run_report.hpp"
#include "tools/scenario_run.hpp"

namespace {

int cmd_demo(int argc, char** argv) {
  std::string out = "out/demo";
  rp::tools::Cli cli("demo",
                     "The demo scenario as a processor-in-the-loop run (ground here, the PowerPC "
                     "flight under the emulated RAD750 in a second process, over DDS), then one "
                     "planning cycle with each heuristic (none, gradient, learned), with figures.");
  cli.app().add_option("--out", out, "output folder")->type_name("DIR")->capture_default_str();
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    std::printf(
        "== scenarios/demo.yaml: ground + flight on the emulated RAD750, over DDS (loopback) ==\n");
    rp::tools::ScenarioRunOptions ro;
    ro.out_dir = out + "/run";
    const int rc = rp::tools::run_scenario_file("scenarios/demo.yaml", ro, "demo");
    rp::tools::print_outcome_line(ro.out_dir, stdout);
    rp::tools::print_emulator_line(ro.out_dir, stdout);
    if (rc == rp::tools::kBadInput || rc == rp::tools::kInfrastructure) return rc;
    std::printf(
        "results: "
        "%s/"
        "{summary.json,cycles.csv,trajectory.csv,performance.json,path.png,planning_time.png}\n\n",
        ro.out_dir.c_str());

    rp::tools::PlanOptions o;
    o.terrain = "random:cfa=0.12,slope=8,seed=9,clear=3";
    o.goal_x = 20.0;
    for (const std::string heuristic : {"none", "gradient", "learned"}) {
      o.heuristic = heuristic;
      o.figures_dir = out + "/" + heuristic;
      std::printf("== one planning cycle, terrain %s, goal (20, 0) m, heuristic %s ==\n",
                  o.terrain.c_str(), heuristic.c_str());
      const int prc = rp::tools::run_plan(o, "demo");
      if (prc != rp::tools::kOk) return prc;
      std::printf(
          "figures: %s/{heightmap,gradient_map,rover_kernel,gradient_costmap,costmap_paths%s}"
          ".png\n\n",
          o.figures_dir.c_str(), heuristic == "learned" ? ",learned_map,learned_channels" : "");
    }
    return rc;
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil demo: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND("demo", "the demo scenario over DDS, then one planning cycle with figures",
                    cmd_demo);
