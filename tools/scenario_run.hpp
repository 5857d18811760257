#pragma once
// Runs one scenario file: ground in this process, the flight as a second process over DDS.
// Shared by `roverpil run`, `roverpil demo` and `roverpil suite`.
#include <cstdint>
#include <string>

namespace rp::tools {

struct ScenarioRunOptions {
  std::string flight;     // "" = the scenario's own; native | emulated
  std::string out_dir;    // "" = out/NAME
  long long seed = -1;    // < 0 = the scenario's own
  long long domain = -1;  // < 0 = the first free one (tools/domain_lease.hpp)
  bool quiet = false;
  std::string record_frames;  // every SensorFrame, framed, to this file (for replays)
  // What `roverpil budget --sweep` varies (<= 0: the scenario's own): the emulated core clock,
  // and the navigation's CPU share, which then holds for the whole run (`set` steps included).
  double clock_hz = 0;
  double nav_cpu_share = 0;
};

// Returns a tools::Exit code; errors are reported on stderr as "roverpil CMD: ...".
int run_scenario_file(const std::string& path, const ScenarioRunOptions& options, const char* cmd,
                      std::string* out_dir = nullptr);

}  // namespace rp::tools
