// Integer arithmetic, logic, rotate/shift, compare and trap instructions.
#include "emulator/isa/sem_common.hpp"

namespace rp::emu {

using namespace sem;

namespace {

// a + b + carry_in with the carry out (XER CA) and signed overflow (XER OV) of the 32-bit sum.
struct Sum {
  uint32_t value;
  uint32_t carry;
  bool overflow;
};
inline Sum add3(uint32_t a, uint32_t b, uint32_t carry_in) {
  const uint64_t wide = uint64_t{a} + b + carry_in;
  const uint32_t r = static_cast<uint32_t>(wide);
  return {r, static_cast<uint32_t>(wide >> 32), (((a ^ r) & (b ^ r)) >> 31) != 0};
}

// The XO-form add family: RT = a + b + carry_in, optionally setting CA, then OE/Rc.
inline void add_family(Cpu& c, const DecodedOp& op, uint32_t a, uint32_t b, uint32_t carry_in,
                       bool sets_ca) {
  const Sum s = add3(a, b, carry_in);
  if (sets_ca) c.xer_ca = s.carry;
  finish_xo(c, op, s.value, s.overflow);
}

inline uint32_t compare_field(bool lt, bool gt, uint32_t so) {
  return (lt ? kCrLt : gt ? kCrGt : kCrEq) | so;
}

inline bool trap_condition(uint32_t to, uint32_t a, uint32_t b) {
  const int32_t sa = static_cast<int32_t>(a), sb = static_cast<int32_t>(b);
  return ((to & 0x10) && sa < sb) || ((to & 0x08) && sa > sb) || ((to & 0x04) && a == b) ||
         ((to & 0x02) && a < b) || ((to & 0x01) && a > b);
}

// Shift right algebraic: CA is set when the source is negative and any 1 bit is shifted out.
inline uint32_t shift_right_algebraic(Cpu& c, uint32_t value, uint32_t n) {
  const int32_t s = static_cast<int32_t>(value);
  if (n >= 32) {
    c.xer_ca = s < 0;
    return s < 0 ? 0xFFFFFFFFu : 0;
  }
  const uint32_t lost = n ? value & ((1u << n) - 1) : 0;
  c.xer_ca = s < 0 && lost != 0;
  return static_cast<uint32_t>(s >> n);
}

}  // namespace

// ---- add / subtract ----------------------------------------------------------------------------
void exec_addi(Cpu& c, const DecodedOp& op) {
  rt(c, op) = ra_or_zero(c, op) + op.imm;
}
void exec_addis(Cpu& c, const DecodedOp& op) {
  rt(c, op) = ra_or_zero(c, op) + op.imm;
}
void exec_addic(Cpu& c, const DecodedOp& op) {
  const Sum s = add3(ra(c, op), op.imm, 0);
  c.xer_ca = s.carry;
  rt(c, op) = s.value;
}
void exec_addic_rc(Cpu& c, const DecodedOp& op) {
  exec_addic(c, op);
  c.record_cr0(rt(c, op));
}
void exec_subfic(Cpu& c, const DecodedOp& op) {
  const Sum s = add3(~ra(c, op), op.imm, 1);
  c.xer_ca = s.carry;
  rt(c, op) = s.value;
}
void exec_add(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ra(c, op), rb(c, op), 0, false);
}
void exec_addc(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ra(c, op), rb(c, op), 0, true);
}
void exec_adde(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ra(c, op), rb(c, op), c.xer_ca, true);
}
void exec_addze(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ra(c, op), 0, c.xer_ca, true);
}
void exec_addme(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ra(c, op), 0xFFFFFFFFu, c.xer_ca, true);
}
void exec_subf(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ~ra(c, op), rb(c, op), 1, false);
}
void exec_subfc(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ~ra(c, op), rb(c, op), 1, true);
}
void exec_subfe(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ~ra(c, op), rb(c, op), c.xer_ca, true);
}
void exec_subfze(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ~ra(c, op), 0, c.xer_ca, true);
}
void exec_subfme(Cpu& c, const DecodedOp& op) {
  add_family(c, op, ~ra(c, op), 0xFFFFFFFFu, c.xer_ca, true);
}
void exec_neg(Cpu& c, const DecodedOp& op) {
  const uint32_t a = ra(c, op);
  finish_xo(c, op, 0u - a, a == 0x80000000u);
}

