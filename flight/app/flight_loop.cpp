#include "flight/app/flight_loop.hpp"

#include <algorithm>

#include "flight/app/posix_io.hpp"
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

namespace {

bool to_polygon(const msg::Zone& z, Polygon& out, const char* what, std::string& error) {
  if (z.size() > static_cast<std::size_t>(kMaxPolygonVertices)) {
    error = std::string(what) + " zone with " + std::to_string(z.size()) + " vertices (at most " +
            std::to_string(kMaxPolygonVertices) + ")";
    return false;
  }
  out.n = static_cast<int>(z.size());
  for (int i = 0; i < out.n; ++i) {
    out.x[i] = z[i].x_m;
    out.y[i] = z[i].y_m;
  }
  return true;
}

}  // namespace

bool input_from(const msg::SensorFrame& f, const std::vector<Point3f>& points, CycleInput& in,
                std::string& error) {
  in = CycleInput{};
  in.pose = in.plan_from = {f.x_m, f.y_m, f.heading_rad};
  in.points = points.data();
  in.point_count = static_cast<int>(points.size());
  in.goal = {f.goal.x_m, f.goal.y_m, f.goal.tolerance_m};
  in.current_curvature = f.current_curvature;
  if (f.goal.keep_out.size() > static_cast<std::size_t>(kMaxKeepOut)) {
    error = "frame " + std::to_string(f.cycle) + ": " + std::to_string(f.goal.keep_out.size()) +
            " keep-out zones (at most " + std::to_string(kMaxKeepOut) + ")";
    return false;
  }
  in.keep_out.n = static_cast<int>(f.goal.keep_out.size());
  for (int z = 0; z < in.keep_out.n; ++z)
    if (!to_polygon(f.goal.keep_out[z], in.keep_out.zone[z], "keep-out", error)) return false;
  return to_polygon(f.goal.keep_in, in.keep_out.keep_in, "keep-in", error);
}

void snapshot(const Costmap& costmap, msg::CostmapSnapshot& out) {
  const int n = costmap.size();
  const double cell = costmap.params().cell_m;
  out.x0_m = costmap.cell_x(0) - 0.5 * cell;
  out.y0_m = costmap.cell_y(0) - 0.5 * cell;
  out.cell_m = cell;
  out.size = static_cast<std::uint16_t>(n);
  out.cells.resize(static_cast<std::size_t>(n) * n);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const CostCell& c = costmap.get(ix, iy);
      std::uint8_t code = msg::kCellUnknown;
      if (c.state == CellState::kKeepOut)
        code = msg::kCellKeepOut;
      else if (c.state == CellState::kLethalTilt || c.state == CellState::kLethalFit)
        code = msg::kCellLethal;
      else if (c.state == CellState::kKnown)
        code = static_cast<std::uint8_t>(
            1 + std::min(msg::kCellMaxKnown - 1.0, c.cost / msg::kCellCostStep));
      out.cells[static_cast<std::size_t>(ix) + static_cast<std::size_t>(iy) * n] = code;
    }
}

bool load_model_file(Planner& planner, const std::string& path, std::string& error) {
  if (path.empty()) {
    if (!planner.params().learned.enabled) return true;
    error = "the learned heuristic is on but no model file was given";
    return false;
  }
  std::vector<std::uint8_t> bytes;
  if (!read_file(path.c_str(), bytes)) {
    error = "model file '" + path + "': cannot be read";
    return false;
  }
  if (planner.load_model(bytes.data(), bytes.size(), error)) return true;
  error = "model file '" + path + "': " + error;
  return false;
}

bool configure_from(Planner& planner, const msg::Goal& g, std::string& error) {
  OperatorSettings s;
  s.gradient = g.heuristic == 1;
  s.learned = g.heuristic == 2;
  s.min_evaluations = g.min_evaluations;
  s.first_feasible = g.first_feasible;
  ParamError pe;
  if (planner.configure(s, pe)) return true;
  error = std::string("planner settings: ") + pe.message;
  return false;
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
    CycleInput in;
    if (!input_from(frame, points, in, error) || !configure_from(planner, frame.goal, error))
      return 2;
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
    // The costmap snapshot is built before the issue time is read: under the emulator the
    // command leaves after it, so its cost counts as planning time (about 1 ms emulated: the
    // demo's planning p50 went from 0.9569 to 0.9579 s).
    msg::CycleReport rep;
    snapshot(planner.costmap(), rep.costmap);
    cmd.t_issue_s = port.issue_time(frame, r);
    rep.cycle = frame.cycle;
    rep.t_start_s = t_start;
    rep.t_issue_s = cmd.t_issue_s;
    for (int p = 0; p < kPhaseCount; ++p) {
      rep.phase_s[p] = r.stats.phase_s[p];
      rep.phase_cycles[p] = r.stats.phase_cycles[p];
      rep.phase_instructions[p] = r.stats.phase_instructions[p];
    }
    rep.ace_evaluations = r.stats.ace_evaluations;
    rep.paths_ranked = r.stats.ranking.paths_ranked;
    rep.paths_evaluated = r.stats.paths_evaluated;
    rep.paths_feasible = r.stats.paths_feasible;
    if (!port.send(cmd, rep, error)) return 3;
  }
}

}  // namespace rp::flight
