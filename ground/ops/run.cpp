#include "ground/ops/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "ground/dynamics/motion.hpp"
#include "ground/ops/flight_process.hpp"
#include "ground/ops/run_figures.hpp"
#include "ground/ops/run_files.hpp"
#include "ground/ops/run_record.hpp"
#include "ground/ops/run_summary.hpp"
#include "ground/ops/run_timing.hpp"
#include "ground/rover/settle.hpp"
#include "ground/sensors/pose_estimate.hpp"
#include "ground/sensors/stereo.hpp"
#include "ground/sensors/truth_scan.hpp"
#include "ground/sim/drive.hpp"
#include "ground/sim/referee.hpp"
#include "ground/terrain/terrain_io.hpp"
#include "interfaces/dds/link.hpp"

namespace rp::ground {

namespace {

void set_planner(msg::Goal& g, const PlannerConfig& p) {
  g.heuristic = p.heuristic == "gradient" ? 1 : p.heuristic == "learned" ? 2 : 0;
  g.min_evaluations = p.min_evaluations;
  g.first_feasible = p.first_feasible;
}

// The loop's state: the record it fills, and the models and link state that produce it.
struct Run : RunRecord {
  Run(const Scenario& s, const HeightGrid& t, const RunOptions& o) : RunRecord(s, t), opt(o) {}
  const RunOptions& opt;
  Pose leg_from;  // where the current AutoNav segment started
  std::chrono::steady_clock::time_point last_progress{};
  // Host time enters only the progress line (never a result): the whole run's real-time factor.
  const std::chrono::steady_clock::time_point host_start = std::chrono::steady_clock::now();
  // The ground's models: KINSOL settling, CVODE motion with slip, the safety referee, NavCam
  // stereo.
  RoverSettler* settler = nullptr;
  RoverMotion* motion = nullptr;
  SafetyReferee* referee = nullptr;
  const StereoCamera* camera = nullptr;
  const std::vector<StereoCamera>* panorama = nullptr;
  PoseEstimator* estimator = nullptr;  // visual odometry: the pose the flight is told
  double last_z = 0;                   // settled body height at the last sample
  // The last sample's settled state, if it settled: the NavCam frame is taken where the rover
  // stopped, at that sample's pose, and settling is a function of the pose alone.
  bool last_settled = false;
  SettledState last_state;
  std::ofstream* frame_log = nullptr;  // RunOptions::record_frames
  // The sequence state: zones and settings in force, as the flight receives them with each frame.
  msg::Goal sequence_state;
  TimingConfig timing;  // the scenario's, as `set` steps changed it
  std::vector<std::pair<std::string, std::vector<cv::Point2f>>> keep_out;  // (step, polygon)
  std::vector<cv::Point2f> keep_in;
};

// Keeps the latest known code of each reported cell (an unknown report does not erase one).
void remember_costmap(Run& r, const msg::CostmapSnapshot& c) {
  r.costmap_cell_m = c.cell_m;
  for (std::size_t iy = 0; iy < c.size; ++iy)
    for (std::size_t ix = 0; ix < c.size; ++ix) {
      const std::uint8_t code = c.cells[ix + iy * c.size];
      if (code == msg::kCellUnknown) continue;
      const long wx = std::lround(c.x0_m / c.cell_m) + static_cast<long>(ix);
      const long wy = std::lround(c.y0_m / c.cell_m) + static_cast<long>(iy);
      r.costmap_cells[{wx, wy}] = code;
    }
}

// The first operator-zone rule the body origin at (x, y) breaks, or "".
std::string zone_violation(const Run& r, double x, double y) {
  const cv::Point2f at(static_cast<float>(x),
                       static_cast<float>(y));  // pointPolygonTest takes float
  for (const auto& [where, poly] : r.keep_out)
    if (cv::pointPolygonTest(poly, at, false) > 0) return "entered the keep-out zone of " + where;
  if (!r.keep_in.empty() && cv::pointPolygonTest(r.keep_in, at, false) < 0)
    return "left the keep-in zone";
  return "";
}

void remember_settled(Run& r, const TrajectorySample& s) {
  r.last_settled = s.settled;
  if (s.settled) r.last_state = s.state;
}

// The settled state at the rover's pose: the last sample's where it stands there (as it does
// after every maneuver), else settled anew (the same result: a settle depends on nothing else).
SettledState settled_here(const Run& r) {
  const Pose2 here{r.pose.x, r.pose.y, r.pose.h};
  const Pose2& last = r.last_state.pose;
  if (r.last_settled && last.x_m == here.x_m && last.y_m == here.y_m &&
      last.heading_rad == here.heading_rad)
    return r.last_state;
  return r.settler->settle(r.terrain, here);
}

// Drives a maneuver with the dynamics, feeding every sample to the trajectory, the referee and
// the operator-zone check. Returns false at a safety violation (the run's outcome is then set).
bool drive(Run& r, const ground::Maneuver& m) {
  bool safe = true;
  r.motion->execute(m, [&](const TrajectorySample& s) {
    if (s.settled) r.last_z = s.state.z_m;
    remember_settled(r, s);
    // The driven length: the body origin's true path, slip included (as `roverpil drive`
    // reports it), not the commanded maneuver lengths.
    if (!r.trajectory.empty())
      r.path_length +=
          std::hypot(s.pose.x_m - r.trajectory.back().x, s.pose.y_m - r.trajectory.back().y);
    r.trajectory.push_back({s.t_s, s.pose.x_m, s.pose.y_m, s.pose.heading_rad,
                            s.settled ? s.state.roll_rad / kDeg : 0.0,
                            s.settled ? -s.state.pitch_rad / kDeg : 0.0,
                            s.settled ? s.state.belly_clearance_m : 0.0, s.slip, s.settled});
    const auto v = r.referee->check(s);
    const std::string zone = zone_violation(r, s.pose.x_m, s.pose.y_m);
    if (v.empty() && zone.empty()) return true;
    r.outcome = "safety_violation";
    r.detail = v.empty() ? zone + " at (" + std::to_string(s.pose.x_m) + ", " +
                               std::to_string(s.pose.y_m) + ")"
                         : v.front().why;
    safe = false;
    return false;
  });
  const MotionState& st = r.motion->state();
  r.pose = {st.pose.x_m, st.pose.y_m, st.pose.heading_rad};
  const PoseEstimate& e = r.estimator->update(st.pose, r.last_z);
  r.max_estimate_error =
      std::max(r.max_estimate_error, std::hypot(e.pose.x_m - r.pose.x, e.pose.y_m - r.pose.y));
  r.t = st.t_s;
  return safe;
}

// The rover stands still until t (waiting for a command): the next maneuver starts from rest.
void wait_until(Run& r, double t) {
  if (t <= r.t) return;
  r.motion->rest_until(t);
  r.t = t;
}

// The maneuver the flight commanded; false for none.
bool maneuver_of(const msg::DriveCommand& c, ground::Maneuver& m) {
  if (c.kind == 1) m = ground::Maneuver::turn(c.turn_rad);
  if (c.kind == 2) m = ground::Maneuver::arc(c.curvature, c.length_m);
  return c.kind == 1 || c.kind == 2;
}

void progress(Run& r, double goal_x, double goal_y, double planning) {
  if (!r.opt.progress) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - r.last_progress < std::chrono::seconds(1)) return;
  r.last_progress = now;
  const double host_s = std::chrono::duration<double>(now - r.host_start).count();
  std::fprintf(stderr,
               "cycle %zu  t %.0f s  %.1f m to goal  planning %.2f s  real-time factor %.1f\n",
               r.cycles.size(), r.t, std::hypot(goal_x - r.pose.x, goal_y - r.pose.y), planning,
               host_s > 0 ? r.t / host_s : 0.0);
}

// Host time within the watchdog: `watchdog_s` of it, plus whatever the flight spent waiting for a
// CPU meanwhile (a background campaign's flight starved by other jobs is slow, not unresponsive;
// a hung one sleeps and a looping one runs, and both still run out of it).
class Watchdog {
 public:
  Watchdog(double watchdog_s, const FlightProcess& flight)
      : flight_(flight),
        start_(std::chrono::steady_clock::now()),
        limit_s_(watchdog_s),
        waited_at_start_s_(flight.runqueue_wait_s()) {}
  bool expired() const {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return elapsed >= limit_s_ + (flight_.runqueue_wait_s() - waited_at_start_s_);
  }

