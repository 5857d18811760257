// roverpil demo (interim, until the processor-in-the-loop run exists): one baseline planning
// cycle and one with the gradient-convolution heuristic on the same random complex terrain,
// with the paper's Figure 2 panels written for both.
#include <cstdio>
#include <string>

#include "tools/args.hpp"
#include "tools/command.hpp"
#include "tools/plan_run.hpp"

namespace {

int cmd_demo(int argc, char** argv) {
  try {
    rp::tools::Args a(argc, argv, {"out"}, {});
    const std::string out = a.get("out", "out/demo");
    rp::tools::PlanOptions o;
    o.terrain = "random:cfa=0.12,slope=8,seed=7";
    o.goal_x = 20.0;
    o.goal_y = 0.0;
    for (const char* heuristic : {"none", "gradient"}) {
      o.heuristic = heuristic;
      o.figures_dir = out + "/" + heuristic;
      std::printf("== planning cycle, terrain %s, goal (20, 0) m, heuristic %s ==\n", o.terrain.c_str(), heuristic);
      const int rc = rp::tools::run_plan(o, "demo");
      if (rc != rp::tools::kOk) return rc;
      std::printf("figures: %s/{heightmap,gradient_map,rover_kernel,gradient_costmap,costmap_paths}.png\n\n",
                  o.figures_dir.c_str());
    }
    return rp::tools::kOk;
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil demo: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  }
}

} // namespace

RP_REGISTER_COMMAND("demo", "one planning cycle with and without the gradient heuristic, with figures", cmd_demo);
