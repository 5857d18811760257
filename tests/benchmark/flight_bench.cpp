// Flight planner benchmarks (Google Benchmark). Results are recorded in docs/performance.md;
// `roverpil bench flight` runs this. Nothing here is asserted: timings on a shared host are noisy.
#include <benchmark/benchmark.h>

#include <vector>

#include "flight/planner/planner.hpp"
#include "ground/sensors/truth_scan.hpp"
#include "ground/terrain/terrain.hpp"

namespace {

using namespace rp::flight;

// A complex random terrain (CFA 15%, 12 deg slope) seen from the origin by an ideal sensor.
struct Scene {
  std::vector<Point3f> points;
  Scene() {
    const auto terrain =
        rp::ground::make_terrain("random:cfa=0.15,slope=12,seed=5", rp::ground::TerrainExtent{});
    for (const auto& p : rp::ground::truth_scan(terrain, 0, 0, 0))
      points.push_back({p.x, p.y, p.z});
  }
  CycleInput input() const {
    CycleInput in;
    in.points = points.data();
    in.point_count = static_cast<int>(points.size());
    in.goal = {20.0, 0.0, 1.0};
    return in;
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_HeightmapFold100k(benchmark::State& state) {
  Heightmap map(MapParams{});
  map.recentre(0, 0);
  // Exactly 100k points: the scene's cloud, repeated as needed (a stereo frame's order of size).
  std::vector<Point3f> pts;
  while (pts.size() < 100000) pts.push_back(scene().points[pts.size() % scene().points.size()]);
  const int n = static_cast<int>(pts.size());
  for (auto _ : state) benchmark::DoNotOptimize(map.fold(pts.data(), n, Pose2{}));
  state.counters["points"] = n;
}
BENCHMARK(BM_HeightmapFold100k)->Unit(benchmark::kMillisecond);

void BM_TerrainAnalysis(benchmark::State& state) {
  PlannerParams p;
  p.gradient.enabled = state.range(0) != 0;
  Heightmap map(p.map);
  map.recentre(0, 0);
  map.fold(scene().points.data(), static_cast<int>(scene().points.size()), Pose2{});
  GradientLayer gradient(p.gradient, p.rover, p.map);
  Costmap costmap(p.terrain);
  costmap.recentre(0, 0);
  const KeepOutZones none;
  for (auto _ : state) {
    if (p.gradient.enabled) gradient.compute_gsq(map);
    benchmark::DoNotOptimize(
        costmap.update(map, p.gradient.enabled ? &gradient : nullptr, nullptr, none));
  }
}
BENCHMARK(BM_TerrainAnalysis)->Arg(0)->Arg(1)->ArgName("gradient")->Unit(benchmark::kMillisecond);

void BM_Ranking1694(benchmark::State& state) {
  PlannerParams p;
  Planner planner(p);
  NullClock clock;
  planner.plan(scene().input(), clock);  // fills the map and costmap
  CostToGo ctg(p.terrain.size_cells);
  PathTree tree(p.tree, p.ace.step_m, p.ace.turn_step_deg, p.ranking.sample_m);
  Ranking ranking(p.ranking, tree);
  for (auto _ : state) {
    ctg.compute(planner.costmap(), scene().input().goal, p.ranking.base_s_per_m());
    benchmark::DoNotOptimize(
        ranking.rank(planner.costmap(), ctg, nullptr, Pose2{}, 0.0, scene().input().goal));
  }
  state.counters["paths"] = ranking.count();
}
BENCHMARK(BM_Ranking1694)->Unit(benchmark::kMillisecond);

// range(0) = 0: headings within 0.2 rad of the x axis (the figure recorded since the first
// version); 1: headings spread around the circle, as the path tree's arcs and turns have them
// (a wheel box or the pan seen at a slant covers more map cells).
void BM_AcePose(benchmark::State& state) {
  PlannerParams p;
  Heightmap map(p.map);
  map.recentre(0, 0);
  map.fold(scene().points.data(), static_cast<int>(scene().points.size()), Pose2{});
  const Ace ace(p.ace, p.rover);
  Costmap costmap(p.terrain);
  costmap.recentre(0, 0);
  costmap.update(map, nullptr, nullptr, KeepOutZones{});
  // Cycle through poses along a few arcs ahead so the result is not one cached case.
  std::vector<Pose2> poses;
  for (int k = 0; k < 64; ++k)
    poses.push_back({0.25 * (k % 24), 0.1 * (k / 24) - 0.1,
                     state.range(0) ? 0.7 * k : 0.05 * (k % 5)});
  std::size_t i = 0;
  std::vector<TerrainPlane> planes;
  for (const Pose2& q : poses) planes.push_back(costmap.plane_at(q.x, q.y));
  for (auto _ : state) {
    const std::size_t k = i++ % poses.size();
    benchmark::DoNotOptimize(ace.evaluate(map, planes[k], poses[k]));
  }
}
BENCHMARK(BM_AcePose)->Arg(0)->Arg(1)->ArgName("all_headings")->Unit(benchmark::kMicrosecond);

void BM_FullCycle(benchmark::State& state) {
  PlannerParams p;
  p.gradient.enabled = state.range(0) != 0;
  Planner planner(p);
  NullClock clock;
  int evals = 0;
  for (auto _ : state) {
    const CycleResult r = planner.plan(scene().input(), clock);
    evals = r.stats.ace_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["ace_evaluations"] = evals;
}
BENCHMARK(BM_FullCycle)->Arg(0)->Arg(1)->ArgName("gradient")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