 private:
  const FlightProcess& flight_;
  std::chrono::steady_clock::time_point start_;
  double limit_s_, waited_at_start_s_;
};

// Waits (host-time watchdog) for the command and the report of row.cycle; "" when both came, in
// order, else what went wrong.
std::string await_answer(const Run& r, CycleRow& row, link::Reader& commands, link::Reader& reports,
                         FlightProcess& flight) {
  const Watchdog watchdog(r.sc.timing.watchdog_s, flight);
  auto wait = [&](auto& reader, auto& message, const char* what) -> std::string {
    do {  // take before looking at the process: a flight may exit right after it answered
      if (!reader.take(message, 0.2)) continue;
      if (message.cycle == row.cycle) return "";
      return std::string(what) + " for cycle " + std::to_string(message.cycle) + " when cycle " +
             std::to_string(row.cycle) + " was due";
    } while (!watchdog.expired() && flight.alive());
    return "no " + std::string(what) + " for cycle " + std::to_string(row.cycle) +
           (flight.alive() ? " within the watchdog" : ": the flight process exited");
  };
  const std::string command = wait(commands, row.command, "command");
  return command.empty() ? wait(reports, row.report, "report") : command;
}

// One AutoNav segment: cycles until the flight reports the goal reached, or an end condition.
bool autonav(Run& r, const SequenceStep& goal, link::Writer& frames, link::Reader& commands,
             link::Reader& reports, FlightProcess& flight) {
  msg::DriveCommand executing;  // none: the rover stands at the start of a segment
  bool first = true;
  const double leg_start = r.path_length;
  r.overlay.waypoints.push_back({goal.x_m, goal.y_m, goal.tolerance_m});
  for (;;) {
    CycleRow row{};
    row.cycle = static_cast<std::uint32_t>(r.cycles.size() + 1);
    row.step = r.sequence_state.step;
    row.t_capture = r.t;
    row.t_ready = r.t + r.timing.stereo_latency_s;
    row.at_capture = r.pose;
    const Pose2& est = r.estimator->estimate().pose;
    row.estimate = {est.x_m, est.y_m, est.heading_rad};
    msg::SensorFrame f;
    f.cycle = row.cycle;
    f.t_capture_s = row.t_capture;
    f.t_ready_s = row.t_ready;
    f.x_m = row.estimate.x;
    f.y_m = row.estimate.y;
    f.heading_rad = row.estimate.h;
    f.goal = r.sequence_state;
    f.goal.x_m = goal.x_m;
    f.goal.y_m = goal.y_m;
    f.goal.tolerance_m = goal.tolerance_m;
    f.current_curvature = executing.kind == 2 ? executing.curvature : 0.0;
    const SettledState at = settled_here(r);
    const StereoFrame frame = r.camera->capture(r.terrain, at, row.cycle);
    f.points.reserve(frame.points.size());
    for (const auto& p : frame.points) f.points.push_back({p.x, p.y, p.z});
    if (first) {
      // Standing at the start of a segment the rover takes a NavCam panorama, and it knows the
      // ground it stands on (the cameras cannot see under the body): without them every first
      // pose would be unmapped ground under a wheel.
      for (const auto& cam : *r.panorama)
        for (const auto& p : cam.capture(r.terrain, at, row.cycle).points)
          f.points.push_back({p.x, p.y, p.z});
      TruthScanParams under;
      under.range_m = 2.5;
      for (const auto& p : truth_scan(r.terrain, r.pose.x, r.pose.y, r.pose.h, under))
        f.points.push_back({p.x, p.y, p.z});
    }
    frames.write(f);
    if (r.frame_log) {
      const auto bytes = msg::encode(f);
      r.frame_log->write(reinterpret_cast<const char*>(bytes.data()),
                         static_cast<std::streamsize>(bytes.size()));
    }
    const std::string missing = await_answer(r, row, commands, reports, flight);
    if (!missing.empty()) {
      r.outcome = "flight_unresponsive";
      r.detail = missing;
      r.complete = false;
      return false;
    }
    remember_costmap(r, row.report.costmap);
    // The CPU share given to navigation stretches planning time.
    row.cpu_share = r.timing.nav_cpu_share;
    row.t_issue = row.t_ready + (row.command.t_issue_s - row.t_ready) / row.cpu_share;
    row.planning = row.t_issue - row.t_ready;
    row.counted = !first;
    ground::Maneuver m;  // maneuver k, with slip: it may end after t_end
    const bool safe = !maneuver_of(executing, m) || drive(r, m);
    row.budget = r.t - row.t_ready;
    row.stopped = std::max(0.0, row.t_issue - r.t);
    if (row.counted) r.stopped_total += row.stopped;
    r.cycles.push_back(row);
    progress(r, goal.x_m, goal.y_m, row.planning);
    if (!safe) return false;
    first = false;
    wait_until(r, row.t_issue);
    if (row.command.outcome == 2) return true;  // goal reached (from the flight's pose estimate)
    if (row.command.outcome == 1) {
      r.outcome = "no_feasible_path";
      r.detail = "cycle " + std::to_string(row.cycle);
      return false;
    }
    if (r.t > r.sc.time_limit_s) {
      r.outcome = "timeout";
      r.detail = "time limit " + std::to_string(r.sc.time_limit_s) + " s";
      return false;
    }
    if (goal.max_distance_m >= 0 && r.path_length - leg_start > goal.max_distance_m) {
      r.outcome = "distance_limit";
      r.detail = "step " + std::to_string(row.step) + " (line " + std::to_string(goal.line) +
                 ") drove " + std::to_string(r.path_length - leg_start) + " m of its " +
                 std::to_string(goal.max_distance_m) + " m without reaching the goal";
      return false;
    }
    executing = row.command;
  }
}

bool blind(Run& r, const SequenceStep& s) {
  if (!drive(r, s.maneuver)) return false;
  if (r.t > r.sc.time_limit_s) {
    r.outcome = "timeout";
    return false;
  }
  return true;
}

// A keep_out, keep_in or set step: the state the next frames carry and the ground enforces.
void apply(Run& r, const SequenceStep& s, int index) {
  std::vector<cv::Point2f> poly;
  msg::Zone zone;
  for (const auto& [x, y] : s.zone) {
    poly.emplace_back(static_cast<float>(x), static_cast<float>(y));
    zone.push_back({x, y});
  }
  msg::Goal& g = r.sequence_state;
  if (s.kind == SequenceStep::Kind::kKeepOut && zone.empty()) {
    g.keep_out.clear();
    r.keep_out.clear();
  } else if (s.kind == SequenceStep::Kind::kKeepOut) {
    r.overlay.keep_out.push_back(s.zone);
    g.keep_out.push_back(zone);
    r.keep_out.emplace_back(
        "step " + std::to_string(index) + " (line " + std::to_string(s.line) + ")", poly);
  } else if (s.kind == SequenceStep::Kind::kKeepIn) {
    if (!s.zone.empty()) r.overlay.keep_in.push_back(s.zone);
    g.keep_in = zone;
    r.keep_in = poly;
  } else if (s.kind == SequenceStep::Kind::kSet) {
    set_planner(g, s.planner);
    r.timing = s.timing;
  }
}

// Starts the flight, runs the scenario's sequence with it over DDS, and stops it.
void fly(Run& r, const Scenario& sc, const RunOptions& opt) {
  link::Participant participant(opt.domain, opt.partition);
  link::Writer frames(participant, link::Topic::kSensorFrame),
      shutdown(participant, link::Topic::kShutdown);
  link::Reader commands(participant, link::Topic::kDriveCommand),
      reports(participant, link::Topic::kCycleReport);
  FlightProcess flight(opt.flight_command, opt.inherit_fd);
  bool joined = false;
  const Watchdog join(sc.timing.watchdog_s, flight);
  while (!joined && flight.alive() && !join.expired()) joined = frames.wait_for_readers(1, 0.2);
  if (!joined) {
    r.outcome = "flight_unresponsive";
    r.detail = "the flight never joined DDS domain " + std::to_string(opt.domain);
    r.complete = false;
  } else {
    for (std::size_t i = 0; i < sc.sequence.size(); ++i) {
      const SequenceStep& s = sc.sequence[i];
      r.sequence_state.step = static_cast<std::uint32_t>(i + 1);
      bool ok = true;
      if (s.kind == SequenceStep::Kind::kAutonav) {
        r.last_goal = &s;
        ok = autonav(r, s, frames, commands, reports, flight);
        r.straight_reached += std::hypot(r.pose.x - r.leg_from.x, r.pose.y - r.leg_from.y);
        r.leg_from = r.pose;
      } else if (s.kind == SequenceStep::Kind::kDrive)
        ok = blind(r, s);
      else
        apply(r, s, static_cast<int>(i + 1));
      if (!ok) break;
    }
  }
  shutdown.write_shutdown();
  flight.stop(5.0);
}

}  // namespace

