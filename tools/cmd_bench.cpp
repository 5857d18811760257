// roverpil bench flight [BENCHMARK_ARGS...]: the flight planner benchmarks (Google Benchmark).
// roverpil bench emulator [...]: the emulator with the rad750 model, with --timing off, under
// qemu-ppc and optionally under a baseline build, on the compute-heavy corpus and one planning
// cycle. Figures go to docs/performance.md by hand, with the machine and the date.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "emulator/bench/bench.hpp"
#include "tools/command.hpp"

namespace {

constexpr const char* kUsage =
    "usage: roverpil bench flight [GOOGLE_BENCHMARK_ARGS...]\n"
    "       roverpil bench emulator [--baseline CLI] [--repeat N] [--no-qemu] [CYCLE_RECORD]\n"
    "  flight: the flight planner benchmarks (Google Benchmark; its own --help after 'flight')\n"
    "  emulator: the emulator against older builds and qemu-ppc ('bench emulator --help')\n"
    "Options:\n  -h,--help  Print this help message and exit\n";

constexpr const char* kEmulatorHelp =
    "roverpil bench emulator [--baseline CLI] [--repeat N] [--no-qemu] [CYCLE_RECORD]\n"
    "Runs the compute-heavy differential programs (bench_integer, bench_fp, stl_containers)\n"
    "and one planning cycle of the flight build committed for the cycle pin (the complex scene,\n"
    "tests/differential/pinned) with the rad750-200 model, with --timing off and under qemu-ppc\n"
    "-cpu 750, and prints host CPU and wall seconds, MIPS per CPU second and per wall second,\n"
    "and the real-time factor (emulated seconds per host CPU second).\n"
    "  --baseline CLI  also run another build's `CLI emu` (e.g. a copy of an older roverpil-cli)\n"
    "                  the same ways, in the same run, and print this build's speedup over it\n"
    "  --repeat N      runs per program and way, the least CPU time reported (default 3)\n"
    "  --no-qemu       skip qemu-ppc\n"
    "  CYCLE_RECORD    a `roverpil plan --record` file: time this tree's PowerPC flight-cycle on "
    "it\n"
    "                  instead of the committed one\n"
    "Exit codes: 0 ok, 2 bad arguments or nothing to run, 3 a run failed.\n";

int bench_emulator_command(int argc, char** argv) {
  rp::emu::BenchOptions o;
  o.qemu_path = rp::emu::default_qemu_path();
  std::string record;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kEmulatorHelp, stdout);
      return rp::tools::kOk;
    } else if (a == "--baseline" && i + 1 < argc) {
      o.baseline_cli = argv[++i];
      if (access(o.baseline_cli.c_str(), X_OK) != 0) {
        std::fprintf(stderr, "roverpil bench emulator: --baseline %s is not executable\n",
                     o.baseline_cli.c_str());
        return rp::tools::kBadInput;
      }
    } else if (a == "--repeat" && i + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end || n < 1 || n > 100) {
        std::fprintf(stderr, "roverpil bench emulator: --repeat needs 1..100, got '%s'\n", argv[i]);
        return rp::tools::kBadInput;
      }
      o.repeat = static_cast<int>(n);
    } else if (a == "--no-qemu") {
      o.qemu_path.clear();
    } else if (a[0] != '-' && record.empty()) {
      record = a;
    } else {
      std::fprintf(stderr, "roverpil bench emulator: unexpected argument '%s'\n%s", a.c_str(),
                   kEmulatorHelp);
      return rp::tools::kBadInput;
    }
  }
  std::error_code ec;
  const std::string scratch =
      (std::filesystem::temp_directory_path(ec) / ("rp-bench-" + std::to_string(getpid())))
          .string();
  std::filesystem::create_directories(scratch, ec);
  const int rc = rp::emu::bench_emulator(
      rp::emu::default_bench_programs(rp::tools::build_dir(), scratch, record), o);
  std::filesystem::remove_all(scratch, ec);
  return rc;
}

int cmd_bench(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "emulator") == 0) return bench_emulator_command(argc, argv);
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(kUsage, stdout);
    return rp::tools::kOk;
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

RP_REGISTER_COMMAND("bench", "run benchmarks: flight | emulator (--help for each)", cmd_bench);
