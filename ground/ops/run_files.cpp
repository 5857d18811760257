#include "ground/ops/run_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ground/ops/budget.hpp"

namespace rp::ground {

// Writes `text` to path via a temporary file, so a half-written file never carries the name.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::string cycles_csv(const RunRecord& r) {
  std::ostringstream o;
  o.precision(17);
  o << "cycle,t_capture_s,t_ready_s,t_issue_s,planning_time_s,budget_s,slack_s,stopped_s,counted,"
       "ace_evaluations,paths_ranked,paths_evaluated,paths_feasible,outcome,maneuver,turn_deg,"
       "curvature_1pm,"
       "length_m,x_m,y_m,heading_deg,map_s,terrain_analysis_s,ranking_s,ace_s,step,estimate_x_m,"
       "estimate_y_m,estimate_heading_deg,heuristic_s,nav_cpu_share";
  // The emulator's performance counters per phase (0 natively): docs/link.md, "Outputs".
  for (const char* p : kPhaseNames) o << ',' << p << "_cycles," << p << "_instructions";
  o << '\n';
  static const char* kKinds[] = {"none", "turn", "arc"};
  static const char* kOutcomes[] = {"path_found", "no_feasible_path", "goal_reached"};
  for (const auto& c : r.cycles) {
    o << c.cycle << ',' << c.t_capture << ',' << c.t_ready << ',' << c.t_issue << ',' << c.planning
      << ',' << c.budget << ',' << (c.budget - c.planning) << ',' << c.stopped << ','
      << (c.counted ? 1 : 0) << ',' << c.report.ace_evaluations << ',' << c.report.paths_ranked
      << ',' << c.report.paths_evaluated << ',' << c.report.paths_feasible << ','
      << kOutcomes[c.command.outcome] << ',' << kKinds[c.command.kind] << ','
      << c.command.turn_rad / kDeg << ',' << c.command.curvature << ',' << c.command.length_m << ','
      << c.at_capture.x << ',' << c.at_capture.y << ',' << c.at_capture.h / kDeg;
    for (int p = 0; p < 4; ++p) o << ',' << c.report.phase_s[p];
    // The learned heuristic's inference phase came later: appended, so columns keep their place.
    o << ',' << c.step << ',' << c.estimate.x << ',' << c.estimate.y << ',' << c.estimate.h / kDeg
      << ',' << c.report.phase_s[4] << ',' << c.cpu_share;
    for (int p = 0; p < kPhases; ++p)
      o << ',' << c.report.phase_cycles[p] << ',' << c.report.phase_instructions[p];
    o << '\n';
  }
  return o.str();
}

std::string trajectory_csv(const RunRecord& r) {
  std::ostringstream o;
  o.precision(17);
  o << "t_s,x_m,y_m,heading_deg,roll_deg,pitch_up_deg,clearance_m,slip,settled\n";
  for (const auto& p : r.trajectory)
    o << p.t << ',' << p.x << ',' << p.y << ',' << p.h / kDeg << ',' << p.roll_deg << ','
      << p.pitch_deg << ',' << p.clearance_m << ',' << p.slip << ',' << (p.settled ? 1 : 0) << '\n';
  return o.str();
}

}  // namespace rp::ground
