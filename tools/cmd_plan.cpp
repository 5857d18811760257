// roverpil plan: one planning cycle with the rover at the origin.
#include <cstdio>

#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/plan_run.hpp"

namespace {

int cmd_plan(int argc, char** argv) {
  rp::tools::PlanOptions o;
  double min_evals = -1;
  rp::tools::Cli cli("plan",
                     "One planning cycle with the rover at the origin facing --heading, on a "
                     "generated terrain or a DEM; prints the chosen path and the cycle's "
                     "statistics (or JSON). SPEC: flat | plane:SLOPE_DEG | step:HEIGHT_M@X_M | "
                     "rock:DIAMETER_M@X,Y | random:cfa=K,slope=DEG,seed=N | dem:FILE.tif "
                     "(docs/terrain.md).");
  auto& app = cli.app();
  app.add_option("--terrain", o.terrain, "terrain SPEC")->type_name("SPEC")->capture_default_str();
  cli.pair("--goal", o.goal_x, o.goal_y, -1e4, 1e4, "goal in the rover frame [m]")->required();
  cli.number("--heading", o.heading_deg, -360, 360, "rover heading [deg]");
  cli.choice("--heuristic", o.heuristic, {"none", "gradient", "learned"}, "ranking heuristic");
  app.add_option("--model", o.model,
                 "the learned heuristic's model file (default: the shipped one)")
      ->type_name("FILE");
  cli.choice("--tree", o.tree, {"baseline", "broad", "deep"}, "path tree");
  cli.number("--min-evals", min_evals, 0, 1e6, "the stop rule's M (ACE evaluations)", true)
      ->default_str("250");
  app.add_flag("--first-feasible", o.first_feasible, "stop at the first feasible path");
  app.add_flag("--json", o.json, "print the cycle as JSON");
  app.add_option("--figures", o.figures_dir, "write the cycle's PNGs to DIR")->type_name("DIR");
  app.add_option("--record", o.record_path, "write the cycle record to FILE")->type_name("FILE");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  o.min_evals = static_cast<int>(min_evals);
  try {
    return rp::tools::run_plan(o, "plan");
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil plan: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  }
}

}  // namespace

RP_REGISTER_COMMAND("plan", "run one planning cycle on a generated terrain", cmd_plan);
