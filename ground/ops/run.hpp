#pragma once
// `roverpil run`: the ground side of a processor-in-the-loop run. The ground is the time master
// (ARCHITECTURE.md, "Processes and the link"): it captures a frame as each maneuver starts,
// publishes it at t_ready = t_capture + stereo latency, waits (host-time watchdog) for the
// flight's command, and lets the rover flow into the next maneuver if the command was issued
// before the current one ended, or stop and wait — an overthink — if not.
#include <cstdint>
#include <string>
#include <vector>

#include "ground/ops/scenario.hpp"
#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

struct RunOptions {
  std::string out_dir = "out/run";
  std::uint32_t domain = 0;            // DDS domain of this run (parallel runs differ)
  std::string partition = "roverpil";  // DDS partition of this run (the flight is told it)
  int inherit_fd = -1;  // a descriptor the flight keeps (as its fd 3): the domain lock, so that
                        // the domain stays taken until the flight, too, has exited
  std::vector<std::string> flight_command;  // argv of the flight process to start
  bool progress = true;                     // progress on stderr, at most once a second
  std::string record_frames;                // if set: every SensorFrame sent, framed, to this file
};

// Runs the scenario; writes summary.json, cycles.csv and trajectory.csv into out_dir.
// Returns the exit code of ARCHITECTURE.md: 0 met expectations, 1 did not, 3 infrastructure.
int run_scenario(const Scenario& scenario, const HeightGrid& terrain, const RunOptions& options);

}  // namespace rp::ground