// ---- multiply / divide -------------------------------------------------------------------------
void exec_mulli(Cpu& c, const DecodedOp& op) {
  rt(c, op) = static_cast<uint32_t>(int64_t{static_cast<int32_t>(ra(c, op))} *
                                    static_cast<int32_t>(op.imm));
}
void exec_mullw(Cpu& c, const DecodedOp& op) {
  const int64_t p = int64_t{static_cast<int32_t>(ra(c, op))} * static_cast<int32_t>(rb(c, op));
  finish_xo(c, op, static_cast<uint32_t>(p), p != static_cast<int32_t>(p));
}
void exec_mulhw(Cpu& c, const DecodedOp& op) {
  const int64_t p = int64_t{static_cast<int32_t>(ra(c, op))} * static_cast<int32_t>(rb(c, op));
  rt(c, op) = static_cast<uint32_t>(static_cast<uint64_t>(p) >> 32);
  record_if_rc(c, op, rt(c, op));
}
void exec_mulhwu(Cpu& c, const DecodedOp& op) {
  const uint64_t p = uint64_t{ra(c, op)} * rb(c, op);
  rt(c, op) = static_cast<uint32_t>(p >> 32);
  record_if_rc(c, op, rt(c, op));
}
// Division by zero and INT_MIN / -1 leave RT undefined in the architecture. We return what
// qemu-ppc returns (the dividend: it divides by 1 instead), so that the differential corpus can
// compare; docs/emulator.md lists this as a choice, not a measured 750 behaviour.
void exec_divw(Cpu& c, const DecodedOp& op) {
  const int32_t a = static_cast<int32_t>(ra(c, op)), b = static_cast<int32_t>(rb(c, op));
  const bool invalid = b == 0 || (a == INT32_MIN && b == -1);
  finish_xo(c, op, static_cast<uint32_t>(invalid ? a : a / b), invalid);
}
void exec_divwu(Cpu& c, const DecodedOp& op) {
  const uint32_t a = ra(c, op), b = rb(c, op);
  finish_xo(c, op, b == 0 ? a : a / b, b == 0);
}

// ---- logic -------------------------------------------------------------------------------------
void exec_ori(Cpu& c, const DecodedOp& op) {
  ra(c, op) = rt(c, op) | op.imm;
}
void exec_oris(Cpu& c, const DecodedOp& op) {
  ra(c, op) = rt(c, op) | op.imm;
}
void exec_xori(Cpu& c, const DecodedOp& op) {
  ra(c, op) = rt(c, op) ^ op.imm;
}
void exec_xoris(Cpu& c, const DecodedOp& op) {
  ra(c, op) = rt(c, op) ^ op.imm;
}
void exec_andi_rc(Cpu& c, const DecodedOp& op) {
  ra(c, op) = rt(c, op) & op.imm;
  c.record_cr0(ra(c, op));
}
void exec_andis_rc(Cpu& c, const DecodedOp& op) {
  ra(c, op) = rt(c, op) & op.imm;
  c.record_cr0(ra(c, op));
}

namespace {
// X-form logic: RA = f(RS, RB), then Rc.
template <typename F>
inline void logic(Cpu& c, const DecodedOp& op, F f) {
  const uint32_t r = f(rt(c, op), rb(c, op));
  ra(c, op) = r;
  record_if_rc(c, op, r);
}
// X-form unary: RA = f(RS), then Rc.
template <typename F>
inline void unary(Cpu& c, const DecodedOp& op, F f) {
  const uint32_t r = f(rt(c, op));
  ra(c, op) = r;
  record_if_rc(c, op, r);
}
}  // namespace

