#pragma once
// Instruction identities and their static description (see insn_list.def).
#include <cstdint>

namespace rp::emu {

enum class Insn : uint16_t {
#define X(id, mnem, primary, xo, form, opnd) id,
#include "emulator/isa/insn_list.def"
#undef X
  unimplemented,  // the decoder's answer for every word not in the list
  count
};
constexpr int kInsnCount = static_cast<int>(Insn::count);

enum class Form : uint8_t { Primary, X10, XO, A5 };

// Operand shapes: what the timing scoreboard needs to know about register reads and writes.
enum class Operands : uint8_t {
  None,
  TA0,
  TA,
  TAB,
  AS,
  ASA,
  ASB,
  CrA,
  CrAB,
  TrapA,
  TrapAB,
  Mfcr,
  Mtcrf,
  Mfspr,
  Mtspr,
  Mcrxr,
  LdD,
  LdDU,
  LdX,
  LdXU,
  StD,
  StDU,
  StX,
  StXU,
  Lmw,
  Stmw,
  LdString,
  StString,
  CacheOp,
  FLdD,
  FLdDU,
  FLdX,
  FLdXU,
  FStD,
  FStDU,
  FStX,
  FStXU,
  Bc,
  Sc,
  Branch,
  Bclr,
  Bcctr,
  Mcrf,
  CrLogic,
  FTAB,
  FTB,
  FTAC,
  FTACB,
  FCmp,
  Fpscr,
  Mcrfs,
  Mffs,
  Mtfsf,
};

struct InsnSpec {
  Insn id;
  const char* mnemonic;
  uint8_t primary;
  uint16_t xo;
  Form form;
  Operands operands;
};

// The specs in insn_list.def order, indexed by Insn.
const InsnSpec& spec(Insn id);
const char* mnemonic(Insn id);

}  // namespace rp::emu
