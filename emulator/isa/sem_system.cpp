// System-register moves, synchronisation, system call and the unimplemented-instruction stop.
#include "emulator/isa/sem_common.hpp"

namespace rp::emu {

using namespace sem;

namespace {
constexpr uint32_t kSprXer = 1, kSprLr = 8, kSprCtr = 9, kSprTbl = 268, kSprTbu = 269,
                   kSprPvr = 287;
// The user-level read-only copies of the performance monitor (750 user's manual, chapter 11):
// UMMCR0/1, UPMC1..4, USIA. The emulated kernel leaves MMCR0 with PMC1 counting processor cycles
// (PMC1SELECT = 1, bits 19-25) and PMC2 instructions completed (PMC2SELECT = 2, bits 26-31), as a
// profiler would set it; PMC3/4, MMCR1 and SIA stay 0. The counters are 32 bits wide and wrap.
constexpr uint32_t kSprUmmcr0 = 936, kSprUpmc1 = 937, kSprUpmc2 = 938, kSprUsia = 939,
                   kSprUmmcr1 = 940, kSprUpmc3 = 941, kSprUpmc4 = 942;
constexpr uint32_t kMmcr0CyclesAndInstructions = (1u << 6) | 2u;
// PVR of a PowerPC 750 (version 0x0008), revision 2.2: what mfpvr returns. User-mode mfpvr traps
// on real hardware and Linux emulates it (FACTS.md section 7); we answer it directly.
constexpr uint32_t kPvr750 = 0x00080202;
}  // namespace

void exec_mfspr(Cpu& c, const DecodedOp& op) {
  switch (op.w.spr()) {
    case kSprXer:
      rt(c, op) = c.xer();
      return;
    case kSprLr:
      rt(c, op) = c.lr;
      return;
    case kSprCtr:
      rt(c, op) = c.ctr;
      return;
    case kSprPvr:
      rt(c, op) = kPvr750;
      return;
    case kSprTbl:
      rt(c, op) = static_cast<uint32_t>(c.env->time_base());
      return;
    case kSprTbu:
      rt(c, op) = static_cast<uint32_t>(c.env->time_base() >> 32);
      return;
    case kSprUmmcr0:
      rt(c, op) = kMmcr0CyclesAndInstructions;
      return;
    case kSprUpmc1:
      rt(c, op) = static_cast<uint32_t>(c.env->cycles_counted());
      return;
    case kSprUpmc2:
      rt(c, op) = static_cast<uint32_t>(c.env->instructions_completed());
      return;
    case kSprUsia:
    case kSprUmmcr1:
    case kSprUpmc3:
    case kSprUpmc4:
      rt(c, op) = 0;
      return;
    default:
      c.env->unimplemented(op.pc, op.w.raw);
      return;
  }
}

void exec_mftb(Cpu& c, const DecodedOp& op) {
  const uint64_t tb = c.env->time_base();
  switch (op.w.spr()) {
    case kSprTbl:
      rt(c, op) = static_cast<uint32_t>(tb);
      return;
    case kSprTbu:
      rt(c, op) = static_cast<uint32_t>(tb >> 32);
      return;
    default:
      c.env->unimplemented(op.pc, op.w.raw);
      return;
  }
}

void exec_mtspr(Cpu& c, const DecodedOp& op) {
  switch (op.w.spr()) {
    case kSprXer:
      c.set_xer(rt(c, op));
      return;
    case kSprLr:
      c.lr = rt(c, op);
      return;
    case kSprCtr:
      c.ctr = rt(c, op);
      return;
    default:
      c.env->unimplemented(op.pc, op.w.raw);
      return;
  }
}

void exec_mfcr(Cpu& c, const DecodedOp& op) {
  rt(c, op) = c.cr;
}

void exec_mtcrf(Cpu& c, const DecodedOp& op) {
  uint32_t mask = 0;
  for (int f = 0; f < 8; ++f) {
    if (op.w.crm() & (0x80u >> f)) mask |= 0xF0000000u >> (4 * f);
  }
  c.cr = (c.cr & ~mask) | (rt(c, op) & mask);
}

// mcrxr: CR field <- XER[SO, OV, CA, 0], and those XER bits are cleared.
void exec_mcrxr(Cpu& c, const DecodedOp& op) {
  c.set_cr_field(op.w.crfd(), (c.xer_so << 3) | (c.xer_ov << 2) | (c.xer_ca << 1));
  c.xer_so = c.xer_ov = c.xer_ca = 0;
}

// One in-order hart with no other bus masters: the barriers have nothing to order.
void exec_sync(Cpu&, const DecodedOp&) {}
void exec_isync(Cpu&, const DecodedOp&) {}
void exec_eieio(Cpu&, const DecodedOp&) {}

void exec_sc(Cpu& c, const DecodedOp&) {
  c.env->system_call();
}

void exec_unimplemented(Cpu& c, const DecodedOp& op) {
  c.env->unimplemented(op.pc, op.w.raw);
}

}  // namespace rp::emu
