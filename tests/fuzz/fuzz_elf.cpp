// The ELF loader (emulator/os/elf_loader): any file is either loaded or refused as BadProgram.
#include <cstdint>
#include <string>

#include "emulator/mem/memory.hpp"
#include "emulator/os/elf_loader.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rp::emu::GuestMemory* memory = new rp::emu::GuestMemory();  // reserved once: 4 GiB
  const std::string path = rp::fuzz::write_input("program.elf", data, size);
  rp::emu::SymbolTable symbols;
  try {
    const rp::emu::LoadedProgram p = rp::emu::load_elf(path, *memory, &symbols);
    if (p.phnum == 0) __builtin_trap();  // a loaded program has segments
    symbols.describe(p.entry);
  } catch (const rp::emu::BadProgram& e) {
    if (std::string(e.what()).find(path) == std::string::npos) __builtin_trap();
  }
  return 0;
}
