// roverpil run SCENARIO.yaml [--flight native|emulated] [--seed N] [--out DIR] [--domain N]
// Starts the ground (this process) and the flight (a second process) over DDS and runs the
// scenario in lockstep (ground/ops/run.hpp). Exit codes: 0 met expectations, 1 did not,
// 2 bad input, 3 infrastructure (e.g. the flight stopped answering).
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "flight/app/cycle_record.hpp"
#include "ground/ops/run.hpp"
#include "ground/ops/scenario.hpp"
#include "ground/terrain/terrain.hpp"
#include "interfaces/dds/link.hpp"
#include "tools/args.hpp"
#include "tools/command.hpp"

namespace {

std::string self_exe() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable (/proc/self/exe)");
  buf[n] = '\0';
  return buf;
}

// The flight's parameters from the scenario's planner section, as a cycle record (its input
// section unused): the same file feeds the native flight and flight-nav under the emulator.
std::string write_flight_params(const rp::ground::Scenario& sc, const std::string& dir) {
  rp::flight::CycleRecord rec;
  auto& p = rec.params;
  if (sc.planner.tree == "broad") p.tree = rp::flight::PathTreeParams::broad();
  if (sc.planner.tree == "deep") {
    p.tree = rp::flight::PathTreeParams::deep();
    p.map.size_cells = 240;
  }
  p.gradient.enabled = sc.planner.heuristic == "gradient";
  p.search.min_evaluations = sc.planner.min_evaluations;
  p.search.first_feasible = sc.planner.first_feasible;
  p.ranking.drive_speed_mps = sc.timing.drive_speed_mps;
  p.ranking.turn_rate_deg_s = sc.timing.turn_rate_deg_s;
  rp::flight::ParamError err;
  if (!rp::flight::validate(p, err)) throw rp::tools::UsageError{sc.path + ": planner: " + err.message};
  const std::string path = dir + "/flight_params.rpcy";
  const auto bytes = rp::flight::encode_record(rec);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return path;
}

int cmd_run(int argc, char** argv) {
  try {
    rp::tools::Args a(argc, argv, {"flight", "seed", "out", "domain"}, {"quiet"});
    if (a.positional().size() != 1) throw rp::tools::UsageError{"expected one SCENARIO.yaml"};
    rp::ground::Scenario sc = rp::ground::load_scenario(a.positional()[0]);
    if (a.has("flight")) sc.flight = a.get("flight", "native");
    if (sc.flight != "native" && sc.flight != "emulated") throw rp::tools::UsageError{"--flight: native or emulated"};
    if (a.has("seed")) sc.seed = static_cast<std::uint64_t>(a.number("seed", 1));
    rp::ground::HeightGrid terrain;
    try {
      terrain = rp::ground::make_terrain(sc.terrain, rp::ground::TerrainExtent{});
    } catch (const rp::ground::TerrainSpecError& e) {
      throw rp::tools::UsageError{sc.path + ": terrain: " + e.what()};
    }
    rp::ground::RunOptions opt;
    opt.out_dir = a.get("out", "out/" + (sc.name.empty() ? std::string("run") : sc.name));
    opt.domain = static_cast<std::uint32_t>(a.has("domain") ? a.number("domain", 0) : 1 + getpid() % 200);
    opt.progress = !a.flag("quiet");
    std::filesystem::create_directories(opt.out_dir);
    const std::string params = write_flight_params(sc, opt.out_dir);
    if (sc.flight == "emulated") {
      std::fprintf(stderr,
                   "roverpil run: emulated flight needs the emulator's PIL bridge (emulator/pil), "
                   "which is not built yet; run with --flight native\n");
      return rp::tools::kInfrastructure;
    }
    opt.flight_command = {self_exe(), "flight", "--domain", std::to_string(opt.domain), "--params", params,
                          "--ace-seconds", std::to_string(sc.timing.ace_seconds), "--overhead-seconds",
                          std::to_string(sc.timing.overhead_seconds)};
    const int rc = rp::ground::run_scenario(sc, terrain, opt);
    std::printf("%s: wrote %s/{summary.json,cycles.csv,trajectory.csv}\n", sc.path.c_str(), opt.out_dir.c_str());
    return rc;
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil run: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil run: %s\n", e.what());
    return rp::tools::kBadInput;
  } catch (const rp::link::LinkError& e) {
    std::fprintf(stderr, "roverpil run: %s\n", e.what());
    return rp::tools::kInfrastructure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil run: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
}

} // namespace

RP_REGISTER_COMMAND("run", "run a scenario: ground and flight as two processes over DDS", cmd_run);
