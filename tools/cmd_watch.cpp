// roverpil watch --domain N: the live DDS samples of a run as JSON lines on stdout — sensor frame
// summaries (not the points), drive commands, cycle reports (not the costmap cells), shutdowns.
// It joins every run partition of the domain ("roverpil*") and only reads: the run's lockstep
// never waits for it. docs/link.md shows how to use it beside Cyclone's own tools.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "interfaces/dds/link.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

nlohmann::ordered_json frame_json(const rp::msg::SensorFrame& f) {
  return {{"topic", "rp/sensor_frame"},
          {"cycle", f.cycle},
          {"t_capture_s", f.t_capture_s},
          {"t_ready_s", f.t_ready_s},
          {"x_m", f.x_m},
          {"y_m", f.y_m},
          {"heading_rad", f.heading_rad},
          {"goal",
           {{"step", f.goal.step},
            {"x_m", f.goal.x_m},
            {"y_m", f.goal.y_m},
            {"tolerance_m", f.goal.tolerance_m}}},
          {"keep_out_zones", f.goal.keep_out.size()},
          {"points", f.points.size()}};
}

nlohmann::ordered_json command_json(const rp::msg::DriveCommand& c) {
  static const char* kOutcomes[] = {"path_found", "no_feasible_path", "goal_reached"};
  static const char* kKinds[] = {"none", "turn", "arc"};
  return {{"topic", "rp/drive_command"},
          {"cycle", c.cycle},
          {"outcome", c.outcome < 3 ? kOutcomes[c.outcome] : "?"},
          {"maneuver", c.kind < 3 ? kKinds[c.kind] : "?"},
          {"turn_rad", c.turn_rad},
          {"curvature_1pm", c.curvature},
          {"length_m", c.length_m},
          {"t_issue_s", c.t_issue_s}};
}

nlohmann::ordered_json report_json(const rp::msg::CycleReport& r) {
  return {{"topic", "rp/cycle_report"},
          {"cycle", r.cycle},
          {"t_start_s", r.t_start_s},
          {"t_issue_s", r.t_issue_s},
          {"phase_s",
           {{"map", r.phase_s[0]},
            {"terrain_analysis", r.phase_s[1]},
            {"ranking", r.phase_s[2]},
            {"ace", r.phase_s[3]},
            {"heuristic", r.phase_s[4]}}},
          {"ace_evaluations", r.ace_evaluations},
          {"paths_ranked", r.paths_ranked},
          {"paths_evaluated", r.paths_evaluated},
          {"paths_feasible", r.paths_feasible},
          {"costmap_cells", r.costmap.cells.size()}};
}

void emit(const nlohmann::ordered_json& j) {
  std::printf("%s\n", j.dump().c_str());
  std::fflush(stdout);  // a pipe reader sees each sample as it comes
}

}  // namespace

static int cmd_watch(int argc, char** argv) {
  double domain = 0, seconds = 0, count = 0;
  rp::tools::Cli cli("watch",
                     "Prints the live DDS samples of the runs on a domain as JSON lines: frame "
                     "summaries, commands, cycle reports, shutdowns (docs/link.md). A run's "
                     "domain is in its flight's command line, or give the run --domain N.");
  cli.number("--domain", domain, 1, 100, "DDS domain id", true)->required();
  cli.number("--seconds", seconds, 0, 1e6,
             "stop after this many seconds; 0 = until Ctrl-C or a "
             "shutdown");
  cli.number("--count", count, 0, 1e9, "stop after this many samples; 0 = no limit", true);
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    rp::link::Participant p(static_cast<std::uint32_t>(domain), rp::link::kWatchPartition);
    rp::link::Reader frames(p, rp::link::Topic::kSensorFrame),
        commands(p, rp::link::Topic::kDriveCommand), reports(p, rp::link::Topic::kCycleReport),
        shutdown(p, rp::link::Topic::kShutdown);
    const auto start = std::chrono::steady_clock::now();
    long long seen = 0;
    auto done = [&] {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return g_stop || (seconds > 0 && s >= seconds) || (count > 0 && seen >= count);
    };
    while (!done()) {
      rp::msg::SensorFrame f;
      rp::msg::DriveCommand c;
      rp::msg::CycleReport r;
      bool any = false;
      auto show = [&](const nlohmann::ordered_json& j) {
        emit(j);
        any = true;
        ++seen;
      };
      if (frames.take(f, 0.0)) show(frame_json(f));
      if (!done() && commands.take(c, 0.0)) show(command_json(c));
      if (!done() && reports.take(r, 0.0)) show(report_json(r));
      if (!done() && shutdown.take_shutdown(0.0)) {
        emit({{"topic", "rp/shutdown"}});
        break;  // the run is over
      }
      if (!any && frames.take(f, 0.05)) {  // idle: wait briefly instead of spinning
        emit(frame_json(f));
        ++seen;
      }
    }
    return rp::tools::kOk;
  } catch (const rp::link::LinkError& e) {
    std::fprintf(stderr, "roverpil watch: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
}

RP_REGISTER_COMMAND("watch", "print a run's live DDS samples as JSON lines", cmd_watch);
