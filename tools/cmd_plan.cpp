// roverpil plan: one planning cycle with the rover at the origin.
#include <cstdio>

#include "tools/args.hpp"
#include "tools/command.hpp"
#include "tools/plan_run.hpp"

namespace {

const char* kUsage =
    "usage: roverpil plan --terrain SPEC --goal X,Y [--heading DEG] [--heuristic none|gradient]\n"
    "                     [--tree baseline|broad|deep] [--min-evals M] [--first-feasible]\n"
    "                     [--json] [--figures DIR] [--record FILE]\n"
    "SPEC: flat | plane:SLOPE_DEG | step:HEIGHT_M@X_M | rock:DIAMETER_M@X,Y |\n"
    "      random:cfa=K,slope=DEG,seed=N   (docs/terrain.md)\n";

int cmd_plan(int argc, char** argv) {
  using rp::tools::Args;
  try {
    Args a(argc, argv,
           {"terrain", "goal", "heading", "heuristic", "tree", "min-evals", "figures", "record"},
           {"json", "first-feasible", "help"});
    if (a.flag("help")) {
      std::fputs(kUsage, stdout);
      return rp::tools::kOk;
    }
    if (!a.positional().empty())
      throw rp::tools::UsageError{"unexpected argument '" + a.positional()[0] + "'"};
    if (!a.has("goal")) throw rp::tools::UsageError{"--goal X,Y is required"};
    rp::tools::PlanOptions o;
    o.terrain = a.get("terrain", "flat");
    Args::parse_pair("--goal", a.get("goal", ""), &o.goal_x, &o.goal_y);
    o.heading_deg = a.number("heading", 0.0);
    o.heuristic = a.get("heuristic", "none");
    o.tree = a.get("tree", "baseline");
    if (a.has("min-evals")) {
      const double m = a.number("min-evals", 0);
      if (m < 0 || m != static_cast<int>(m))
        throw rp::tools::UsageError{"--min-evals: must be a whole number >= 0"};
      o.min_evals = static_cast<int>(m);
    }
    o.first_feasible = a.flag("first-feasible");
    o.json = a.flag("json");
    o.figures_dir = a.get("figures", "");
    o.record_path = a.get("record", "");
    return rp::tools::run_plan(o, "plan");
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil plan: %s\n%s", e.what.c_str(), kUsage);
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND("plan", "run one planning cycle on a generated terrain", cmd_plan);
