// `roverpil drive`: an operator's blind drive. Executes a fixed command sequence on the true
// terrain (CVODE motion, KINSOL settling), the safety referee watching, and writes
// trajectory.csv, path.png and safety.json (docs/ground-sim.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "ground/sim/drive.hpp"
#include "ground/terrain/terrain.hpp"
#include "ground/terrain/terrain_io.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

namespace rg = rp::ground;
using rp::tools::UsageError;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTerrainMargin_m = 6.0;  // around the nominal path: rover, slip and the PNG

struct Options {
  std::string terrain, sequence, out;
  std::uint64_t seed = 1;
  rg::Pose2 start;
  double res_m = 0.05;
  bool no_slip = false;
};

// Returns -1 to run, else the exit code (help printed, or a mistake reported).
int parse(int argc, char** argv, Options& o) {
  rp::tools::Cli cli("drive",
                     "An operator's blind drive: executes a fixed command sequence on the true "
                     "terrain (CVODE motion, KINSOL settling) with the safety referee watching. "
                     "The sequence is a YAML list of '- turn: DEG', '- arc: {curvature: 1/M, "
                     "length: M}', '- straight: M' (docs/ground-sim.md). Writes "
                     "DIR/trajectory.csv, DIR/path.png and DIR/safety.json. Exit 0 sequence "
                     "completed safely, 1 safety violation, 2 bad input, 3 infrastructure.");
  auto& app = cli.app();
  app.add_option("--terrain", o.terrain, "terrain SPEC (docs/terrain.md) or a float32 heights TIFF")
      ->required()
      ->type_name("SPEC|FILE");
  app.add_option("--sequence", o.sequence, "the command sequence")->required()->type_name("FILE");
  app.add_option("--out", o.out, "output folder")->required()->type_name("DIR");
  double seed = 1, x = 0, y = 0, heading = 0;
  cli.number("--seed", seed, 0, 9007199254740992.0, "slip and noise seed", true);
  std::string start;
  app.add_option("--start", start, "start pose: x [m], y [m], heading [deg]")
      ->type_name("X,Y,HEADING_DEG");
  cli.number("--res", o.res_m, 0.001, 0.05, "generated terrain resolution [m]");
  app.add_flag("--no-slip", o.no_slip, "drive without slip");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  o.seed = static_cast<std::uint64_t>(seed);
  if (!start.empty()) {
    const auto c = start.rfind(',');
    const auto b = c == std::string::npos ? c : start.rfind(',', c - 1);
    if (b == std::string::npos || !rp::tools::parse_finite(start.substr(0, b), x) ||
        !rp::tools::parse_finite(start.substr(b + 1, c - b - 1), y) ||
        !rp::tools::parse_finite(start.substr(c + 1), heading) || std::fabs(x) > 1e5 ||
        std::fabs(y) > 1e5 || std::fabs(heading) > 360) {
      std::fprintf(stderr,
                   "roverpil drive: --start: '%s' is not X,Y,HEADING_DEG (x and y in [-100000, "
                   "100000] m, heading in [-360, 360] deg)\n",
                   start.c_str());
      return rp::tools::kBadInput;
    }
    o.start = {x, y, heading * kDeg};
  }
  return -1;
}

// A file is loaded as a DEM; anything else is a SPEC generated over the sequence's nominal path.
rg::HeightGrid terrain_for(const Options& o, const std::vector<rg::SequenceCommand>& steps) {
  if (std::filesystem::is_regular_file(o.terrain)) return rg::load_dem(o.terrain);
  const rg::TerrainSpec spec = rg::parse_terrain_spec(o.terrain);
  if (spec.kind == rg::TerrainSpec::Kind::kDem) return rg::make_terrain(spec, {});
  const auto pts = rg::nominal_waypoints(o.start, steps);
  rg::TerrainExtent e{pts[0].x_m, pts[0].x_m, pts[0].y_m, pts[0].y_m, o.res_m};
  for (const rg::Pose2& p : pts) {
    e.x_min_m = std::min(e.x_min_m, p.x_m), e.x_max_m = std::max(e.x_max_m, p.x_m);
    e.y_min_m = std::min(e.y_min_m, p.y_m), e.y_max_m = std::max(e.y_max_m, p.y_m);
  }
  // Snap to the resolution so that a grid's cells do not depend on the start pose's decimals.
  auto lo = [&](double v) { return std::floor((v - kTerrainMargin_m) / o.res_m) * o.res_m; };
  auto hi = [&](double v) { return std::ceil((v + kTerrainMargin_m) / o.res_m) * o.res_m; };
  e = {lo(e.x_min_m), hi(e.x_max_m), lo(e.y_min_m), hi(e.y_max_m), o.res_m};
  return rg::make_terrain(spec, e);
}

int run(const Options& o) {
  const auto steps = rg::load_sequence(o.sequence);
  const rg::HeightGrid terrain = terrain_for(o, steps);
  rg::remove_drive_outputs(o.out);  // from here on, only this run's complete files count
  rg::DriveConfig config;
  config.start = o.start;
  config.seed = o.seed;
  if (o.no_slip) config.slip = rg::SlipParams::none();
  const auto t0 = std::chrono::steady_clock::now();
  const rg::DriveResult r = rg::run_drive(terrain, steps, config);
  const double host_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    rg::write_drive_outputs(o.out, terrain, steps, config, r, {o.terrain, o.sequence, o.seed});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil drive: writing %s: %s\n", o.out.c_str(), e.what());
    return rp::tools::kInfrastructure;
  }
  const rg::TrajectorySample& end = r.rows.back().sample;
  // Host time varies run to run: stderr only, so the files stay byte-identical.
  std::fprintf(stderr,
               "roverpil drive: %s: %d/%d commands, %.1f s simulated, %.2f m, min clearance "
               "%.3f m, max tilt %.1f deg, %zu violation(s); %.2f s host\n",
               r.outcome.c_str(), r.commands_executed, r.commands, end.t_s, end.distance_m,
               r.safety.min_clearance_m, r.safety.max_tilt_deg, r.safety.violations.size(), host_s);
  for (const rg::Violation& v : r.safety.violations)
    std::fprintf(stderr, "roverpil drive: t=%.1f s at (%.3f, %.3f) m, command %d: %s\n", v.t_s,
                 v.x_m, v.y_m, v.maneuver + 1, v.why.c_str());
  std::printf("%s\n", o.out.c_str());
  return r.outcome == "sequence_complete" ? rp::tools::kOk : rp::tools::kExpectationFailed;
}

}  // namespace

static int cmd_drive(int argc, char** argv) {
  Options o;
  if (const int rc = parse(argc, argv, o); rc >= 0) return rc;
  try {
    return run(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil drive: %s\n", e.what.c_str());
  } catch (const rg::SequenceError& e) {
    std::fprintf(stderr, "roverpil drive: %s\n", e.what());
  } catch (const rg::TerrainSpecError& e) {
    std::fprintf(stderr, "roverpil drive: %s\n", e.what());
  } catch (const rg::TerrainIoError& e) {
    std::fprintf(stderr, "roverpil drive: %s\n", e.what());
  } catch (const rg::MotionError& e) {  // a SUNDIALS failure: not the user's input
    std::fprintf(stderr, "roverpil drive: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
  return rp::tools::kBadInput;
}

RP_REGISTER_COMMAND("drive", "execute an operator command sequence blind; trajectory + safety",
                    cmd_drive);
