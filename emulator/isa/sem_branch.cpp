// Branches and condition-register logic. A branch ends its block: it sets next_pc when taken and
// leaves the block's fall-through address there otherwise.
#include "emulator/isa/sem_common.hpp"

namespace rp::emu {

using namespace sem;

namespace {

// BO field (IBM bits 6-10), Book I "Branch Instructions":
constexpr uint32_t kBoIgnoreCr = 0x10;  // BO_0: do not test the CR bit
constexpr uint32_t kBoCrValue = 0x08;   // BO_1: the value the CR bit must have
constexpr uint32_t kBoKeepCtr = 0x04;   // BO_2: do not decrement CTR
constexpr uint32_t kBoCtrZero = 0x02;   // BO_3: branch when CTR reaches zero (else non-zero)

inline bool cr_condition(const Cpu& c, uint32_t bo, uint32_t bi) {
  if (bo & kBoIgnoreCr) return true;
  const uint32_t bit = (c.cr >> (31 - bi)) & 1;
  return bit == ((bo & kBoCrValue) ? 1u : 0u);
}

inline uint32_t cr_bit(const Cpu& c, uint32_t bit) {
  return (c.cr >> (31 - bit)) & 1;
}

template <typename F>
inline void cr_logic(Cpu& c, const DecodedOp& op, F f) {
  const uint32_t d = op.rt;
  const uint32_t v = f(cr_bit(c, op.ra), cr_bit(c, op.rb)) & 1;
  c.cr = (c.cr & ~(1u << (31 - d))) | (v << (31 - d));
}

}  // namespace

void exec_b(Cpu& c, const DecodedOp& op) {
  if (op.w.lk()) c.lr = op.pc + 4;
  c.next_pc = op.imm;
}

// bc and bclr with BO and LK fixed at decode (bc_handler), so that the branch ending most blocks
// does not decode its fields each time. kToLr: bclr (the target is LR, read before LK writes
// it); kCr: 0 CR ignored, else the value the CR bit must have plus 1; kCtr: 0 CTR kept, 1 branch
// while the decremented CTR is non-zero, 2 when it is zero (the decrement happens whatever the
// CR says).
template <bool kToLr, int kCr, int kCtr, bool kLk>
void exec_bc_fixed(Cpu& c, const DecodedOp& op) {
  const uint32_t target = kToLr ? c.lr & ~3u : op.imm;
  bool ok = true;
  if (kCtr) {
    --c.ctr;
    ok = (c.ctr == 0) == (kCtr == 2);
  }
  if (kLk) c.lr = op.pc + 4;
  if (kCr) ok &= ((c.cr >> (31 - op.ra)) & 1) == static_cast<uint32_t>(kCr - 1);
  if (ok) c.next_pc = target;
}

// P::get<kCr, kCtr, kLk>() for a bc's or bclr's BO and LK: the one place that reads them for the
// fixed forms (bc_handler() here, threaded_final() in semantics.cpp).
template <typename P, int kCr, int kCtr>
auto bc_pick(bool lk) {
  return lk ? P::template get<kCr, kCtr, true>() : P::template get<kCr, kCtr, false>();
}
template <typename P, int kCr>
auto bc_pick(uint32_t bo, bool lk) {
  if (bo & kBoKeepCtr) return bc_pick<P, kCr, 0>(lk);
  return (bo & kBoCtrZero) ? bc_pick<P, kCr, 2>(lk) : bc_pick<P, kCr, 1>(lk);
}
template <typename P>
auto bc_pick(uint32_t bo, bool lk) {
  if (bo & kBoIgnoreCr) return bc_pick<P, 0>(bo, lk);
  return (bo & kBoCrValue) ? bc_pick<P, 2>(bo, lk) : bc_pick<P, 1>(bo, lk);
}

namespace {
template <bool kToLr>
struct FixedBc {
  template <int kCr, int kCtr, bool kLk>
  static Handler get() {
    return exec_bc_fixed<kToLr, kCr, kCtr, kLk>;
  }
};
}  // namespace

Handler bc_handler(Insn id, uint32_t bo, bool lk) {
  return id == Insn::bclr ? bc_pick<FixedBc<true>>(bo, lk) : bc_pick<FixedBc<false>>(bo, lk);
}

// The semantics table's entries (the decoder installs the fixed forms themselves).
void exec_bc(Cpu& c, const DecodedOp& op) {
  bc_handler(Insn::bc, op.rt, op.w.lk())(c, op);
}
void exec_bclr(Cpu& c, const DecodedOp& op) {
  bc_handler(Insn::bclr, op.rt, op.w.lk())(c, op);
}

// bcctr never decrements CTR (BO_2 = 0 is an invalid form).
void exec_bcctr(Cpu& c, const DecodedOp& op) {
  const uint32_t target = c.ctr & ~3u;
  if (op.w.lk()) c.lr = op.pc + 4;
  if (cr_condition(c, op.rt, op.ra)) c.next_pc = target;
}

void exec_mcrf(Cpu& c, const DecodedOp& op) {
  c.set_cr_field(op.w.crfd(), c.cr_field(op.w.crfs()));
}

void exec_crand(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return a & b; });
}
void exec_crandc(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return a & ~b; });
}
void exec_cror(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return a | b; });
}
void exec_crorc(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return a | ~b; });
}
void exec_crxor(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return a ^ b; });
}
void exec_crnand(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return ~(a & b); });
}
void exec_crnor(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return ~(a | b); });
}
void exec_creqv(Cpu& c, const DecodedOp& op) {
  cr_logic(c, op, [](uint32_t a, uint32_t b) { return ~(a ^ b); });
}

}  // namespace rp::emu
