#pragma once
// `roverpil bench emulator`: the emulator's speed on a program set, with the rad750 model, with
// --timing off and under qemu-ppc, side by side. The lead's bench dispatcher calls this.
#include <string>
#include <vector>

namespace rp::emu {

struct BenchProgram {
  std::string name;
  std::vector<std::string> argv;  // argv[0] is the PowerPC executable
};

// Runs each program three ways and prints a table to stdout; returns a tools exit code
// (0 ok, 2 bad input, 3 infrastructure).
int bench_emulator(const std::vector<BenchProgram>& programs, const std::string& qemu_path);

// The programs the benchmark runs by default: the compute-heavy corpus programs found under
// build_dir (tests/differential/guest/), plus one flight planning cycle when the PowerPC
// flight-cycle is at build_dir/ppc/flight/app and a recorded cycle (`roverpil plan --record`)
// is given.
std::vector<BenchProgram> default_bench_programs(const std::string& build_dir,
                                                 const std::string& cycle_record = "");

// qemu-ppc as found when the emulator was configured (QEMU_PPC).
std::string default_qemu_path();

}  // namespace rp::emu
