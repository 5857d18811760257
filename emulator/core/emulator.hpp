#pragma once
// One emulated RAD750 running one static powerpc-linux-gnu program: the public face of
// emulator/ (the CLI, the benchmark and the tests use only this header).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emulator/core/function_profile.hpp"
#include "emulator/os/elf_loader.hpp"
#include "emulator/os/linux.hpp"
#include "emulator/timing/profile.hpp"

namespace rp::emu {

struct EmulatorOptions {
  ProcessImage process;
  bool timing = true;              // --timing rad750 (true) or off
  timing::TimingProfile profile;   // used when timing is on; also gives the clock when off
  std::string trace_path;          // --trace FILE: one line per instruction
  bool profile_functions = false;  // --profile-functions: RunResult::functions
  // Guest descriptors served by the host (the PIL bridge); the devices outlive the run.
  std::vector<std::pair<int32_t, GuestDevice*>> devices;
  // Limits (0: none): the run stops at the first block boundary at or past either, with
  // StopReason::Limit. Emulated seconds are the guest's clock (sleeps and frame waits included),
  // checked every few thousand instructions.
  uint64_t max_instructions = 0;
  double max_emulated_seconds = 0;
  // SIGINT/SIGTERM during run() end it at the next check with StopReason::Interrupted (a second
  // signal kills the process as usual).
  bool stop_on_signals = true;
};

// Exited: exit/exit_group. Signalled: the guest killed itself (abort). Unimplemented: a valid
// user-level 750 instruction the emulator lacks. Trap: tw/twi. Fault: an access to memory the
// guest does not own (SIGSEGV on Linux; the exit status is 139 as a shell reports it). Illegal:
// a word the 750 rejects in user mode (SIGILL, 132). Interrupted: SIGINT/SIGTERM reached the
// emulator (128 + signal). Limit: --max-instructions or --max-seconds reached.
enum class StopReason {
  Exited,
  Signalled,
  Unimplemented,
  Trap,
  Fault,
  Illegal,
  Interrupted,
  Limit
};

struct RunStats {
  uint64_t instructions = 0;
  uint64_t cycles = 0;
  double emulated_seconds = 0;
  double host_seconds = 0;      // wall clock
  double host_cpu_seconds = 0;  // CPU time of this process during the run (robust to a busy host)
  double mips = 0;              // instructions / host second / 1e6
  double mips_cpu = 0;          // instructions / host CPU second / 1e6
  double realtime_factor = 0;   // emulated seconds per host second
  uint64_t icache_misses = 0, dcache_misses = 0, l2_misses = 0;
  uint64_t branches = 0, branch_mispredicts = 0;
  uint64_t cache_flushes = 0;  // profile cache_flush_interval_cycles
  uint64_t blocks_decoded = 0;
  uint64_t unimplemented_syscalls = 0;
  std::vector<std::pair<uint32_t, uint64_t>> unimplemented_syscall_numbers;
  bool timing = true;
  std::string profile;
  double clock_hz = 0;
};

struct RunResult {
  StopReason reason = StopReason::Exited;
  int exit_status = 0;  // the guest's status (128 + signal when it killed itself)
  std::string message;  // for Unimplemented / Trap: address, word, disassembly, symbol
  RunStats stats;
  std::vector<FunctionCost> functions;  // with profile_functions: most instructions first
  std::vector<BlockCost> blocks;        // with profile_functions: by address
};

class Emulator {
 public:
  // Loads the program. Throws BadProgram for files that are not static big-endian PowerPC ELFs.
  explicit Emulator(EmulatorOptions options);
  ~Emulator();
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  RunResult run();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Capstone's disassembly of one PowerPC word ("lwz r3, 8(r1)"), or "?" when it has none.
std::string disassemble(uint32_t word, uint32_t pc);

}  // namespace rp::emu