int run_scenario(const Scenario& sc, const HeightGrid& terrain, const RunOptions& opt) {
  std::filesystem::create_directories(opt.out_dir);
  Run r(sc, terrain, opt);
  r.pose = {sc.start_x_m, sc.start_y_m, sc.start_heading_deg * kDeg};
  r.timing = sc.timing;
  set_planner(r.sequence_state, sc.planner);
  RoverSettler settler;
  MotionParams mp;
  mp.wheel_speed_max_mps = sc.timing.drive_speed_mps;
  mp.turn_rate_max_dps = sc.timing.turn_rate_deg_s;
  RoverMotion motion(settle_on(settler, terrain), mp, SlipParams{}, sc.seed);
  SafetyReferee referee(terrain);
  PoseEstimator estimator(
      sc.pose_estimate == "perfect" ? PoseEstimateParams::perfect() : PoseEstimateParams{},
      sc.seed ^ 0x9e3779b97f4a7c15ull);
  estimator.reset({r.pose.x, r.pose.y, r.pose.h});
  r.estimator = &estimator;
  const StereoCamera camera(StereoParams{}, sc.seed);
  std::vector<StereoCamera> panorama;
  for (double pan : {60.0, -60.0, 120.0, -120.0, 180.0}) {
    StereoParams sp;
    sp.pan_deg = pan;
    panorama.emplace_back(sp, sc.seed + static_cast<std::uint64_t>(pan + 360));
  }
  r.panorama = &panorama;
  std::ofstream frame_log;
  if (!opt.record_frames.empty()) {
    frame_log.open(opt.record_frames, std::ios::binary);
    r.frame_log = &frame_log;
  }
  r.settler = &settler;
  r.motion = &motion;
  r.referee = &referee;
  r.camera = &camera;
  // A start the referee rejects ends the run there, before the flight is started: the outcome is
  // that violation, not whatever the flight would have made of a pose the rover cannot hold.
  std::string start_violation;
  const bool start_safe =
      motion.reset({r.pose.x, r.pose.y, r.pose.h}, 0.0, [&](const TrajectorySample& s) {
        remember_settled(r, s);
        r.trajectory.push_back({s.t_s, s.pose.x_m, s.pose.y_m, s.pose.heading_rad, 0, 0,
                                s.settled ? s.state.belly_clearance_m : 0.0, 0, s.settled});
        const auto v = referee.check(s);
        if (!v.empty()) start_violation = v.front().why;
        return v.empty();
      });
  const Pose start = r.pose;
  r.leg_from = start;
  double straight = 0.0;
  Pose from = start;
  for (const auto& s : sc.sequence)
    if (s.kind == SequenceStep::Kind::kAutonav) {
      straight += std::hypot(s.x_m - from.x, s.y_m - from.y);
      from = {s.x_m, s.y_m, 0};
    }
  int code = 0;
  if (start_safe) {
    fly(r, sc, opt);
  } else {
    r.outcome = "safety_violation";
    r.detail = "at the start pose: " + start_violation;
  }
  std::vector<std::string> failed;
  if (!sc.expect.outcome.empty() && sc.expect.outcome != r.outcome)
    failed.push_back("outcome " + r.outcome + " != " + sc.expect.outcome);
  r.final_estimate = estimator.estimate();
  r.safety = referee.summary();
  auto j = summary(r, straight, true, {});
  const TimingSeries series = timing_series(r);
  const auto budgets = check_budgets(sc.expect.budgets, series);
  bool refused = false;
  for (const BudgetResult& b : budgets) {
    refused |= b.clock_refused;
    // A run cut short is incomplete (exit 3), not a budget's failure: its cycles are not all in.
    if (!b.met && r.complete) failed.push_back(unmet_text(b));
  }
  j["budgets"] = budgets_json(sc.expect.budgets, series, budgets);
  j["expectations_met"] = failed.empty();
  j["expectations_failed"] = failed;
  write_atomically(opt.out_dir + "/cycles.csv", cycles_csv(r));
  write_atomically(opt.out_dir + "/trajectory.csv", trajectory_csv(r));
  write_run_figures(r, opt.out_dir);
  write_atomically(opt.out_dir + "/summary.json", j.dump(2) + "\n");
  if (!r.complete)
    code = 3;
  else if (refused)
    code = 2;
  else if (!failed.empty())
    code = 1;
  return code;
}

}  // namespace rp::ground
