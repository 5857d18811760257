#include "emulator/mem/memory.hpp"

#include <sys/mman.h>

#include <new>

namespace rp::emu {

namespace {
constexpr size_t kGuestSpan = size_t{1} << 32;
constexpr size_t kGuardTail = 4096;
}  // namespace

GuestMemory::GuestMemory() {
  void* p = mmap(nullptr, kGuestSpan + kGuardTail, PROT_NONE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  base_ = static_cast<uint8_t*>(p);
}

GuestMemory::~GuestMemory() {
  munmap(base_, kGuestSpan + kGuardTail);
}

namespace {
constexpr uint64_t kPage = 4096;
}  // namespace

void GuestMemory::map(uint32_t addr, uint32_t len) {
  if (len == 0) return;
  const uint64_t first = uint64_t{addr} & ~(kPage - 1);
  const uint64_t last = (uint64_t{addr} + len + kPage - 1) & ~(kPage - 1);
  if (mprotect(base_ + first, last - first, PROT_READ | PROT_WRITE) != 0) throw std::bad_alloc();
}

void GuestMemory::unmap(uint32_t addr, uint32_t len) {
  const uint64_t first = (uint64_t{addr} + kPage - 1) & ~(kPage - 1);
  const uint64_t last = (uint64_t{addr} + len) & ~(kPage - 1);
  if (last <= first) return;
  madvise(base_ + first, last - first, MADV_DONTNEED);
  mprotect(base_ + first, last - first, PROT_NONE);
}

void GuestMemory::zero_pages(uint32_t addr, uint32_t len) {
  // Private anonymous memory: after MADV_DONTNEED its pages read as zero.
  if (len && madvise(base_ + addr, len, MADV_DONTNEED) != 0) throw std::bad_alloc();
}

bool GuestMemory::contains(const void* host_ptr, uint32_t* guest_addr) const {
  const auto* p = static_cast<const uint8_t*>(host_ptr);
  if (p < base_ || p >= base_ + kGuestSpan + kGuardTail) return false;
  *guest_addr = static_cast<uint32_t>(p - base_);
  return true;
}

}  // namespace rp::emu
