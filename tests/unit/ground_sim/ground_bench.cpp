// Ground simulator benchmarks (Google Benchmark), built with the tests and run by hand:
//   build/<dir>/tests/unit/ground_sim/ground_bench
// Results are recorded in docs/performance.md ("Ground"). Nothing is asserted: timings on a shared
// host are noisy, and ctest never runs this.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "ground/dynamics/motion.hpp"
#include "ground/sensors/stereo.hpp"
#include "ground/sim/referee.hpp"
#include "ground/terrain/terrain.hpp"

namespace {

namespace rg = rp::ground;

// 100 m x 30 m at 0.05 m: benign (CFA 7 %, 5 deg) and complex (CFA 15 %, 12 deg) terrains.
const char* kSpecs[] = {"random:cfa=0.07,slope=5,seed=2", "random:cfa=0.15,slope=12,seed=5"};

const rg::HeightGrid& terrain(int which) {
  static const rg::HeightGrid g[2] = {rg::make_terrain(kSpecs[0], {-5, 95, -15, 15, 0.05}),
                                      rg::make_terrain(kSpecs[1], {-5, 95, -15, 15, 0.05})};
  return g[which];
}

// Settling one pose: poses along a line so every iteration sees new terrain. Arg 1: the
// golden-section steps per contact candidate (SettleParams::refine_iterations, default 30).
void BM_SettleOnePose(benchmark::State& state) {
  const rg::HeightGrid& g = terrain(static_cast<int>(state.range(0)));
  rg::SettleParams params;
  params.refine_iterations = static_cast<int>(state.range(1));
  rg::RoverSettler settler({}, params);
  int i = 0, failures = 0;
  for (auto _ : state) {
    const rg::Pose2 p{0.5 + 0.037 * (i % 2000), 0.013 * (i % 500) - 3.0, 0.1 * (i % 63)};
    ++i;
    try {
      benchmark::DoNotOptimize(settler.settle(g, p));
    } catch (const rg::SettleError&) {
      ++failures;
    }
  }
  state.counters["failures"] = failures;
}
BENCHMARK(BM_SettleOnePose)
    ->Args({0, 30})
    ->Args({1, 30})
    ->Args({1, 15})
    ->Unit(benchmark::kMillisecond);

// Simulated driving at full speed: CVODE over each sample interval (1 s of full-speed travel)
// plus the settle (and the referee's check) at its sample. Each iteration drives on for 10 s
// along a circle of 5 m radius (curvature 0.2 1/m), so the rover stays on the terrain however
// many iterations run; the time per simulated second is the iteration time / 10 (sim_s_per_iter
// says exactly), and sim_s_per_cpu_s is the real-time factor. Samples lie on the maneuver's own
// grid, so its end is the tenth: 10 per iteration.
// Arg 1 = 0 replaces the settler by a flat stub: CVODE and the referee alone.
void BM_DriveOneSimulatedSecond(benchmark::State& state) {
  const rg::HeightGrid& g = terrain(static_cast<int>(state.range(0)));
  const bool with_settle = state.range(1) != 0;
  rg::RoverSettler settler;
  rg::SafetyReferee referee(g);
  rg::SettleFn settle = rg::settle_on(settler, g);
  auto stub = [](const rg::Pose2& p) {
    rg::SettledState s;
    s.pose = p;
    s.belly_clearance_m = 0.6;
    return s;
  };
  rg::RoverMotion motion(with_settle ? settle : rg::SettleFn(stub), {}, {}, 1);
  auto observe = [&](const rg::TrajectorySample& s) {
    referee.check(s);
    return true;
  };
  const double k = 0.2, v = 0.042 / rg::fastest_wheel_factor({}, k);  // body speed [m/s]
  motion.reset({15.0, 0.0, 0.0}, 0.0, observe);
  motion.execute(rg::Maneuver::arc(k, 0.05), observe);  // up to speed
  double sim_s = 0;
  long steps0 = motion.cvode_steps();
  for (auto _ : state) {
    const double t0 = motion.state().t_s;
    motion.execute(rg::Maneuver::arc(k, 10 * v), observe);  // ~10 s, flowing on at full speed
    sim_s += motion.state().t_s - t0;
  }
  state.counters["sim_s_per_iter"] = sim_s / state.iterations();
  state.counters["sim_s_per_cpu_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["cvode_steps_per_iter"] =
      static_cast<double>(motion.cvode_steps() - steps0) / state.iterations();
}
BENCHMARK(BM_DriveOneSimulatedSecond)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond);

// One NavCam stereo frame (400 x 304 rays, noise) from a settled pose; arg 1 = 0 skips the
// right camera's visibility check (to show its share); arg 2 is azimuth_bin_px in tenths of a
// pixel: 10 walks the rays in vertical planes a pixel apart (the default), 0 marches every ray
// on its own (the model before issue 11).
void BM_StereoFrame(benchmark::State& state) {
  const rg::HeightGrid& g = terrain(static_cast<int>(state.range(0)));
  rg::RoverSettler settler;
  const rg::SettledState rover = settler.settle(g, {10.0, 0.0, 0.0});
  rg::StereoParams params;
  params.both_views = state.range(1) != 0;
  params.azimuth_bin_px = 0.1 * static_cast<double>(state.range(2));
  const rg::StereoCamera cam(params, 1);
  std::uint64_t frame = 0;
  std::size_t points = 0;
  int occluded_right = 0;
  for (auto _ : state) {
    const rg::StereoFrame f = cam.capture(g, rover, frame++);
    points = f.points.size();
    occluded_right = f.occluded_right;
    benchmark::DoNotOptimize(f.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["occluded_right"] = occluded_right;
}
BENCHMARK(BM_StereoFrame)
    ->Args({0, 1, 10})
    ->Args({1, 1, 10})
    ->Args({1, 0, 10})
    ->Args({1, 1, 5})
    ->Args({0, 1, 0})
    ->Args({1, 1, 0})
    ->Args({1, 0, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
