#pragma once
// The PowerPC instruction word as named bit fields.
//
// IBM numbers bits from the most significant end (bit 0 = MSB of the 32-bit word). Each accessor
// names the IBM field and its IBM bit range, then extracts it with an LSB-numbered shift so the
// reader can check it against the architecture book without mental arithmetic.
#include <cstdint>

namespace rp::emu {

struct InsnWord {
  uint32_t raw;

  constexpr uint32_t bits(int ibm_first, int ibm_last) const {
    const int width = ibm_last - ibm_first + 1;
    return (raw >> (31 - ibm_last)) & ((width == 32) ? 0xFFFFFFFFu : ((1u << width) - 1));
  }
  constexpr uint32_t opcd() const { return bits(0, 5); }        // OPCD: primary opcode
  constexpr uint32_t rt() const { return bits(6, 10); }         // RT/RS/FRT/FRS/BO/crbD
  constexpr uint32_t ra() const { return bits(11, 15); }        // RA/FRA/BI/crbA
  constexpr uint32_t rb() const { return bits(16, 20); }        // RB/FRB/SH/NB/crbB
  constexpr uint32_t rc_field() const { return bits(21, 25); }  // FRC (A-form) / MB (M-form)
  constexpr uint32_t me() const { return bits(26, 30); }        // ME (M-form)
  constexpr uint32_t xo10() const { return bits(21, 30); }      // XO, X/XL/XFX-forms
  constexpr uint32_t xo9() const { return bits(22, 30); }       // XO, XO-form (OE in bit 21)
  constexpr uint32_t xo5() const { return bits(26, 30); }       // XO, A-form
  constexpr bool oe() const { return bits(21, 21); }            // OE: record overflow in XER
  constexpr bool rc() const { return bits(31, 31); }            // Rc: record CR0 (CR1 for FP)
  constexpr bool lk() const { return bits(31, 31); }            // LK: branch sets LR
  constexpr bool aa() const { return bits(30, 30); }            // AA: absolute branch address
  constexpr uint32_t crfd() const { return bits(6, 8); }        // BF: CR field written
  constexpr uint32_t crfs() const { return bits(11, 13); }      // BFA: CR field read
  constexpr uint32_t crm() const { return bits(12, 19); }       // FXM: mtcrf field mask
  constexpr uint32_t fm() const { return bits(7, 14); }         // FLM: mtfsf field mask
  constexpr uint32_t u_imm() const { return bits(16, 19); }     // U: mtfsfi immediate
  constexpr uint32_t spr() const {
    return (bits(16, 20) << 5) | bits(11, 15);
  }                                                                     // SPR, halves swapped
  constexpr uint32_t uimm() const { return bits(16, 31); }              // UI
  constexpr int32_t simm() const { return int16_t(bits(16, 31)); }      // SI / D
  constexpr int32_t li() const { return int32_t(raw << 6) >> 6 & ~3; }  // LI || 0b00, signed
  constexpr int32_t bd() const { return int16_t(raw & 0xFFFC); }        // BD || 0b00, signed
};

// The rotate mask MASK(mb, me) of the M-form rotates: ones from IBM bit mb to IBM bit me,
// wrapping around when mb > me.
constexpr uint32_t rotate_mask(uint32_t mb, uint32_t me) {
  const uint32_t from_mb = 0xFFFFFFFFu >> mb;
  const uint32_t to_me = 0xFFFFFFFFu << (31 - me);
  return mb <= me ? (from_mb & to_me) : (from_mb | to_me);
}

}  // namespace rp::emu
