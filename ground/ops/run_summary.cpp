#include "ground/ops/run_summary.hpp"

#include <algorithm>
#include <cmath>

namespace rp::ground {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

nlohmann::ordered_json summary(const RunRecord& r, double straight_line, bool expectations_met,
                               const std::vector<std::string>& failed) {
  std::vector<double> planning, ace;
  int over_ace = 0, over_time = 0, counted = 0;
  double budget_min = INFINITY;
  std::vector<double> budgets, phase_mean(5, 0.0);
  double planning_sum = 0;
  for (const auto& c : r.cycles) {
    planning.push_back(c.planning);
    planning_sum += c.planning;
    ace.push_back(c.report.ace_evaluations);
    over_ace += c.report.ace_evaluations > kOverthinkAce;
    for (int p = 0; p < 5; ++p) phase_mean[p] += c.report.phase_s[p] / r.cycles.size();
    if (!c.counted) continue;
    ++counted;
    over_time += c.stopped > 0.0;
    budgets.push_back(c.budget);
    budget_min = std::min(budget_min, c.budget);
  }
  nlohmann::ordered_json j;
  const bool success = r.outcome == "reached_goal";
  j["outcome"] = r.outcome;
  j["detail"] = r.detail;
  j["success"] = success;
  j["complete"] = r.complete;
  j["scenario"] = r.sc.name;
  j["flight_mode"] = r.sc.flight;
  j["seed"] = r.sc.seed;
  j["path_length_m"] = r.path_length;
  j["straight_line_m"] = straight_line;
  // The paper's path inefficiency (driven length over the straight line, minus one), with the
  // straight line drawn to where the rover truly reached each waypoint's goal circle rather than
  // to its centre: a rover that stops inside the tolerance short of the goal would otherwise
  // score below zero. Only a completed traverse has one.
  j["straight_line_reached_m"] = r.straight_reached;
  if (success && r.straight_reached > 0)
    j["path_inefficiency"] = r.path_length / r.straight_reached - 1.0;
  else
    j["path_inefficiency"] = nullptr;
  j["cycles"] = r.cycles.size();
  double ace_sum = 0;
  for (double a : ace) ace_sum += a;
  j["ace_evaluations_mean"] = ace.empty() ? 0.0 : ace_sum / ace.size();
  j["ace_evaluations_max"] = ace.empty() ? 0.0 : *std::max_element(ace.begin(), ace.end());
  j["overthink_rate_ace"] = r.cycles.empty() ? 0.0 : double(over_ace) / r.cycles.size();
  j["overthink_rate_time"] = counted ? double(over_time) / counted : 0.0;
  j["stopped_time_s"] = r.stopped_total;
  j["elapsed_s"] = r.t;
  const Pose2& est = r.final_estimate.pose;
  j["pose_estimate"] = {{"model", r.sc.pose_estimate},
                        {"final_error_m", std::hypot(est.x_m - r.pose.x, est.y_m - r.pose.y)},
                        {"max_error_m", r.max_estimate_error},
                        {"distance_m", r.final_estimate.distance_m}};
  // Where the rover truly ended against the last waypoint: the flight judged "reached" from its
  // own estimate.
  j["goal_error_m"] = r.last_goal ? nlohmann::ordered_json(std::hypot(r.last_goal->x_m - r.pose.x,
                                                                      r.last_goal->y_m - r.pose.y))
                                  : nlohmann::ordered_json(nullptr);
  j["planning_time_s"] = {
      {"p50", percentile(planning, 0.5)},
      {"p95", percentile(planning, 0.95)},
      {"mean", planning.empty() ? 0.0 : planning_sum / planning.size()},
      {"max", planning.empty() ? 0.0 : *std::max_element(planning.begin(), planning.end())},
      {"clock", r.sc.flight == "native" ? "ace_count_model" : "emulated"}};
  j["phase_time_s"] = {{"map", phase_mean[0]},
                       {"terrain_analysis", phase_mean[1]},
                       {"ranking", phase_mean[2]},
                       {"ace", phase_mean[3]},
                       {"heuristic", phase_mean[4]}};
  j["budget_s"] = {{"p50", percentile(budgets, 0.5)}, {"min", budgets.empty() ? 0.0 : budget_min}};
  const SafetySummary& safety = r.safety;
  nlohmann::ordered_json violations = nlohmann::json::array();
  for (const auto& v : safety.violations)
    violations.push_back(
        {{"t_s", v.t_s}, {"x_m", v.x_m}, {"y_m", v.y_m}, {"limit", v.limit}, {"why", v.why}});
  j["safety"] = {{"min_clearance_m", safety.min_clearance_m},
                 {"max_tilt_deg", safety.max_tilt_deg},
                 {"max_wheel_drop_m", safety.max_wheel_drop_m},
                 {"max_rocker_deg", safety.max_rocker_deg},
                 {"max_bogie_deg", safety.max_bogie_deg},
                 {"samples", safety.samples},
                 {"violations", violations}};
  j["expectations_met"] = expectations_met;
  j["expectations_failed"] = failed;
  return j;
}

}  // namespace rp::ground
