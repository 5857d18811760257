#include "flight/app/flight_loop.hpp"

#include "flight/math/fmath.hpp"
#include "flight/paths/path_tree.hpp"

namespace rp::flight {

// The frame's pose is where the rover was when the frame was captured, as the maneuver the flight
// commanded last began; the new plan starts where that maneuver will end.
Pose2 predict_end(const Pose2& at_capture, const Maneuver& m) {
  if (m.kind == Maneuver::Kind::kTurn)
    return {at_capture.x, at_capture.y, at_capture.heading + m.turn_rad};
  if (m.kind != Maneuver::Kind::kArc) return at_capture;
  const double k = m.curvature, d = m.length_m;
  if (k == 0.0) return compose(at_capture, d, 0.0, 0.0);
  return compose(at_capture, fm::sin(k * d) / k, (1.0 - fm::cos(k * d)) / k, k * d);
}

CycleInput input_from(const msg::SensorFrame& f, const std::vector<Point3f>& points) {
  CycleInput in;
  in.pose = in.plan_from = {f.x_m, f.y_m, f.heading_rad};
  in.points = points.data();
  in.point_count = static_cast<int>(points.size());
  in.goal = {f.goal_x_m, f.goal_y_m, f.goal_tolerance_m};
  in.current_curvature = f.current_curvature;
  return in;
}

int run_flight_loop(Planner& planner, FlightPort& port, std::string& error) {
  msg::SensorFrame frame;
  std::vector<Point3f> points;
  Maneuver executing;  // what the rover drives while this cycle plans
  for (;;) {
    if (!port.receive(frame, error)) return error.empty() ? 0 : 2;
    // Same layout (three floats); copied once per frame, outside the planning cycle.
    points.resize(frame.points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      points[i] = {frame.points[i].x, frame.points[i].y, frame.points[i].z};
    const double t_start = port.clock().now_s();
    CycleInput in = input_from(frame, points);
    in.plan_from = predict_end(in.pose, executing);
    const CycleResult r = planner.plan(in, port.clock());
    executing = r.maneuver;
    msg::DriveCommand cmd;
    cmd.cycle = frame.cycle;
    cmd.outcome = static_cast<std::uint8_t>(r.outcome);
    cmd.kind = static_cast<std::uint8_t>(r.maneuver.kind);
    cmd.turn_rad = r.maneuver.turn_rad;
    cmd.curvature = r.maneuver.curvature;
    cmd.length_m = r.maneuver.length_m;
    cmd.t_issue_s = port.issue_time(frame, r);
    msg::CycleReport rep;
    rep.cycle = frame.cycle;
    rep.t_start_s = t_start;
    rep.t_issue_s = cmd.t_issue_s;
    for (int p = 0; p < kPhaseCount; ++p) rep.phase_s[p] = r.stats.phase_s[p];
    rep.ace_evaluations = r.stats.ace_evaluations;
    rep.paths_ranked = r.stats.ranking.paths_ranked;
    rep.paths_evaluated = r.stats.paths_evaluated;
    rep.paths_feasible = r.stats.paths_feasible;
    if (!port.send(cmd, rep, error)) return 3;
  }
}

}  // namespace rp::flight
