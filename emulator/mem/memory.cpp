#include "emulator/mem/memory.hpp"

#include <sys/mman.h>

#include <new>

namespace rp::emu {

namespace {
constexpr size_t kGuestSpan = size_t{1} << 32;
constexpr size_t kGuardTail = 4096;
}  // namespace

GuestMemory::GuestMemory() {
  void* p = mmap(nullptr, kGuestSpan + kGuardTail, PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  base_ = static_cast<uint8_t*>(p);
}

GuestMemory::~GuestMemory() { munmap(base_, kGuestSpan + kGuardTail); }

void GuestMemory::discard(uint32_t addr, uint32_t len) {
  const uint32_t page = 4096;
  const uint64_t first = (uint64_t{addr} + page - 1) & ~uint64_t{page - 1};
  const uint64_t last = (uint64_t{addr} + len) & ~uint64_t{page - 1};
  if (last > first) madvise(base_ + first, last - first, MADV_DONTNEED);
}

}  // namespace rp::emu
