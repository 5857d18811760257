#pragma once
// Guest memory: the whole 32-bit guest address space reserved as one host mapping.
//
// A guest address is an offset into the mapping, so a load is one add and one byte swap: no page
// table walk, no map lookup. The reservation starts inaccessible; the loader and the Linux layer
// open the pages the guest owns (segments, stack, brk, mmap), so a wild or null pointer faults in
// the host MMU and the emulator reports it as the guest's SIGSEGV, at no cost to the hot path. The
// kernel commits host pages only when they are touched, so 4 GiB costs what the guest uses.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rp::emu {

class GuestMemory {
 public:
  GuestMemory();
  ~GuestMemory();
  GuestMemory(const GuestMemory&) = delete;
  GuestMemory& operator=(const GuestMemory&) = delete;

  uint8_t* host(uint32_t addr) const { return base_ + addr; }

  uint8_t read8(uint32_t a) const { return base_[a]; }
  uint16_t read16(uint32_t a) const { return __builtin_bswap16(load<uint16_t>(a)); }
  uint32_t read32(uint32_t a) const { return __builtin_bswap32(load<uint32_t>(a)); }
  uint64_t read64(uint32_t a) const { return __builtin_bswap64(load<uint64_t>(a)); }
  void write8(uint32_t a, uint8_t v) { base_[a] = v; }
  void write16(uint32_t a, uint16_t v) { store(a, __builtin_bswap16(v)); }
  void write32(uint32_t a, uint32_t v) { store(a, __builtin_bswap32(v)); }
  void write64(uint32_t a, uint64_t v) { store(a, __builtin_bswap64(v)); }

  void copy_in(uint32_t addr, const void* src, size_t n) { std::memcpy(base_ + addr, src, n); }
  void copy_out(void* dst, uint32_t addr, size_t n) const { std::memcpy(dst, base_ + addr, n); }
  void fill(uint32_t addr, uint8_t byte, size_t n) { std::memset(base_ + addr, byte, n); }

  // Makes the pages covering [addr, addr+len) readable and writable (no-op where they are).
  void map(uint32_t addr, uint32_t len);
  // Returns the pages inside [addr, addr+len) to the kernel and makes them inaccessible again.
  void unmap(uint32_t addr, uint32_t len);
  // Whole pages [addr, addr+len) (addr and len multiples of 4 KiB) read as zero again: returned to
  // the kernel rather than written, so pages nobody touches are never faulted in.
  void zero_pages(uint32_t addr, uint32_t len);
  // The guest address of a host pointer into this memory, if it is one.
  bool contains(const void* host_ptr, uint32_t* guest_addr) const;

 private:
  template <typename T>
  T load(uint32_t a) const {
    T v;
    std::memcpy(&v, base_ + a, sizeof v);
    return v;
  }
  template <typename T>
  void store(uint32_t a, T v) {
    std::memcpy(base_ + a, &v, sizeof v);
  }

  uint8_t* base_;
};

}  // namespace rp::emu
