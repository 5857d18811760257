#include "emulator/isa/decode.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

#include "emulator/isa/semantics.hpp"

namespace rp::emu {

namespace {

constexpr InsnSpec kSpecs[] = {
#define X(id, mnem, primary, xo, form, opnd) \
  {Insn::id, mnem, primary, xo, Form::form, Operands::opnd},
#include "emulator/isa/insn_list.def"
#undef X
    {Insn::unimplemented, "(unimplemented)", 0, 0, Form::Primary, Operands::None},
};
static_assert(sizeof kSpecs / sizeof kSpecs[0] == kInsnCount, "one spec per Insn");

constexpr Handler kSemantics[] = {
#define X(id, mnem, primary, xo, form, opnd) exec_##id,
#include "emulator/isa/insn_list.def"
#undef X
    exec_unimplemented,
};
static_assert(sizeof kSemantics / sizeof kSemantics[0] == kInsnCount, "one handler per Insn");

// Dense decode tables: one per primary opcode, and a 1024-entry table for each extended opcode
// space (19, 31, 59, 63) indexed by the 10-bit XO field. The sparse spec list is expanded here;
// filling a slot twice is a bug in insn_list.def and aborts at start-up.
struct DecodeTables {
  std::array<Insn, 64> primary;
  std::array<std::array<Insn, 1024>, 64> extended;  // only rows 19, 31, 59, 63 are used
  std::array<bool, 64> has_extended{};

  DecodeTables() {
    primary.fill(Insn::unimplemented);
    for (auto& row : extended) row.fill(Insn::unimplemented);
    for (const InsnSpec& s : kSpecs) {
      if (s.id == Insn::unimplemented) continue;
      if (s.form == Form::Primary) {
        claim(primary[s.primary], s);
        continue;
      }
      has_extended[s.primary] = true;
      auto& row = extended[s.primary];
      switch (s.form) {
        case Form::X10:
          claim(row[s.xo], s);
          break;
        case Form::XO:  // the OE bit (IBM bit 21) is the top bit of the 10-bit field
          claim(row[s.xo], s);
          claim(row[s.xo | 0x200], s);
          break;
        case Form::A5:  // IBM bits 21-25 are the FRC operand, not opcode bits
          for (uint32_t frc = 0; frc < 32; ++frc) claim(row[(frc << 5) | s.xo], s);
          break;
        case Form::Primary:
          break;
      }
    }
  }

