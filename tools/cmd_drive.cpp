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
#include "tools/args.hpp"
#include "tools/command.hpp"

namespace {

namespace rg = rp::ground;
using rp::tools::Args;
using rp::tools::UsageError;

const char* kUsage =
    "usage: roverpil drive --terrain SPEC|FILE --sequence FILE.yaml --out DIR [--seed N]\n"
    "                      [--start X,Y,HEADING_DEG] [--res M] [--no-slip]\n"
    "  SPEC as in docs/terrain.md (a FILE is a float32 heights TIFF with its sidecar);\n"
    "  the sequence is a YAML list of '- turn: DEG', '- arc: {curvature: 1/M, length: M}',\n"
    "  '- straight: M' (docs/ground-sim.md). Writes DIR/trajectory.csv, DIR/path.png and\n"
    "  DIR/safety.json. Exit 0: sequence completed safely; 1: safety violation; 2: bad input;\n"
    "  3: infrastructure failure.\n";

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTerrainMargin_m = 6.0;  // around the nominal path: rover, slip and the PNG

struct Options {
  std::string terrain, sequence, out;
  std::uint64_t seed = 1;
  rg::Pose2 start;
  double res_m = 0.05;
  bool no_slip = false;
};

std::uint64_t parse_seed(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19)
    throw UsageError{"--seed: '" + text + "' is not a whole number >= 0"};
  return std::stoull(text);
}

Options parse(int argc, char** argv) {
  Args a(argc, argv, {"terrain", "sequence", "out", "seed", "start", "res"}, {"no-slip"});
  if (!a.positional().empty()) throw UsageError{"unexpected argument '" + a.positional()[0] + "'"};
  for (const char* k : {"terrain", "sequence", "out"})
    if (!a.has(k)) throw UsageError{std::string("--") + k + " is required"};
  Options o;
  o.terrain = a.get("terrain", ""), o.sequence = a.get("sequence", ""), o.out = a.get("out", "");
  if (a.has("seed")) o.seed = parse_seed(a.get("seed", ""));
  if (a.has("start")) {
    const std::string s = a.get("start", "");
    const auto c = s.rfind(',');
    if (c == std::string::npos) throw UsageError{"--start: expected X,Y,HEADING_DEG"};
    Args::parse_pair("--start", s.substr(0, c), &o.start.x_m, &o.start.y_m);
    o.start.heading_rad = Args::parse_number("--start", s.substr(c + 1)) * kDeg;
    if (!std::isfinite(o.start.x_m + o.start.y_m + o.start.heading_rad))
      throw UsageError{"--start: values must be finite"};
  }
  o.no_slip = a.flag("no-slip");
  o.res_m = a.number("res", o.res_m);
  if (!(o.res_m > 0 && o.res_m <= 0.05)) throw UsageError{"--res: must be in (0, 0.05] m"};
  return o;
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
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::fputs(kUsage, stdout);
    return rp::tools::kOk;
  }
  try {
    return run(parse(argc, argv));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil drive: %s\n%s", e.what.c_str(), kUsage);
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
