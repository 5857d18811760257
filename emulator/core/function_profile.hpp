#pragma once
// Per-function instruction and cycle counts (`roverpil emu --profile-functions FILE`).
//
// The run loop, only when profiling, counts each decoded block's executions and the model cycles
// that passed while it ran (Block::executions, Block::cycles). This class folds those counters
// into the ELF symbol that holds each instruction, so that the hot loop itself never looks a
// symbol up. Cycles go to the symbol holding the block's first instruction: the model times a
// block as a whole, and a block only crosses a symbol boundary where code falls through from one
// function into the next (hand-written assembly).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "emulator/isa/op.hpp"
#include "emulator/os/elf_loader.hpp"

namespace rp::emu {

// One basic block (by start address; a block decoded again after a code flush adds up).
struct BlockCost {
  uint32_t start = 0;
  uint32_t size = 0;  // instructions
  uint64_t executions = 0;
  uint64_t cycles = 0;
  std::string where;  // "function+0xoff"
};

struct FunctionCost {
  std::string name;  // demangled; "?" for code no symbol covers
  uint32_t addr = 0;
  uint64_t instructions = 0;
  uint64_t cycles = 0;
  uint64_t calls = 0;  // executions of a block that starts at the symbol's address
};

class FunctionProfile {
 public:
  // Adds a block's counters (before the block cache drops it, and at the end of the run).
  void add(const Block& block, const SymbolTable& symbols);
  // Every function that ran, most instructions first (then most cycles, then by name): a
  // deterministic order for a deterministic run.
  std::vector<FunctionCost> table() const;
  // Every block that ran, by address: loop trip counts (the block at a loop's head runs once per
  // iteration) for matching against a disassembly.
  std::vector<BlockCost> blocks() const;

 private:
  FunctionCost& entry(const Symbol* symbol);
  std::map<uint32_t, FunctionCost> by_addr_;  // keyed by symbol address; "?" at 1 (odd)
  std::map<uint32_t, BlockCost> blocks_;
};

// The table as text: two comment lines with the totals, a header, one tab-separated row per
// function (instructions, % of all, cycles, % of all, cycles per instruction, calls, name).
std::string format_function_profile(const std::vector<FunctionCost>& table,
                                    const std::string& program, const std::string& profile);
// The blocks as text: a comment line, a header, one tab-separated row per block (address,
// instructions in the block, executions, instructions executed, cycles, function+offset).
std::string format_block_profile(const std::vector<BlockCost>& blocks, const std::string& program,
                                 const std::string& profile);

}  // namespace rp::emu
