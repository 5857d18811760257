#pragma once
// FPSCR bookkeeping shared by the floating-point handlers.
//
// Host arithmetic does the IEEE work: the host's SSE rounding mode mirrors FPSCR[RN], and the
// host's sticky flags (overflow, underflow, divide-by-zero, inexact) are folded into the FPSCR
// lazily, whenever the guest can observe it (mffs, mcrfs, mtfs*, record forms) and before the
// emulator's own code runs (system calls). Invalid-operation causes need the operands, so the
// handlers set those bits themselves on their NaN slow path.
#include <xmmintrin.h>

#include <cstdint>

#include "emulator/isa/cpu.hpp"

namespace rp::emu::fpscr {

// FPSCR bits, LSB-numbered (IBM bit k is 1 << (31 - k)).
constexpr uint32_t FX = 1u << 31, FEX = 1u << 30, VX = 1u << 29, OX = 1u << 28, UX = 1u << 27,
                   ZX = 1u << 26, XX = 1u << 25, VXSNAN = 1u << 24, VXISI = 1u << 23,
                   VXIDI = 1u << 22, VXZDZ = 1u << 21, VXIMZ = 1u << 20, VXVC = 1u << 19,
                   FR = 1u << 18, FI = 1u << 17, FPRF = 0x1Fu << 12, FPCC = 0xFu << 12,
                   VXSOFT = 1u << 10, VXSQRT = 1u << 9, VXCVI = 1u << 8, VE = 1u << 7, OE = 1u << 6,
                   UE = 1u << 5, ZE = 1u << 4, XE = 1u << 3, NI = 1u << 2, RN = 3;
constexpr uint32_t kInvalidCauses =
    VXSNAN | VXISI | VXIDI | VXZDZ | VXIMZ | VXVC | VXSOFT | VXSQRT | VXCVI;
constexpr uint32_t kStickyExceptions = OX | UX | ZX | XX | kInvalidCauses;

// x86 MXCSR fields.
constexpr uint32_t kMxFlags = 0x3F, kMxZe = 0x04, kMxOe = 0x08, kMxUe = 0x10, kMxPe = 0x20;
constexpr uint32_t kMxRoundShift = 13, kMxRoundMask = 3u << 13;

// FX and the two summaries (VX, FEX) follow from the exception bits.
inline uint32_t with_summaries(uint32_t old_value, uint32_t v) {
  if ((v & ~old_value) & kStickyExceptions) v |= FX;
  v = (v & kInvalidCauses) ? (v | VX) : (v & ~VX);
  const uint32_t enabled = ((v & VX) ? VE : 0) | ((v & OX) ? OE : 0) | ((v & UX) ? UE : 0) |
                           ((v & ZX) ? ZE : 0) | ((v & XX) ? XE : 0);
  return (enabled & v) ? (v | FEX) : (v & ~FEX);
}

// Set exception bits (with FX on a 0 -> 1 change, and the summaries).
inline void raise(Cpu& c, uint32_t bits) {
  c.fpscr = with_summaries(c.fpscr, c.fpscr | bits);
}

// The host's sticky flags in mx (an MXCSR value) raised in the FPSCR; the host's are left set.
inline void raise_host_flags(Cpu& c, uint32_t mx) {
  const uint32_t f = mx & kMxFlags;
  if (!(f & (kMxZe | kMxOe | kMxUe | kMxPe))) return;
  raise(c, ((f & kMxOe) ? OX : 0) | ((f & kMxUe) ? UX : 0) | ((f & kMxZe) ? ZX : 0) |
               ((f & kMxPe) ? XX : 0));
}

// Fold the host's sticky flags into the FPSCR and clear them.
inline void fold_host_flags(Cpu& c) {
  const uint32_t mx = _mm_getcsr();
  if (!(mx & kMxFlags)) return;
  raise_host_flags(c, mx);
  _mm_setcsr(mx & ~kMxFlags);
}

// FPSCR[RN]: 0 nearest, 1 toward zero, 2 toward +inf, 3 toward -inf.
// MXCSR[RC]: 0 nearest, 1 toward -inf, 2 toward +inf, 3 toward zero.
inline uint32_t host_csr_for(uint32_t fpscr_value) {
  static constexpr uint32_t kRcFromRn[4] = {0, 3, 2, 1};
  // All host exceptions masked (0x1F80): guest traps are not modelled (docs/emulator.md).
  return 0x1F80u | (kRcFromRn[fpscr_value & RN] << kMxRoundShift);
}
// After an FPSCR write that followed raise_host_flags(): the host's rounding mode from the new
// FPSCR and its flags cleared, in one MXCSR load (a fold_host_flags() and a load that kept the
// flags cleared by it cost two; the flight code moves the FPSCR often).
inline void load_rounding_mode(const Cpu& c) {
  _mm_setcsr(host_csr_for(c.fpscr));
}

}  // namespace rp::emu::fpscr
