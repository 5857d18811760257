#pragma once
// Decoding: instruction word -> Insn (dense tables built once from insn_list.def) and a DecodedOp
// ready for the hot loop (handler pointer, pre-computed immediate, scoreboard operands).
#include <cstdint>

#include "emulator/isa/op.hpp"

namespace rp::emu {

// Which instruction a word is; Insn::unimplemented when the 750 user ISA we implement lacks it.
Insn identify(uint32_t word);

// The semantics table: one handler per Insn (definitions live in sem_*.cpp, one file per class).
Handler semantics(Insn id);

// True for instructions after which the block must end: control flow, system calls, traps,
// icbi (decoded code may change) and anything unimplemented.
bool ends_block(Insn id);

DecodedOp decode(uint32_t word, uint32_t pc);

// For a word the decoder calls unimplemented: true when it is nevertheless a user-level
// instruction of the 750 (eciwx, ecowx, mfspr of the user performance-monitor SPRs), so that the
// run stops as "unimplemented"; false for a word a 750 in user mode rejects (illegal or
// privileged: SIGILL for the guest, as Linux delivers it).
bool is_750_user_instruction(uint32_t word);

}  // namespace rp::emu
