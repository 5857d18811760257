#pragma once
// `roverpil bench emulator`: the emulator's speed on a program set, with the rad750 model, with
// --timing off and under qemu-ppc (and optionally another build of the emulator), side by side
// in one run, so that figures taken on a shared host compare like with like.
#include <string>
#include <vector>

namespace rp::emu {

struct BenchProgram {
  std::string name;
  std::vector<std::string> argv;  // argv[0] is the PowerPC executable
};

struct BenchOptions {
  std::string qemu_path;     // qemu-ppc; empty: not run
  std::string baseline_cli;  // another roverpil-cli whose `emu` runs the same programs; optional
  int repeat = 3;            // runs per program and way; the fastest (least CPU) is reported
};

// Runs each program every way and prints a table to stdout; returns a tools exit code
// (0 ok, 2 bad input, 3 infrastructure).
int bench_emulator(const std::vector<BenchProgram>& programs, const BenchOptions& options);

// The programs the benchmark runs by default: the compute-heavy corpus programs found under
// build_dir (tests/differential/guest/) and one planning cycle of the flight build committed
// for the cycle pin (tests/differential/pinned: the complex scene), decompressed into scratch_dir;
// with cycle_record, the tree's own PowerPC flight-cycle on that record instead.
std::vector<BenchProgram> default_bench_programs(const std::string& build_dir,
                                                 const std::string& scratch_dir,
                                                 const std::string& cycle_record = "");

// qemu-ppc as found when the emulator was configured (QEMU_PPC).
std::string default_qemu_path();

}  // namespace rp::emu
