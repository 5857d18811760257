// roverpil bench flight [BENCHMARK_ARGS...]: the flight planner benchmarks (Google Benchmark).
// roverpil bench emulator [CYCLE_RECORD]: the emulator with the rad750 model, with --timing off
// and under qemu-ppc, on the compute-heavy corpus and (given a recorded cycle) one planning cycle.
// Figures go to docs/performance.md by hand, with the machine and the date.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "emulator/bench/bench.hpp"
#include "tools/command.hpp"

namespace {

constexpr const char* kUsage =
    "usage: roverpil bench flight [GOOGLE_BENCHMARK_ARGS...] | emulator [CYCLE_RECORD]\n"
    "  flight: the flight planner benchmarks (Google Benchmark; --help of its own after 'flight')\n"
    "  emulator: the emulator with the rad750 model, --timing off and qemu-ppc on the\n"
    "            compute-heavy corpus and, given a recorded cycle, one planning cycle\n"
    "Options:\n  -h,--help  Print this help message and exit\n";

int cmd_bench(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::fputs(kUsage, stdout);
    return rp::tools::kOk;
  }
  if (argc >= 2 && std::strcmp(argv[1], "emulator") == 0) {
    if (argc > 3) {
      std::fprintf(stderr, "usage: roverpil bench emulator [CYCLE_RECORD]\n");
      return rp::tools::kBadInput;
    }
    return rp::emu::bench_emulator(
        rp::emu::default_bench_programs(rp::tools::build_dir(), argc == 3 ? argv[2] : ""),
        rp::emu::default_qemu_path());
  }
  if (argc < 2 || std::strcmp(argv[1], "flight") != 0) {
    std::fputs(kUsage, stderr);
    return rp::tools::kBadInput;
  }
  const std::string exe = rp::tools::build_dir() + "/tests/benchmark/flight_bench";
  std::vector<char*> args{const_cast<char*>(exe.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(exe.c_str(), args.data());
  std::fprintf(stderr, "roverpil bench: cannot run %s: %s\n", exe.c_str(), std::strerror(errno));
  return rp::tools::kInfrastructure;
}

}  // namespace

RP_REGISTER_COMMAND("bench", "run benchmarks: flight | emulator", cmd_bench);
