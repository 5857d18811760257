#include "emulator/core/stats_json.hpp"

#include <nlohmann/json.hpp>

namespace rp::emu {

std::string stats_json(const RunResult& r) {
  const RunStats& s = r.stats;
  nlohmann::ordered_json j;
  j["instructions"] = s.instructions;
  j["cycles"] = s.cycles;
  j["emulated_seconds"] = s.emulated_seconds;
  j["host_seconds"] = s.host_seconds;
  j["host_cpu_seconds"] = s.host_cpu_seconds;
  j["mips"] = s.mips;
  j["mips_cpu"] = s.mips_cpu;
  j["realtime_factor"] = s.realtime_factor;
  j["icache_misses"] = s.icache_misses;
  j["dcache_misses"] = s.dcache_misses;
  j["l2_misses"] = s.l2_misses;
  j["branches"] = s.branches;
  j["branch_mispredicts"] = s.branch_mispredicts;
  j["cache_flushes"] = s.cache_flushes;
  j["unimplemented_syscalls"] = s.unimplemented_syscalls;
  nlohmann::ordered_json by_number = nlohmann::ordered_json::object();
  for (const auto& [nr, n] : s.unimplemented_syscall_numbers) by_number[std::to_string(nr)] = n;
  j["unimplemented_syscall_numbers"] = by_number;
  j["blocks_decoded"] = s.blocks_decoded;
  j["timing"] = s.timing ? "rad750" : "off";
  j["profile"] = s.profile;
  j["clock_hz"] = s.clock_hz;
  const char* reasons[] = {"exited",
                           "signalled",
                           "unimplemented_instruction",
                           "trap",
                           "segmentation_fault",
                           "illegal_instruction",
                           "interrupted",
                           "limit"};
  j["stop"] = reasons[static_cast<int>(r.reason)];
  j["exit_status"] = r.exit_status;
  if (!r.message.empty()) j["message"] = r.message;
  j["complete"] = r.reason == StopReason::Exited || r.reason == StopReason::Signalled;
  return j.dump(2) + "\n";
}

}  // namespace rp::emu
