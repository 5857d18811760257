// The instruction decoder with disassembly (emulator/isa/decode, capstone as the emulator uses it
// for its "unimplemented instruction" message): every 32-bit word decodes to an op or to
// "unimplemented", and every word can be named.
#include <capstone/capstone.h>

#include <cstdint>
#include <cstring>

#include "emulator/isa/decode.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static csh handle = [] {
    csh h = 0;
    if (cs_open(CS_ARCH_PPC, static_cast<cs_mode>(CS_MODE_32 | CS_MODE_BIG_ENDIAN), &h) !=
        CS_ERR_OK)
      __builtin_trap();
    return h;
  }();
  for (std::size_t at = 0; at + 8 <= size; at += 8) {
    std::uint32_t word = 0, pc = 0;
    std::memcpy(&word, data + at, 4);
    std::memcpy(&pc, data + at + 4, 4);
    pc &= ~3u;  // instructions are word-aligned
    const rp::emu::Insn id = rp::emu::identify(word);
    const rp::emu::DecodedOp op = rp::emu::decode(word, pc);
    // (decode may refine identify's answer, e.g. a reserved-bit form decoded as its base
    // instruction, so the two are not compared: the property is that neither faults.)
    (void)rp::emu::ends_block(id);
    (void)op;
    const std::uint8_t bytes[4] = {std::uint8_t(word >> 24), std::uint8_t(word >> 16),
                                   std::uint8_t(word >> 8), std::uint8_t(word)};
    cs_insn* insn = nullptr;
    const std::size_t n = cs_disasm(handle, bytes, 4, pc, 1, &insn);
    if (n) cs_free(insn, n);
  }
  return 0;
}
