#pragma once
// Many scenario runs at once: each scenario file becomes its own `roverpil run` process pair
// (ground + flight, on a DDS domain it leases itself), `jobs` at a time. Used by `suite` and
// `campaign`.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rp::tools {

struct PoolRun {
  std::string scenario, name, out;  // scenario file, row name, output folder
  std::string record_frames;        // if set: the run records its SensorFrames there
  std::vector<std::string> args;    // more `roverpil run` options (the sweep's --clock-hz, ...)
  int exit_code = -1;               // the run's exit code (3 when it died on a signal)
  nlohmann::json summary;           // its summary.json (discarded value when there is none)
};

// Called as runs start and end: how many are done, running and waiting.
using PoolProgress = std::function<void(int done, int running, int waiting)>;
// Called as each run ends, before the progress callback: how a campaign records it at once.
using PoolDone = std::function<void(const PoolRun& run)>;

// Runs every entry; `flight` ("" = each scenario's own) overrides the flight mode. The runs die
// with this process (PR_SET_PDEATHSIG), and their flights with them.
void run_all(std::vector<PoolRun>& runs, const std::string& flight, int jobs,
             const PoolProgress& progress = {}, const PoolDone& done = {});

}  // namespace rp::tools
