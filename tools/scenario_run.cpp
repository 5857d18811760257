// See scenario_run.hpp.
#include "tools/scenario_run.hpp"

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "emulator/timing/profile.hpp"
#include "flight/app/cycle_record.hpp"
#include "ground/ops/run.hpp"
#include "ground/ops/scenario.hpp"
#include "ground/ops/strict_yaml.hpp"
#include "ground/terrain/terrain.hpp"
#include "ground/terrain/terrain_io.hpp"
#include "interfaces/dds/link.hpp"
#include "tools/command.hpp"
#include "tools/domain_lease.hpp"
#include "tools/out_lock.hpp"

namespace rp::tools {

namespace {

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
  p.learned.enabled = sc.planner.heuristic == "learned";
  p.search.min_evaluations = sc.planner.min_evaluations;
  p.search.first_feasible = sc.planner.first_feasible;
  p.ranking.drive_speed_mps = sc.timing.drive_speed_mps;
  p.ranking.turn_rate_deg_s = sc.timing.turn_rate_deg_s;
  rp::flight::ParamError err;
  if (!rp::flight::validate(p, err))
    throw rp::tools::UsageError{sc.path + ": planner: " + err.message};
  const std::string path = dir + "/flight_params.rpcy";
  const auto bytes = rp::flight::encode_record(rec);
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path);
  return path;
}

// The emulator's counts join summary.json (deterministic: instructions, cycles, emulated
// seconds); its host-time figures (MIPS, real-time factor) go to performance.json, so that
// summary.json stays byte-identical between runs.
void merge_emulator_stats(const std::string& dir) {
  std::ifstream sf(dir + "/emulator_stats.json"), jf(dir + "/summary.json");
  const auto stats = nlohmann::json::parse(sf, nullptr, false);
  auto summary = nlohmann::ordered_json::parse(jf, nullptr, false);
  if (stats.is_discarded() || summary.is_discarded()) return;
  // busy_emulated_seconds: time the emulated CPU spent executing (the waits for frames excluded).
  summary["emulator"] = {{"instructions", stats.value("instructions", std::uint64_t{0})},
                         {"cycles", stats.value("cycles", std::uint64_t{0})},
                         {"busy_emulated_seconds", stats.value("emulated_seconds", 0.0)},
                         {"profile", stats.value("profile", "")},
                         {"clock_hz", stats.value("clock_hz", 0.0)},
                         {"host_figures", "performance.json"}};
  std::ofstream(dir + "/summary.json.partial") << summary.dump(2) << "\n";
  std::filesystem::rename(dir + "/summary.json.partial", dir + "/summary.json");
  const nlohmann::ordered_json perf = {{"emulator_mips", stats.value("mips", 0.0)},
                                       {"emulator_mips_cpu", stats.value("mips_cpu", 0.0)},
                                       {"realtime_factor", stats.value("realtime_factor", 0.0)},
                                       {"host_seconds", stats.value("host_seconds", 0.0)}};
  std::ofstream(dir + "/performance.json") << perf.dump(2) << "\n";
}

// Whether any segment ranks with the learned heuristic: then the flight boots with the model.
bool uses_learned(const rp::ground::Scenario& sc) {
  if (sc.planner.heuristic == "learned") return true;
  for (const auto& step : sc.sequence)
    if (step.kind == rp::ground::SequenceStep::Kind::kSet && step.planner.heuristic == "learned")
      return true;
  return false;
}

}  // namespace

std::string shipped_model() {
  return ROVERPIL_MODEL_FILE;
}

