#pragma once
// A pre-decoded instruction and a basic block of them: what the hot loop executes.
#include <cstdint>
#include <memory>
#include <vector>

#include "emulator/isa/cpu.hpp"
#include "emulator/isa/fields.hpp"
#include "emulator/isa/insn.hpp"

namespace rp::emu {

namespace timing {
struct BlockSchedule;  // timing/model.hpp; opaque here
class TimingModel;
}  // namespace timing

struct DecodedOp;
using Handler = void (*)(Cpu&, const DecodedOp&);
struct Block;
// Times the branch that ends a block (timing::branch_timer()): model, the block, taken.
using BranchTimer = void (*)(timing::TimingModel&, Block&, bool);
// The threaded form of a handler (isa/semantics.cpp): runs op, then jumps straight to the next
// op's threaded form (a tail call: no return to a loop, no second indirect call), until an op
// whose threaded form is thread_stop; returns that op, not yet executed.
using ThreadedHandler = const DecodedOp* (*)(Cpu&, const DecodedOp*);

// Scoreboard resources named by a small index so the timing model indexes one array and never
// branches on "has this operand": slot kNoSource is always ready; kNoDest is written and never
// read.
enum : uint8_t {
  kNoSource = 0,
  kGprBase = 1,   // 1..32
  kFprBase = 33,  // 33..64
  kCrBase = 65,   // 65..72, one per CR field
  kLr = 73,
  kCtr = 74,
  kXer = 75,
  kFpscr = 76,
  kNoDest = 77,
  kResourceCount = 78,
};

struct OperandUse {
  uint8_t src[3] = {kNoSource, kNoSource, kNoSource};
  uint8_t dst[2] = {kNoDest, kNoDest};
};

struct DecodedOp {
  Handler exec = nullptr;
  // exec's threaded form (isa/semantics.hpp; the run loop picks the filtered one with the model,
  // and thread_stop or the final form for a block's last op)
  ThreadedHandler thread = nullptr;
  InsnWord w{0};
  uint32_t pc = 0;
  uint32_t imm = 0;  // pre-computed immediate: sign/shifted immediate, rotate mask, or target
  Insn id = Insn::unimplemented;
  // The register fields RT/RS, RA (and RB, ra0 below) of w, extracted once: the handlers'
  // hottest reads.
  uint8_t rt = 0, ra = 0;
  uint32_t timing = 0;  // the timing table's row packed by the model (timing::pack), opaque here
  OperandUse use;
  uint8_t rb = 0;
  uint8_t ra0 = 0;  // RA, or Cpu::kZeroGpr when the field is 0: the (RA|0) operand forms
  // A load's or store's effective address is gpr[ra0] + gpr[xb] + imm: xb is RB for the indexed
  // (X-) forms, whose imm is 0, and Cpu::kZeroGpr for the D-forms, lswi and stswi.
  uint8_t xb = 0;
  uint32_t effective_address(const Cpu& c) const { return c.gpr[ra0] + c.gpr[xb] + imm; }
};

struct Block {
  uint32_t start = 0;
  uint32_t end = 0;  // address after the last instruction (the fall-through)
  std::vector<DecodedOp> ops;
  // The last two successors seen, so that hot loops chain block to block without a lookup.
  struct Link {
    uint32_t pc = 1;  // odd: never a valid instruction address
    Block* block = nullptr;
  } links[2];
  // The successor at pc when the link cache has it, else null.
  Block* linked(uint32_t pc) const {
    return links[0].pc == pc ? links[0].block : links[1].pc == pc ? links[1].block : nullptr;
  }
  // Counted only under --profile-functions (core/function_profile.hpp): times the block ran
  // and the model cycles that passed meanwhile.
  uint64_t executions = 0;
  uint64_t cycles = 0;
  // The timing model's precomputed schedules for this block (created on its first timed run),
  // and the timing of its last op when that is a branch (null otherwise).
  std::shared_ptr<timing::BlockSchedule> schedule;
  BranchTimer time_branch = nullptr;
  // The timing model's I-cache generation in which all of this block's lines were last found
  // to be their sets' most recently used (TimingModel::enter_block); ~0: never.
  uint64_t icache_generation = ~uint64_t{0};
  // The same for the BTIC: the generation in which this block's branch was last found in it or
  // entered (TimingModel::taken_redirect).
  uint64_t btic_generation = ~uint64_t{0};
};

}  // namespace rp::emu