void exec_and_(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return s & b; });
}
void exec_andc(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return s & ~b; });
}
void exec_or_(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return s | b; });
}
void exec_orc(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return s | ~b; });
}
void exec_xor_(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return s ^ b; });
}
void exec_nand(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return ~(s & b); });
}
void exec_nor(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return ~(s | b); });
}
void exec_eqv(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return ~(s ^ b); });
}
void exec_extsb(Cpu& c, const DecodedOp& op) {
  unary(c, op, [](uint32_t s) { return static_cast<uint32_t>(static_cast<int8_t>(s)); });
}
void exec_extsh(Cpu& c, const DecodedOp& op) {
  unary(c, op, [](uint32_t s) { return static_cast<uint32_t>(static_cast<int16_t>(s)); });
}
void exec_cntlzw(Cpu& c, const DecodedOp& op) {
  unary(c, op, [](uint32_t s) { return s ? static_cast<uint32_t>(__builtin_clz(s)) : 32u; });
}

// ---- rotate and shift --------------------------------------------------------------------------
void exec_rlwinm(Cpu& c, const DecodedOp& op) {
  const uint32_t r = rotl32(rt(c, op), op.rb) & op.imm;
  ra(c, op) = r;
  record_if_rc(c, op, r);
}
void exec_rlwnm(Cpu& c, const DecodedOp& op) {
  const uint32_t r = rotl32(rt(c, op), rb(c, op)) & op.imm;
  ra(c, op) = r;
  record_if_rc(c, op, r);
}
void exec_rlwimi(Cpu& c, const DecodedOp& op) {
  const uint32_t r = (rotl32(rt(c, op), op.rb) & op.imm) | (ra(c, op) & ~op.imm);
  ra(c, op) = r;
  record_if_rc(c, op, r);
}
// Shift amounts come from the low 6 bits of RB: 32..63 shift everything out.
void exec_slw(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return (b & 0x20) ? 0u : s << (b & 31); });
}
void exec_srw(Cpu& c, const DecodedOp& op) {
  logic(c, op, [](uint32_t s, uint32_t b) { return (b & 0x20) ? 0u : s >> (b & 31); });
}
void exec_sraw(Cpu& c, const DecodedOp& op) {
  const uint32_t r = shift_right_algebraic(c, rt(c, op), rb(c, op) & 0x3F);
  ra(c, op) = r;
  record_if_rc(c, op, r);
}
void exec_srawi(Cpu& c, const DecodedOp& op) {
  const uint32_t r = shift_right_algebraic(c, rt(c, op), op.rb);
  ra(c, op) = r;
  record_if_rc(c, op, r);
}

// ---- compare and trap --------------------------------------------------------------------------
void exec_cmpi(Cpu& c, const DecodedOp& op) {
  const int32_t a = static_cast<int32_t>(ra(c, op)), b = static_cast<int32_t>(op.imm);
  c.set_cr_field(op.w.crfd(), compare_field(a<b, a> b, c.xer_so));
}
void exec_cmp(Cpu& c, const DecodedOp& op) {
  const int32_t a = static_cast<int32_t>(ra(c, op)), b = static_cast<int32_t>(rb(c, op));
  c.set_cr_field(op.w.crfd(), compare_field(a<b, a> b, c.xer_so));
}
void exec_cmpli(Cpu& c, const DecodedOp& op) {
  const uint32_t a = ra(c, op), b = op.imm;
  c.set_cr_field(op.w.crfd(), compare_field(a<b, a> b, c.xer_so));
}
void exec_cmpl(Cpu& c, const DecodedOp& op) {
  const uint32_t a = ra(c, op), b = rb(c, op);
  c.set_cr_field(op.w.crfd(), compare_field(a<b, a> b, c.xer_so));
}
void exec_twi(Cpu& c, const DecodedOp& op) {
  if (trap_condition(op.rt, ra(c, op), op.imm)) c.env->trap(op.pc);
}
void exec_tw(Cpu& c, const DecodedOp& op) {
  if (trap_condition(op.rt, ra(c, op), rb(c, op))) c.env->trap(op.pc);
}

}  // namespace rp::emu
