#pragma once
// The flight programs' few OS services (the planner itself has none): a monotonic clock —
// host time natively, emulated time under the RAD750 emulator — and reading a whole file.
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <vector>

#include "flight/core/types.hpp"

namespace rp::flight {

class MonotonicClock final : public Clock {
 public:
  double now_s() override {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  }
#if defined(__powerpc__)
  // UPMC1 and UPMC2, the user-level copies of the 750's performance counters: under the RAD750
  // emulator processor cycles and instructions completed (docs/emulator.md); qemu-ppc reads 0.
  bool counters(std::uint32_t& cycles, std::uint32_t& instructions) override {
    asm volatile("mfspr %0, 937" : "=r"(cycles));
    asm volatile("mfspr %0, 938" : "=r"(instructions));
    return true;
  }
#endif
};

inline bool read_file(const char* path, std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path, "rb");
  if (!f) return false;
  std::uint8_t buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.insert(bytes.end(), buf, buf + n);
  const bool ok = !std::ferror(f);
  std::fclose(f);
  return ok;
}

}  // namespace rp::flight
