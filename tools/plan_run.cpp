#include "tools/plan_run.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>

#include "flight/app/cycle_record.hpp"
#include "flight/app/cycle_report.hpp"
#include "flight/app/flight_loop.hpp"
#include "flight/math/fmath.hpp"
#include "ground/sensors/truth_scan.hpp"
#include "ground/terrain/terrain.hpp"
#include "ground/terrain/terrain_io.hpp"
#include "tools/command.hpp"
#include "tools/figures.hpp"

namespace rp::tools {

namespace {

class HostClock final : public flight::Clock {
 public:
  double now_s() override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

flight::PlannerParams params_from(const PlanOptions& o) {
  flight::PlannerParams p;
  if (o.tree == "broad")
    p.tree = flight::PathTreeParams::broad();
  else if (o.tree == "deep") {
    p.tree = flight::PathTreeParams::deep();
    p.map.size_cells = 240;  // 9 m horizon + wheel boxes: a 24 m heightmap (FACTS §1 [A])
  } else if (o.tree != "baseline")
    throw UsageError{"--tree: '" + o.tree + "' is not baseline, broad or deep"};
  if (o.heuristic == "gradient")
    p.gradient.enabled = true;
  else if (o.heuristic == "learned")
    p.learned.enabled = true;
  else if (o.heuristic != "none")
    throw UsageError{"--heuristic: '" + o.heuristic + "' is not none, gradient or learned"};
  if (o.min_evals >= 0) p.search.min_evaluations = o.min_evals;
  p.search.first_feasible = o.first_feasible;
  return p;
}

bool write_record(const std::string& path, const flight::CycleRecord& rec, const char* cmd) {
  const auto bytes = flight::encode_record(rec);
  const std::string tmp = path + ".partial";
  std::ofstream f(tmp, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    std::fprintf(stderr, "roverpil %s: cannot write record '%s'\n", cmd, path.c_str());
    return false;
  }
  return true;
}

void print_summary(const flight::CycleResult& r) {
  const auto& s = r.stats;
  std::printf("outcome: %s\n", flight::to_string(r.outcome));
  if (r.outcome == flight::CycleOutcome::kPathFound) {
    const auto& m = r.maneuver;
    if (m.kind == flight::Maneuver::Kind::kTurn)
      std::printf("selected: turn in place %.1f deg (path rank %d)\n", fm::rad2deg(m.turn_rad),
                  r.selected_rank);
    else
      std::printf("selected: arc %.3f m at curvature %.4f 1/m (path rank %d)\n", m.length_m,
                  m.curvature, r.selected_rank);
  }
  std::printf("paths ranked: %d (%d cross lethal costmap cells)\n", s.ranking.paths_ranked,
              s.ranking.paths_lethal);
  std::printf("ACE: %d poses over %d paths, %d feasible\n", s.ace_evaluations, s.paths_evaluated,
              s.paths_feasible);
  std::printf("host time [ms]:");
  for (int p = 0; p < flight::kPhaseCount; ++p)
    std::printf(" %s %.2f", flight::phase_name(p), 1e3 * s.phase_s[p]);
  std::printf("\n");
}

}  // namespace

int run_plan(const PlanOptions& o, const char* cmd) {
  flight::CycleRecord rec;
  rec.params = params_from(o);
  flight::ParamError perr;
  if (!flight::validate(rec.params, perr)) throw UsageError{perr.message};

  ground::HeightGrid terrain;
  try {
    terrain = ground::make_terrain(o.terrain, ground::TerrainExtent{});
  } catch (const ground::TerrainSpecError& e) {
    throw UsageError{e.what()};
  } catch (const ground::TerrainIoError& e) {  // a DEM that is missing, corrupt, NaN, too big
    throw UsageError{"--terrain: " + std::string(e.what())};
  }
  rec.pose = {0.0, 0.0, fm::deg2rad(o.heading_deg)};
  rec.goal = {o.goal_x, o.goal_y, 1.0};
  ground::TruthScanParams scan;
  scan.range_m =
      0.5 * rec.params.map.size_cells * rec.params.map.cell_m - 0.1;  // fill the heightmap
  const auto cloud = ground::truth_scan(terrain, rec.pose.x, rec.pose.y, rec.pose.heading, scan);
  rec.points.reserve(cloud.size());
  for (const auto& p : cloud) rec.points.push_back({p.x, p.y, p.z});

  if (!o.record_path.empty() && !write_record(o.record_path, rec, cmd)) return kInfrastructure;

  flight::Planner planner(rec.params);
  std::string model_error;
  const std::string model = o.model.empty() && o.heuristic == "learned" ? shipped_model() : o.model;
  if (!flight::load_model_file(planner, model, model_error)) throw UsageError{model_error};
  const flight::CycleInput in = flight::make_input(rec);
  HostClock clock;
  const flight::CycleResult result = planner.plan(in, clock);

  if (o.json) {
    flight::ReportOptions opt;
    opt.clock = "host";
    flight::write_cycle_json(stdout, planner, in, result, opt);
  } else {
    print_summary(result);
  }
  if (!o.figures_dir.empty()) {
    const std::string err =
        write_plan_figures(o.figures_dir, planner, rec.pose, in.goal, result, 12);
    if (!err.empty()) {
      std::fprintf(stderr, "roverpil %s: %s\n", cmd, err.c_str());
      return kInfrastructure;
    }
  }
  return kOk;
}

}  // namespace rp::tools
