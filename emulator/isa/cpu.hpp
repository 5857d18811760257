#pragma once
// Architected user-level state of one PowerPC 750 and what the handlers need around it.
#include <cstdint>
#include <cstring>

#include "emulator/mem/memory.hpp"

namespace rp::emu {

struct DecodedOp;  // isa/op.hpp
struct Block;      // isa/op.hpp

// Services the instruction handlers reach outside the register file: the OS (sc), time (mftb) and
// the run loop (stopping, flushing decoded code).
class CpuEnvironment {
 public:
  virtual ~CpuEnvironment() = default;
  virtual void system_call() = 0;
  virtual uint64_t time_base() = 0;
  // The performance monitor's events (mfspr UPMC1/UPMC2): processor cycles and instructions
  // completed since the program started, both counting the reading instruction.
  virtual uint64_t cycles_counted() = 0;
  virtual uint64_t instructions_completed() = 0;
  virtual void trap(uint32_t pc) = 0;
  virtual void unimplemented(uint32_t pc, uint32_t word) = 0;
};

// CR0..7 as one word, CR field 0 in the top nibble as the architecture numbers them.
constexpr uint32_t kCrLt = 8, kCrGt = 4, kCrEq = 2, kCrSo = 1;

struct Cpu {
  // gpr[kZeroGpr] is always 0: DecodedOp::ra0 indexes it for an (RA|0) operand with RA = 0, so
  // that the handlers read the operand without testing the field.
  static constexpr int kZeroGpr = 32;
  uint32_t gpr[33] = {};
  uint64_t fpr[32] = {};  // raw IEEE double bits; handlers convert with fpr_d()/set_fpr_d()
  uint32_t cr = 0;
  uint32_t lr = 0, ctr = 0;
  // XER kept as separate fields because the carrying and overflow forms touch them constantly.
  uint32_t xer_so = 0, xer_ov = 0, xer_ca = 0, xer_byte_count = 0;
  uint32_t fpscr = 0;        // architected FPSCR, less the host flags not yet folded in (fpu.hpp)
  uint32_t pc = 0;           // address of the block being executed
  uint32_t next_pc = 0;      // where control goes after the current block
  bool reservation = false;  // lwarx/stwcx. reservation (one hart: address match is enough)
  uint32_t reservation_addr = 0;
  bool stop = false;  // set by exit, faults and unimplemented instructions
  bool code_flush =
      false;  // icbi or a store into decoded code: drop decoded blocks after this block
  // Stores into decoded code: [code_base, code_base + code_span) bounds every decoded address (a
  // quick filter), code_pages has one bit per 4 KiB guest page that holds decoded code.
  uint32_t code_base = 0, code_span = 0;
  const uint8_t* code_pages = nullptr;
  GuestMemory* mem = nullptr;
  CpuEnvironment* env = nullptr;
  // With the timing model, the D-cache lines a threaded run may load from (and store to, where
  // dirty) without handing control back to the run loop: each set's most recently used line,
  // which an access leaves as it is (isa/semantics.cpp, timing/cache.hpp). line == nullptr:
  // every access goes through.
  struct AccessFilter {
    const uint32_t* line = nullptr;  // by set: the MRU line (address / 32)
    const uint8_t* dirty = nullptr;  // by set: that line is dirty
    uint32_t set_mask = 0;
    __attribute__((always_inline)) bool passes(uint32_t ea, bool is_store) const {
      const uint32_t l = ea >> 5, set = l & set_mask;
      return line[set] == l && (!is_store || dirty[set]);
    }
  } access_filter;
  // The instruction that may be accessing guest memory now: read by the run loop's fault report
  // when a host SIGSEGV lands in guest memory (volatile: stored before the access it names).
  const DecodedOp* volatile fault_op = nullptr;
  // The run loop's per-block bookkeeping, here because without the model a block-ending
  // branch's threaded form does it itself when it enters its successor straight away
  // (threaded_final(), isa/semantics.cpp): the block being executed, the instructions counted
  // so far (every block's, as it is entered), and the count at which the run loop next polls
  // limits and signals.
  Block* block = nullptr;
  uint64_t instructions = 0;
  uint64_t poll_at = 0;

  double fpr_d(int i) const {
    double d;
    std::memcpy(&d, &fpr[i], 8);
    return d;
  }
  void set_fpr_d(int i, double d) { std::memcpy(&fpr[i], &d, 8); }

  uint32_t xer() const {
    return (xer_so << 31) | (xer_ov << 30) | (xer_ca << 29) | (xer_byte_count & 0x7F);
  }
  void set_xer(uint32_t v) {
    xer_so = v >> 31;
    xer_ov = (v >> 30) & 1;
    xer_ca = (v >> 29) & 1;
    xer_byte_count = v & 0x7F;
  }
  // A store to decoded code invalidates the block cache (after the current block).
  void note_store(uint32_t ea) {
    if (ea - code_base < code_span && (code_pages[ea >> 15] >> ((ea >> 12) & 7) & 1)) {
      code_flush = true;
    }
  }
  uint32_t cr_field(int f) const { return (cr >> (28 - 4 * f)) & 0xF; }
  void set_cr_field(int f, uint32_t v) {
    const int shift = 28 - 4 * f;
    cr = (cr & ~(0xFu << shift)) | ((v & 0xF) << shift);
  }
  // CR0 after a record form: LT/GT/EQ from the signed result, SO copied from XER.
  void record_cr0(uint32_t result) {
    const int32_t s = static_cast<int32_t>(result);
    const uint32_t f = (s < 0 ? kCrLt : s > 0 ? kCrGt : kCrEq) | xer_so;
    cr = (cr & 0x0FFFFFFFu) | (f << 28);
  }
};

}  // namespace rp::emu