int run_scenario_file(const std::string& path, const ScenarioRunOptions& o, const char* cmd,
                      std::string* out_dir) {
  try {
    rp::ground::Scenario sc = rp::ground::load_scenario(path);
    if (!o.flight.empty()) sc.flight = o.flight;
    if (sc.flight != "native" && sc.flight != "emulated")
      throw UsageError{"--flight: native or emulated"};
    if (o.seed >= 0) sc.seed = static_cast<std::uint64_t>(o.seed);
    if (o.clock_hz > 0 && sc.flight != "emulated")
      throw UsageError{"--clock-hz: only the emulated flight has a core clock"};
    if (o.nav_cpu_share > 0) {
      sc.timing.nav_cpu_share = o.nav_cpu_share;
      for (auto& step : sc.sequence) step.timing.nav_cpu_share = o.nav_cpu_share;
    }
    // A budget the flight's clock cannot measure is refused before the run, not after it.
    for (const auto& b : sc.expect.budgets.budgets)
      if (const std::string why =
              rp::ground::clock_refusal(b, sc.expect.budgets, sc.flight == "emulated");
          !why.empty())
        throw UsageError{sc.path + ":" + std::to_string(b.line) + ": key '" + b.key() +
                         "': " + why};
    // Everything the user gave is checked before anything starts: the timing profile, the
    // terrain (a DEM's problems are the scenario's, at its terrain line), the output folder.
    const std::string terrain_at =
        sc.path + ":" + std::to_string(sc.terrain_line) + ": key 'terrain': ";
    if (sc.flight == "emulated") {
      try {
        (void)rp::emu::timing::load_profile(sc.emulator_profile);
      } catch (const std::exception& e) {
        throw UsageError{sc.path + ":" + std::to_string(sc.emulator_profile_line) +
                         ": key 'emulator_profile': " + e.what()};
      }
    }
    rp::ground::HeightGrid terrain;
    try {
      terrain = rp::ground::make_terrain(sc.terrain, rp::ground::TerrainExtent{});
    } catch (const rp::ground::TerrainSpecError& e) {
      throw UsageError{terrain_at + e.what()};
    } catch (const rp::ground::TerrainIoError& e) {
      throw UsageError{terrain_at + e.what()};
    }
    rp::ground::RunOptions opt;
    opt.out_dir =
        o.out_dir.empty() ? "out/" + (sc.name.empty() ? std::string("run") : sc.name) : o.out_dir;
    const OutputLock out_lock(opt.out_dir);  // one run per folder
    const DomainLease domain(o.domain);      // held until the flight, too, has exited
    opt.domain = static_cast<std::uint32_t>(domain.id());
    opt.inherit_fd = domain.fd();
    opt.partition = rp::link::run_partition();
    opt.progress = !o.quiet;
    opt.record_frames = o.record_frames;
    if (out_dir) *out_dir = opt.out_dir;
    // Results of an earlier run in the same folder must not pass for this run's.
    for (const char* f : {"summary.json", "cycles.csv", "trajectory.csv", "path.png",
                          "planning_time.png", "performance.json", "emulator_stats.json"})
      std::filesystem::remove(opt.out_dir + "/" + f);
    const std::string params = write_flight_params(sc, opt.out_dir);
    const std::string exe = self_executable();
    const std::string model = uses_learned(sc) ? shipped_model() : "";
    if (!model.empty() && access(model.c_str(), R_OK) != 0)
      throw UsageError{"the learned heuristic's model " + model + " cannot be read"};
    if (sc.flight == "emulated") {
      // flight-nav, the PowerPC build, under the RAD750 emulator with the PIL bridge on fds 3/4.
      const std::string nav = build_dir() + "/ppc/flight/app/flight-nav";
      if (access(nav.c_str(), X_OK) != 0)
        throw std::runtime_error("the PowerPC flight " + nav + " is not built");
      // The guest sees fixed paths (its own, its parameter file) whatever --out and the build
      // folder are: host paths in its argv would move its stack and change its timing
      // (docs/emulator.md, "What the guest sees"). roverpil-emu starts in a few ms.
      const std::string emu = build_dir() + "/tools/roverpil-emu";
      opt.flight_command = {access(emu.c_str(), X_OK) == 0 ? emu : exe,
                            "emu",
                            "--profile",
                            sc.emulator_profile,
                            "--pil-domain",
                            std::to_string(opt.domain),
                            "--pil-partition",
                            opt.partition,
                            "--pil-watchdog",
                            rp::ground::plain(sc.timing.watchdog_s),
                            "--stats",
                            opt.out_dir + "/emulator_stats.json",
                            "--guest-path",
                            "/flight/flight-nav",
                            "--file",
                            "/flight/flight_params.rpcy=" + params,
                            nav,
                            "/flight/flight_params.rpcy"};
      if (o.clock_hz > 0)  // before PROGRAM: what follows it is the guest's
        opt.flight_command.insert(opt.flight_command.begin() + 2,
                                  {"--clock-hz", rp::ground::plain(o.clock_hz)});
      if (!model.empty()) {
        // Inserted before the guest program; its argv then names the guest's fixed path.
        const auto at = opt.flight_command.end() - 2;
        opt.flight_command.insert(at, {"--file", "/flight/model.rplh=" + model});
        opt.flight_command.push_back("/flight/model.rplh");
      }
    } else {
      // roverpil-flight, the `flight` command alone, starts without the CLI's libraries.
      const std::string lean = build_dir() + "/tools/roverpil-flight";
      opt.flight_command = {access(lean.c_str(), X_OK) == 0 ? lean : exe,
                            "flight",
                            "--domain",
                            std::to_string(opt.domain),
                            "--partition",
                            opt.partition,
                            "--params",
                            params,
                            "--ace-seconds",
                            rp::ground::plain(sc.timing.ace_seconds),
                            "--overhead-seconds",
                            rp::ground::plain(sc.timing.overhead_seconds)};
      if (!model.empty()) opt.flight_command.insert(opt.flight_command.end(), {"--model", model});
    }
    const int rc = rp::ground::run_scenario(sc, terrain, opt);
    if (sc.flight == "emulated") merge_emulator_stats(opt.out_dir);
    return rc;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil %s: %s\n", cmd, e.what.c_str());
    return kBadInput;
  } catch (const rp::ground::ScenarioError& e) {
    std::fprintf(stderr, "roverpil %s: %s\n", cmd, e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil %s: %s\n", cmd, e.what());
    return kInfrastructure;
  }
}

}  // namespace rp::tools
