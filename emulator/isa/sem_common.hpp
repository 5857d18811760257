#pragma once
// Helpers shared by the semantics files: operand access and the uniform OE/Rc tail.
#include "emulator/isa/semantics.hpp"

namespace rp::emu::sem {

inline uint32_t& rt(Cpu& c, const DecodedOp& op) {
  return c.gpr[op.rt];
}
inline uint32_t& ra(Cpu& c, const DecodedOp& op) {
  return c.gpr[op.ra];
}
inline uint32_t& rb(Cpu& c, const DecodedOp& op) {
  return c.gpr[op.rb];
}
// (RA|0): register RA, or the value 0 when the RA field is 0 (address and addi forms).
inline uint32_t ra_or_zero(const Cpu& c, const DecodedOp& op) {
  return c.gpr[op.ra0];
}

inline void record_if_rc(Cpu& c, const DecodedOp& op, uint32_t result) {
  if (op.w.rc()) c.record_cr0(result);
}

// XO-form tail: write RT, then OE (OV and sticky SO), then Rc (CR0 sees the new SO).
inline void finish_xo(Cpu& c, const DecodedOp& op, uint32_t result, bool overflow) {
  rt(c, op) = result;
  if (op.w.oe()) {
    c.xer_ov = overflow;
    c.xer_so |= overflow;
  }
  record_if_rc(c, op, result);
}

inline uint32_t rotl32(uint32_t v, uint32_t n) {
  n &= 31;
  return n ? (v << n) | (v >> (32 - n)) : v;
}

}  // namespace rp::emu::sem
