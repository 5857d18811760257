// roverpil demo: the demo scenario as a processor-in-the-loop run — the ground in this process,
// the flight (PowerPC build) under the emulated RAD750 in a second one, linked over DDS — then one
// planning cycle with and without the gradient heuristic with the paper's Figure 2 panels.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/args.hpp"
#include "tools/command.hpp"
#include "tools/plan_run.hpp"
#include "tools/scenario_run.hpp"

namespace {

void print_run_summary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  const auto j = nlohmann::json::parse(f, nullptr, false);
  if (j.is_discarded()) return;
  const auto& pt = j["planning_time_s"];
  std::printf(
      "outcome %s after %d cycles; drove %.1f m for %.1f m straight-line (inefficiency %.0f %%)\n",
      j["outcome"].get<std::string>().c_str(), j["cycles"].get<int>(),
      j["path_length_m"].get<double>(), j["straight_line_m"].get<double>(),
      100 * j["path_inefficiency"].get<double>());
  std::printf("ACE evaluations per cycle: mean %.0f, max %.0f\n",
              j["ace_evaluations_mean"].get<double>(), j["ace_evaluations_max"].get<double>());
  std::printf(
      "planning time (%s) p50 %.2f s, p95 %.2f s, max %.2f s; budget p50 %.2f s, min %.2f s\n",
      pt["clock"].get<std::string>().c_str(), pt["p50"].get<double>(), pt["p95"].get<double>(),
      pt["max"].get<double>(), j["budget_s"]["p50"].get<double>(),
      j["budget_s"]["min"].get<double>());
  std::printf(
      "overthink: %.0f %% of cycles by ACE count (> 275), %.0f %% by time (rover stopped %.0f s)\n",
      100 * j["overthink_rate_ace"].get<double>(), 100 * j["overthink_rate_time"].get<double>(),
      j["stopped_time_s"].get<double>());
  std::ifstream pf(dir + "/performance.json");
  const auto p = nlohmann::json::parse(pf, nullptr, false);
  if (!p.is_discarded() && j.contains("emulator"))
    std::printf(
        "emulator: %.0f M instructions, %.1f MIPS, real-time factor %.2f (emulated s per host s)\n",
        j["emulator"]["instructions"].get<double>() * 1e-6, p["emulator_mips"].get<double>(),
        p["realtime_factor"].get<double>());
}

int cmd_demo(int argc, char** argv) {
  try {
    rp::tools::Args a(argc, argv, {"out"}, {});
    const std::string out = a.get("out", "out/demo");
    std::printf(
        "== scenarios/demo.yaml: ground + flight on the emulated RAD750, over DDS (loopback) ==\n");
    rp::tools::ScenarioRunOptions ro;
    ro.out_dir = out + "/run";
    const int rc = rp::tools::run_scenario_file("scenarios/demo.yaml", ro, "demo");
    if (rc == rp::tools::kBadInput || rc == rp::tools::kInfrastructure) return rc;
    print_run_summary(ro.out_dir);
    std::printf(
        "results: "
        "%s/"
        "{summary.json,cycles.csv,trajectory.csv,performance.json,path.png,planning_time.png}\n\n",
        ro.out_dir.c_str());

    rp::tools::PlanOptions o;
    o.terrain = "random:cfa=0.12,slope=8,seed=9,clear=3";
    o.goal_x = 20.0;
    for (const char* heuristic : {"none", "gradient"}) {
      o.heuristic = heuristic;
      o.figures_dir = out + "/" + heuristic;
      std::printf("== one planning cycle, terrain %s, goal (20, 0) m, heuristic %s ==\n",
                  o.terrain.c_str(), heuristic);
      const int prc = rp::tools::run_plan(o, "demo");
      if (prc != rp::tools::kOk) return prc;
      std::printf(
          "figures: "
          "%s/{heightmap,gradient_map,rover_kernel,gradient_costmap,costmap_paths}.png\n\n",
          o.figures_dir.c_str());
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
