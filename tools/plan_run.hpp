#pragma once
// One planning cycle on a generated terrain, shared by `roverpil plan` and the interim demo.
#include <string>

namespace rp::tools {

struct PlanOptions {
  std::string terrain = "flat";
  double goal_x = 20.0, goal_y = 0.0;
  double heading_deg = 0.0;
  std::string heuristic = "none";  // none | gradient | learned
  std::string tree = "baseline";   // baseline | broad | deep
  int min_evals = -1;              // -1: the planner's default
  bool first_feasible = false;
  bool json = false;
  std::string figures_dir;  // "" = no figures
  std::string record_path;  // "" = no record
  std::string model;        // the learned heuristic's model; "" = the shipped one
};

// Returns a tools::Exit code; reports on stdout (JSON or a summary), errors on stderr.
int run_plan(const PlanOptions& options, const char* command);

}  // namespace rp::tools
