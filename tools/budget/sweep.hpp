#pragma once
// `roverpil budget --sweep SCENARIO`: the minimum processor. Reruns the scenario under the
// emulator through the run pool, bisecting the core clock (at the scenario's CPU share) and the
// navigation's CPU share (at the profile's clock) for the lowest value that still meets every
// expectation, and checks that the flight's decisions stay those of the scenario's own setting.
// The scenario's own setting runs first; the threshold its cycles predict (every cycle slowed by
// one factor) seeds the bisection with a bracket one resolution wide, so that a sweep whose
// prediction holds takes five runs. Runs already complete in OUT/runs are re-checked, not rerun.
// Writes OUT/sweep.json (every run: setting, verdict, failures, tightest budget, decisions).
#include <string>

namespace rp::tools::budget {

struct SweepOptions {
  std::string scenario;
  std::string out;  // "" = out/sweep/NAME
  // The ranges bisected; below the scenario's own clock and share, which are tried first.
  double clock_lo_hz = 100e6, clock_hi_hz = 200e6;
  double clock_resolution_hz = 5e6;  // bisection stops at this bracket
  double share_lo = 0.05, share_hi = 1.0, share_resolution = 0.02;
  int jobs = 2;           // runs at a time here (without slurm)
  bool slurm = false;     // each round's runs as one Slurm job array, waited for (docs/slurm.md)
  std::string partition;  // with slurm: "" = the cluster's default
};

// Returns the exit code: 0 the sweep ran and decisions stayed identical, 1 the scenario fails at
// its own setting or its decisions changed with the timing, 2 bad input, 3 a run could not run.
int sweep(const SweepOptions& options);

}  // namespace rp::tools::budget
