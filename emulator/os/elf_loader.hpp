#pragma once
// Static ELF32 big-endian PowerPC executables: validation, loading and the symbol table.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulator/mem/memory.hpp"

namespace rp::emu {

// The file is not a program we can run (wrong machine, class, byte order, dynamic, truncated):
// the CLI maps this to exit code 2.
struct BadProgram : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LoadedProgram {
  uint32_t entry = 0;
  uint32_t phdr_addr = 0;  // where the program headers are in guest memory (AT_PHDR)
  uint32_t phent = 0, phnum = 0;
  uint32_t image_end = 0;  // first address after the highest segment: the initial program break
  uint32_t text_start = 0, text_end = 0;  // executable segments' span
};

struct Symbol {
  uint32_t addr;
  uint32_t size;
  std::string name;
};

class SymbolTable {
 public:
  void add(Symbol s) { symbols_.push_back(std::move(s)); }
  void finish();  // sort by address
  // The symbol whose range holds addr (its preferred alias), or nullptr.
  const Symbol* containing(uint32_t addr) const;
  // "name+0xoff" for the function containing addr, or "?" when no symbol covers it.
  std::string describe(uint32_t addr) const;
  const Symbol* find(const std::string& name) const;

 private:
  std::vector<Symbol> symbols_;
};

// Reads and checks the file, copies its PT_LOAD segments into memory. Throws BadProgram.
LoadedProgram load_elf(const std::string& path, GuestMemory& mem, SymbolTable* symbols);

}  // namespace rp::emu