  static void claim(Insn& slot, const InsnSpec& s) {
    if (slot != Insn::unimplemented) {
      std::fprintf(stderr, "decode table: %s collides with %s (opcode %u/%u)\n", s.mnemonic,
                   kSpecs[static_cast<int>(slot)].mnemonic, s.primary, s.xo);
      std::abort();
    }
    slot = s.id;
  }
};

const DecodeTables& tables() {
  static const DecodeTables t;
  return t;
}

uint8_t gpr(uint32_t r) {
  return static_cast<uint8_t>(kGprBase + r);
}
uint8_t gpr_or_zero(uint32_t r) {
  return r == 0 ? uint8_t{kNoSource} : gpr(r);
}
uint8_t fpr(uint32_t r) {
  return static_cast<uint8_t>(kFprBase + r);
}
uint8_t crf(uint32_t f) {
  return static_cast<uint8_t>(kCrBase + f);
}

uint8_t spr_resource(uint32_t spr) {
  switch (spr) {
    case 1:
      return kXer;
    case 8:
      return kLr;
    case 9:
      return kCtr;
    default:
      return kNoSource;
  }
}

// Reads and writes of each operand shape, for the timing model's scoreboard.
OperandUse operand_use(Operands shape, InsnWord w) {
  OperandUse u;
  auto src = [&u](int i, uint8_t r) { u.src[i] = r; };
  auto dst = [&u](int i, uint8_t r) { u.dst[i] = r; };
  const uint32_t t = w.rt(), a = w.ra(), b = w.rb();
  switch (shape) {
    case Operands::TA0:
      src(0, gpr_or_zero(a));
      dst(0, gpr(t));
      break;
    case Operands::TA:
      src(0, gpr(a));
      dst(0, gpr(t));
      break;
    case Operands::TAB:
      src(0, gpr(a));
      src(1, gpr(b));
      dst(0, gpr(t));
      break;
    case Operands::AS:
      src(0, gpr(t));
      dst(0, gpr(a));
      break;
    case Operands::ASA:
      src(0, gpr(t));
      src(1, gpr(a));
      dst(0, gpr(a));
      break;
    case Operands::ASB:
      src(0, gpr(t));
      src(1, gpr(b));
      dst(0, gpr(a));
      break;
    case Operands::CrA:
      src(0, gpr(a));
      dst(0, crf(w.crfd()));
      break;
    case Operands::CrAB:
      src(0, gpr(a));
      src(1, gpr(b));
      dst(0, crf(w.crfd()));
      break;
    case Operands::TrapA:
      src(0, gpr(a));
      break;
    case Operands::TrapAB:
      src(0, gpr(a));
      src(1, gpr(b));
      break;
    case Operands::Mfcr:
      src(0, crf(0));
      dst(0, gpr(t));
      break;  // all fields: CR0 stands in
    case Operands::Mtcrf:
      src(0, gpr(t));
      dst(0, crf(0));
      break;
    case Operands::Mfspr:
      src(0, spr_resource(w.spr()));
      dst(0, gpr(t));
      break;
    case Operands::Mtspr: {
      src(0, gpr(t));
      const uint8_t r = spr_resource(w.spr());
      dst(0, r == kNoSource ? uint8_t{kNoDest} : r);
      break;
    }
    case Operands::Mcrxr:
      src(0, kXer);
      dst(0, crf(w.crfd()));
      dst(1, kXer);
      break;
    case Operands::LdD:
    case Operands::LdX:
      src(0, gpr_or_zero(a));
      if (shape == Operands::LdX) src(1, gpr(b));
      dst(0, gpr(t));
      break;
    case Operands::LdDU:
    case Operands::LdXU:
      src(0, gpr(a));
      if (shape == Operands::LdXU) src(1, gpr(b));
      dst(0, gpr(t));
      dst(1, gpr(a));
      break;
    case Operands::StD:
    case Operands::StX:
      src(0, gpr(t));
      src(1, gpr_or_zero(a));
      if (shape == Operands::StX) src(2, gpr(b));
      break;
    case Operands::StDU:
    case Operands::StXU:
      src(0, gpr(t));
      src(1, gpr(a));
      if (shape == Operands::StXU) src(2, gpr(b));
      dst(0, gpr(a));
      break;
    case Operands::Lmw:
    case Operands::LdString:
      src(0, gpr_or_zero(a));
      src(1, gpr(b));
      dst(0, gpr(t));
      break;
    case Operands::Stmw:
    case Operands::StString:
      src(0, gpr(t));
      src(1, gpr_or_zero(a));
      src(2, gpr(b));
      break;
    case Operands::CacheOp:
      src(0, gpr_or_zero(a));
      src(1, gpr(b));
      break;
    case Operands::FLdD:
    case Operands::FLdX:
      src(0, gpr_or_zero(a));
      if (shape == Operands::FLdX) src(1, gpr(b));
      dst(0, fpr(t));
      break;
    case Operands::FLdDU:
    case Operands::FLdXU:
      src(0, gpr(a));
      if (shape == Operands::FLdXU) src(1, gpr(b));
      dst(0, fpr(t));
      dst(1, gpr(a));
      break;
    case Operands::FStD:
    case Operands::FStX:
      src(0, fpr(t));
      src(1, gpr_or_zero(a));
      if (shape == Operands::FStX) src(2, gpr(b));
      break;
    case Operands::FStDU:
    case Operands::FStXU:
      src(0, fpr(t));
      src(1, gpr(a));
      if (shape == Operands::FStXU) src(2, gpr(b));
      dst(0, gpr(a));
      break;
    case Operands::Bc:
      src(0, crf(a >> 2));
      src(1, kCtr);
      dst(0, kCtr);
      break;
    case Operands::Bclr:
      src(0, crf(a >> 2));
      src(1, kLr);
      src(2, kCtr);
      dst(0, kCtr);
      break;
    case Operands::Bcctr:
      src(0, crf(a >> 2));
      src(1, kCtr);
      break;
    case Operands::Mcrf:
      src(0, crf(w.crfs()));
      dst(0, crf(w.crfd()));
      break;
    case Operands::CrLogic:
      src(0, crf(a >> 2));
      src(1, crf(b >> 2));
      src(2, crf(t >> 2));
      dst(0, crf(t >> 2));
      break;
    case Operands::FTAB:
      src(0, fpr(a));
      src(1, fpr(b));
      dst(0, fpr(t));
      break;
    case Operands::FTB:
      src(0, fpr(b));
      dst(0, fpr(t));
      break;
    case Operands::FTAC:
      src(0, fpr(a));
      src(1, fpr(w.rc_field()));
      dst(0, fpr(t));
      break;
    case Operands::FTACB:
      src(0, fpr(a));
      src(1, fpr(w.rc_field()));
      src(2, fpr(b));
      dst(0, fpr(t));
      break;
    case Operands::FCmp:
      src(0, fpr(a));
      src(1, fpr(b));
      dst(0, crf(w.crfd()));
      break;
    case Operands::Fpscr:
      src(0, kFpscr);
      dst(0, kFpscr);
      break;
    case Operands::Mcrfs:
      src(0, kFpscr);
      dst(0, crf(w.crfd()));
      dst(1, kFpscr);
      break;
    case Operands::Mffs:
      src(0, kFpscr);
      dst(0, fpr(t));
      break;
    case Operands::Mtfsf:
      src(0, fpr(b));
      dst(0, kFpscr);
      break;
    case Operands::None:
    case Operands::Sc:
    case Operands::Branch:
      break;
  }
  return u;
}

// Branch-and-link and the record forms also write LR / CR0 / CR1; carrying forms touch XER.
void add_implicit_uses(Insn id, InsnWord w, OperandUse& u) {
  const Operands shape = spec(id).operands;
  const bool is_branch = shape == Operands::Bc || shape == Operands::Branch ||
                         shape == Operands::Bclr || shape == Operands::Bcctr;
  if (is_branch) {
    if (w.lk()) u.dst[1] = kLr;
    return;
  }
  const bool is_fp_arith = shape == Operands::FTAB || shape == Operands::FTB ||
                           shape == Operands::FTAC || shape == Operands::FTACB;
  // In primary-opcode forms bit 31 is immediate data, except for the M-form rotates.
  const bool rc_bit_is_rc = spec(id).form != Form::Primary || id == Insn::rlwinm ||
                            id == Insn::rlwimi || id == Insn::rlwnm;
  const bool record = (rc_bit_is_rc && w.rc()) || id == Insn::andi_rc || id == Insn::andis_rc ||
                      id == Insn::addic_rc || id == Insn::stwcx_rc;
  const bool integer_record_capable = shape == Operands::TA || shape == Operands::TAB ||
                                      shape == Operands::AS || shape == Operands::ASA ||
                                      shape == Operands::ASB || id == Insn::stwcx_rc;
  if (record && (integer_record_capable || is_fp_arith) && u.dst[1] == kNoDest) {
    u.dst[1] = crf(is_fp_arith ? 1 : 0);
  }
}

uint32_t precomputed_immediate(Insn id, InsnWord w, uint32_t pc) {
  switch (id) {
    case Insn::addis:
    case Insn::oris:
    case Insn::xoris:
    case Insn::andis_rc:
      return w.uimm() << 16;
    case Insn::ori:
    case Insn::xori:
    case Insn::andi_rc:
    case Insn::cmpli:
      return w.uimm();
    case Insn::rlwinm:
    case Insn::rlwimi:
    case Insn::rlwnm:
      return rotate_mask(w.rc_field(), w.me());
    case Insn::b:
      return (w.aa() ? 0 : pc) + static_cast<uint32_t>(w.li());
    case Insn::bc:
      return (w.aa() ? 0 : pc) + static_cast<uint32_t>(w.bd());
    default:
      return static_cast<uint32_t>(w.simm());
  }
}

// mfspr/mtspr/mftb reach only the user SPRs we model (XER, LR, CTR, time base, PVR, the
// performance monitor's read-only user copies 936-942); any other SPR number is decoded as
// unimplemented so that the stop is precise.
bool spr_supported(Insn id, InsnWord w) {
  const uint32_t n = w.spr();
  switch (id) {
    case Insn::mfspr:
      return n == 1 || n == 8 || n == 9 || n == 268 || n == 269 || n == 287 ||
             (n >= 936 && n <= 942);
    case Insn::mtspr:
      return n == 1 || n == 8 || n == 9;
    case Insn::mftb:
      return n == 268 || n == 269;
    default:
      return true;
  }
}

}  // namespace

const InsnSpec& spec(Insn id) {
  return kSpecs[static_cast<int>(id)];
}
const char* mnemonic(Insn id) {
  return spec(id).mnemonic;
}

Insn identify(uint32_t word) {
  const DecodeTables& t = tables();
  const InsnWord w{word};
  const uint32_t op = w.opcd();
  if (!t.has_extended[op]) return t.primary[op];
  return t.extended[op][w.xo10()];
}

Handler semantics(Insn id) {
  return kSemantics[static_cast<int>(id)];
}

bool ends_block(Insn id) {
  switch (id) {
    case Insn::b:
    case Insn::bc:
    case Insn::bclr:
    case Insn::bcctr:
    case Insn::sc:
    case Insn::tw:
    case Insn::twi:
    case Insn::icbi:
    case Insn::unimplemented:
      return true;
    default:
      return false;
  }
}

DecodedOp decode(uint32_t word, uint32_t pc) {
  DecodedOp op;
  op.w = InsnWord{word};
  op.pc = pc;
  op.rt = static_cast<uint8_t>(op.w.rt());
  op.ra = static_cast<uint8_t>(op.w.ra());
  op.rb = static_cast<uint8_t>(op.w.rb());
  op.ra0 = op.ra ? op.ra : static_cast<uint8_t>(Cpu::kZeroGpr);
  op.id = identify(word);
  if (!spr_supported(op.id, op.w)) op.id = Insn::unimplemented;
  const bool fixed_bo = op.id == Insn::bc || op.id == Insn::bclr;
  op.exec = fixed_bo ? bc_handler(op.id, op.rt, op.w.lk()) : semantics(op.id);
  op.thread = threaded_semantics(op.id);
  op.imm = precomputed_immediate(op.id, op.w, pc);
  const bool indexed = op.w.opcd() == 31;  // X-forms: no immediate, RB indexes (but lswi, stswi)
  if (indexed) op.imm = 0;
  op.xb = indexed && op.id != Insn::lswi && op.id != Insn::stswi ? op.rb : uint8_t{Cpu::kZeroGpr};
  op.use = operand_use(spec(op.id).operands, op.w);
  add_implicit_uses(op.id, op.w, op.use);
  return op;
}

bool is_750_user_instruction(uint32_t word) {
  const InsnWord w{word};
  if (w.opcd() != 31) return false;
  constexpr uint32_t kEciwx = 310, kEcowx = 438, kMfspr = 339;
  constexpr uint32_t kUmmcr0 = 936, kUpmc4 = 942;  // 750 user manual: user-level PM registers
  const uint32_t xo = w.xo10();
  return xo == kEciwx || xo == kEcowx || (xo == kMfspr && w.spr() >= kUmmcr0 && w.spr() <= kUpmc4);
}

}  // namespace rp::emu
