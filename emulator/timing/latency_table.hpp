#pragma once
// The timing table: for every instruction, the execution unit it occupies, its result latency and
// how soon the unit accepts the next instruction. Kept apart from the semantics (isa/) on purpose:
// the numbers come from FACTS.md section 6, not from the architecture books.
#include <cstdint>

#include "emulator/isa/insn.hpp"

namespace rp::emu::timing {

enum class Unit : uint8_t { IU1, IU2, FPU, LSU, SRU, BPU, count, AnyIU = count };
constexpr int kUnitCount = static_cast<int>(Unit::count);

// Extra per-instruction behaviour the scoreboard applies on top of latency/repeat.
enum class Behaviour : uint8_t {
  Plain,
  MulByOperandSize,  // mullw/mulhw(u): latency from RB's significant bytes (early exit)
  Load,              // + D-cache access at the effective address
  Store,             // D-cache access, no register result
  LoadUpdate,        // Load, and RA is ready one cycle after issue
  StoreUpdate,       // Store, and RA is ready one cycle after issue
  LoadMultiple,      // lmw / lswi / lswx: 2 + n cycles, serialising
  StoreMultiple,     // stmw / stswi / stswx
  CacheLine,         // dcbz: allocates a line in the D-cache without fetching it
  Serialising,       // waits for everything before it (sync, isync, sc, mtfsf...)
  Branch,            // resolved in the BPU (model.cpp)
};

struct InsnTiming {
  Unit unit;
  uint8_t latency;  // cycles from issue until a dependent instruction may issue
  uint8_t repeat;   // cycles from issue until the unit accepts another instruction
  Behaviour behaviour;
};

const InsnTiming& timing_of(Insn id);
// The dense table itself, indexed by Insn (for the hot path: no function call, no guard).
const InsnTiming* timing_rows();

}  // namespace rp::emu::timing
