// flight-cycle: runs one recorded planning cycle and prints its JSON report.
// Built for the host and for the PowerPC 750 (the first program the RAD750 emulator runs).
//   flight-cycle RECORD [--clock none|monotonic] [--model MODEL_FILE]
// Exit codes: 0 planned (whatever the outcome), 2 bad input (unreadable or malformed record).
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "flight/app/cycle_record.hpp"
#include "flight/app/cycle_report.hpp"
#include "flight/app/flight_loop.hpp"
#include "flight/app/posix_io.hpp"

namespace {

int usage() {
  std::fprintf(stderr, "usage: flight-cycle RECORD [--clock none|monotonic] [--model FILE]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const char* path = argv[1];
  bool timed = false;
  const char* model = "";
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--clock") && i + 1 < argc) {
      const char* c = argv[++i];
      if (!std::strcmp(c, "monotonic"))
        timed = true;
      else if (std::strcmp(c, "none"))
        return usage();
    } else if (!std::strcmp(argv[i], "--model") && i + 1 < argc) {
      model = argv[++i];
    } else {
      return usage();
    }
  }
  std::vector<std::uint8_t> bytes;
  if (!rp::flight::read_file(path, bytes)) {
    std::fprintf(stderr, "flight-cycle: cannot read '%s'\n", path);
    return 2;
  }
  rp::flight::CycleRecord record;
  std::string error;
  if (!rp::flight::decode_record(bytes.data(), bytes.size(), record, error)) {
    std::fprintf(stderr, "flight-cycle: %s: %s\n", path, error.c_str());
    return 2;
  }
  rp::flight::Planner planner(record.params);
  if (!rp::flight::load_model_file(planner, model, error)) {
    std::fprintf(stderr, "flight-cycle: %s\n", error.c_str());
    return 2;
  }
  const rp::flight::CycleInput in = rp::flight::make_input(record);
  rp::flight::MonotonicClock mono;
  rp::flight::NullClock none;
  rp::flight::Clock& clock = timed ? static_cast<rp::flight::Clock&>(mono) : none;
  const rp::flight::CycleResult result = planner.plan(in, clock);
  rp::flight::ReportOptions opt;
  opt.clock = timed ? "monotonic" : "none";
  opt.phase_times = timed;
  rp::flight::write_cycle_json(stdout, planner, in, result, opt);
  return 0;
}
