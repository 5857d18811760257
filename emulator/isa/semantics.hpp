#pragma once
// The semantics table's entries: one handler per instruction, defined one file per class
// (sem_integer.cpp, sem_loadstore.cpp, sem_fp.cpp, sem_branch.cpp, sem_system.cpp).
#include "emulator/isa/op.hpp"

namespace rp::emu {

#define X(id, mnem, primary, xo, form, opnd) void exec_##id(Cpu& c, const DecodedOp& op);
#include "emulator/isa/insn_list.def"
#undef X
void exec_unimplemented(Cpu& c, const DecodedOp& op);
// exec_bc or exec_bclr with BO and LK fixed (sem_branch.cpp): what the decoder installs for them.
Handler bc_handler(Insn id, uint32_t bo, bool lk);

// The threaded forms, indexed by Insn (semantics.cpp). Those of the instructions that access
// memory first record the op in Cpu::fault_op, for the report of a guest segmentation fault.
// filtered: a load or store whose address does not pass Cpu::access_filter returns itself,
// not executed (a timed run's D-cache check).
ThreadedHandler threaded_semantics(Insn id, bool filtered = false);
// True when id's filtered form checks Cpu::access_filter (single loads and stores): the timing
// model relies on it for every instruction it times as a load or store (a unit test checks).
bool filters_access(Insn id);
// The final form of a block's last op: runs it and returns the op after it, ending the run
// (for bc and bclr, the form of their fixed BO and LK). chained: a branch's form enters its
// successor's threaded run itself when the block's link cache has it (without the model, when
// the run loop keeps no per-block counts of its own).
ThreadedHandler threaded_final(const DecodedOp& op, bool chained);
// Returns op without executing it: where a threaded run hands control back to the run loop.
const DecodedOp* thread_stop(Cpu& c, const DecodedOp* op);

}  // namespace rp::emu
