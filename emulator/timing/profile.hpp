#pragma once
// A timing profile: the machine parameters that differ between RAD750 boards and commercial 750s.
// Loaded from emulator/timing/profiles/NAME.json; every number there cites FACTS.md or says
// "assumption".
#include <cstdint>
#include <string>
#include <vector>

namespace rp::emu::timing {

struct CacheGeometry {
  uint32_t size_bytes = 32 * 1024;  // FACTS.md section 6: 32 KB
  uint32_t ways = 8;                // 8-way
  uint32_t line_bytes = 32;         // 32-byte lines
};

struct TimingProfile {
  std::string name = "rad750-200";
  double clock_hz = 200e6;  // core clock
  uint32_t bus_ratio = 2;   // core clock / 60x bus clock
  CacheGeometry l1i, l1d;
  uint32_t l1_reload_cycles = 6;   // reload beyond the source latency
  uint32_t l1_castout_cycles = 4;  // extra when a dirty line is cast out (10 - 6)
  bool l2_enabled = false;
  CacheGeometry l2{256 * 1024, 2, 32};
  uint32_t l2_latency_cycles = 8;  // core cycles to the first beat from L2
  uint32_t memory_latency_bus_cycles = 12;
  uint32_t mispredict_refetch_cycles = 2;
  uint32_t btic_miss_cycles = 1;
  uint32_t indirect_branch_cycles = 1;  // taken bclr/bcctr: target from LR/CTR, not the BTIC
  uint32_t syscall_cycles = 400;        // the kernel's side of a system call
  uint32_t timebase_divider = 4;        // time base ticks at bus clock / 4
  // Other flight tasks sharing the CPU evict the caches between our time slices: every this many
  // core cycles L1 I, L1 D and L2 are emptied (0: never; the program has the CPU to itself).
  uint64_t cache_flush_interval_cycles = 0;

  uint32_t memory_latency_cycles() const { return memory_latency_bus_cycles * bus_ratio; }
  uint32_t cycles_per_timebase_tick() const { return bus_ratio * timebase_divider; }
};

// Where the profile data files live (compiled in; override with ROVERPIL_PROFILE_DIR).
std::string profile_directory();
std::vector<std::string> profile_names();
// NAME (in the profile directory) or a path to a .json file. Throws std::runtime_error naming the
// file and key on unknown keys or bad values.
TimingProfile load_profile(const std::string& name_or_path);

}  // namespace rp::emu::timing
