// Load and store instructions: D-form, indexed, update, byte-reversed, multiple, string,
// reservation (lwarx/stwcx.) and the cache-control instructions.
#include "emulator/isa/fp_bits.hpp"
#include "emulator/isa/sem_common.hpp"

namespace rp::emu {

using namespace sem;

namespace {

inline uint32_t ea_d(const Cpu& c, const DecodedOp& op) {
  return ra_or_zero(c, op) + op.imm;
}
inline uint32_t ea_x(const Cpu& c, const DecodedOp& op) {
  return ra_or_zero(c, op) + c.gpr[op.rb];
}
// Update forms use RA itself (RA = 0 is an invalid form; we simply use r0).
inline uint32_t ea_du(const Cpu& c, const DecodedOp& op) {
  return c.gpr[op.ra] + op.imm;
}
inline uint32_t ea_xu(const Cpu& c, const DecodedOp& op) {
  return c.gpr[op.ra] + c.gpr[op.rb];
}

inline uint32_t sext16(uint16_t v) {
  return static_cast<uint32_t>(static_cast<int16_t>(v));
}

constexpr uint32_t kCacheLine = 32;  // FACTS.md section 6: 32-byte L1 lines (dcbz size)

}  // namespace

// The loads and stores come in families of the same access with four addressing modes.
#define RP_LOAD_FAMILY(NAME, LOAD_EXPR)               \
  void exec_##NAME(Cpu& c, const DecodedOp& op) {     \
    const uint32_t ea = ea_d(c, op);                  \
    rt(c, op) = LOAD_EXPR;                            \
  }                                                   \
  void exec_##NAME##u(Cpu& c, const DecodedOp& op) {  \
    const uint32_t ea = ea_du(c, op);                 \
    rt(c, op) = LOAD_EXPR;                            \
    ra(c, op) = ea;                                   \
  }                                                   \
  void exec_##NAME##x(Cpu& c, const DecodedOp& op) {  \
    const uint32_t ea = ea_x(c, op);                  \
    rt(c, op) = LOAD_EXPR;                            \
  }                                                   \
  void exec_##NAME##ux(Cpu& c, const DecodedOp& op) { \
    const uint32_t ea = ea_xu(c, op);                 \
    rt(c, op) = LOAD_EXPR;                            \
    ra(c, op) = ea;                                   \
  }

RP_LOAD_FAMILY(lwz, c.mem->read32(ea))
RP_LOAD_FAMILY(lbz, c.mem->read8(ea))
RP_LOAD_FAMILY(lhz, c.mem->read16(ea))
RP_LOAD_FAMILY(lha, sext16(c.mem->read16(ea)))
#undef RP_LOAD_FAMILY

#define RP_STORE_FAMILY(NAME, STORE_STMT)             \
  void exec_##NAME(Cpu& c, const DecodedOp& op) {     \
    const uint32_t ea = ea_d(c, op);                  \
    STORE_STMT;                                       \
    c.note_store(ea);                                 \
  }                                                   \
  void exec_##NAME##u(Cpu& c, const DecodedOp& op) {  \
    const uint32_t ea = ea_du(c, op);                 \
    STORE_STMT;                                       \
    c.note_store(ea);                                 \
    ra(c, op) = ea;                                   \
  }                                                   \
  void exec_##NAME##x(Cpu& c, const DecodedOp& op) {  \
    const uint32_t ea = ea_x(c, op);                  \
    STORE_STMT;                                       \
    c.note_store(ea);                                 \
  }                                                   \
  void exec_##NAME##ux(Cpu& c, const DecodedOp& op) { \
    const uint32_t ea = ea_xu(c, op);                 \
    STORE_STMT;                                       \
    c.note_store(ea);                                 \
    ra(c, op) = ea;                                   \
  }

RP_STORE_FAMILY(stw, c.mem->write32(ea, rt(c, op)))
RP_STORE_FAMILY(stb, c.mem->write8(ea, static_cast<uint8_t>(rt(c, op))))
RP_STORE_FAMILY(sth, c.mem->write16(ea, static_cast<uint16_t>(rt(c, op))))
RP_STORE_FAMILY(stfd, c.mem->write64(ea, c.fpr[op.rt]))
RP_STORE_FAMILY(stfs, c.mem->write32(ea, double_to_single_bits(c.fpr[op.rt])))
#undef RP_STORE_FAMILY

#define RP_FLOAD_FAMILY(NAME, LOAD_EXPR)              \
  void exec_##NAME(Cpu& c, const DecodedOp& op) {     \
    c.fpr[op.rt] = LOAD_EXPR(ea_d(c, op));            \
  }                                                   \
  void exec_##NAME##u(Cpu& c, const DecodedOp& op) {  \
    const uint32_t ea = ea_du(c, op);                 \
    c.fpr[op.rt] = LOAD_EXPR(ea);                     \
    ra(c, op) = ea;                                   \
  }                                                   \
  void exec_##NAME##x(Cpu& c, const DecodedOp& op) {  \
    c.fpr[op.rt] = LOAD_EXPR(ea_x(c, op));            \
  }                                                   \
  void exec_##NAME##ux(Cpu& c, const DecodedOp& op) { \
    const uint32_t ea = ea_xu(c, op);                 \
    c.fpr[op.rt] = LOAD_EXPR(ea);                     \
    ra(c, op) = ea;                                   \
  }

#define RP_LFD(ea) c.mem->read64(ea)
#define RP_LFS(ea) single_to_double_bits(c.mem->read32(ea))
RP_FLOAD_FAMILY(lfd, RP_LFD)
RP_FLOAD_FAMILY(lfs, RP_LFS)
#undef RP_LFD
#undef RP_LFS
#undef RP_FLOAD_FAMILY

void exec_stfiwx(Cpu& c, const DecodedOp& op) {
  const uint32_t ea = ea_x(c, op);
  c.mem->write32(ea, static_cast<uint32_t>(c.fpr[op.rt]));
  c.note_store(ea);
}

// ---- byte-reversed: the bytes in guest memory are little-endian ---------------------------------
void exec_lwbrx(Cpu& c, const DecodedOp& op) {
  rt(c, op) = __builtin_bswap32(c.mem->read32(ea_x(c, op)));
}
void exec_lhbrx(Cpu& c, const DecodedOp& op) {
  rt(c, op) = __builtin_bswap16(c.mem->read16(ea_x(c, op)));
}
void exec_stwbrx(Cpu& c, const DecodedOp& op) {
  const uint32_t ea = ea_x(c, op);
  c.mem->write32(ea, __builtin_bswap32(rt(c, op)));
  c.note_store(ea);
}
void exec_sthbrx(Cpu& c, const DecodedOp& op) {
  const uint32_t ea = ea_x(c, op);
  c.mem->write16(ea, __builtin_bswap16(static_cast<uint16_t>(rt(c, op))));
  c.note_store(ea);
}

// ---- multiple and string -----------------------------------------------------------------------
void exec_lmw(Cpu& c, const DecodedOp& op) {
  uint32_t ea = ea_d(c, op);
  for (uint32_t r = op.rt; r < 32; ++r, ea += 4) c.gpr[r] = c.mem->read32(ea);
}
void exec_stmw(Cpu& c, const DecodedOp& op) {
  uint32_t ea = ea_d(c, op);
  for (uint32_t r = op.rt; r < 32; ++r, ea += 4) {
    c.mem->write32(ea, c.gpr[r]);
    c.note_store(ea);
  }
}

namespace {
// Load n bytes into RT, RT+1, ... (wrapping to r0), high byte first; the last register's unused
// low bytes become zero.
void load_string(Cpu& c, uint32_t first_reg, uint32_t ea, uint32_t n) {
  uint32_t reg = first_reg;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t shift = 24 - 8 * (i % 4);
    if (i % 4 == 0) c.gpr[reg] = 0;
    c.gpr[reg] |= uint32_t{c.mem->read8(ea + i)} << shift;
    if (i % 4 == 3) reg = (reg + 1) % 32;
  }
}
void store_string(Cpu& c, uint32_t first_reg, uint32_t ea, uint32_t n) {
  uint32_t reg = first_reg;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t shift = 24 - 8 * (i % 4);
    c.mem->write8(ea + i, static_cast<uint8_t>(c.gpr[reg] >> shift));
    c.note_store(ea + i);
    if (i % 4 == 3) reg = (reg + 1) % 32;
  }
}
}  // namespace

void exec_lswi(Cpu& c, const DecodedOp& op) {
  const uint32_t n = op.rb ? op.rb : 32;
  load_string(c, op.rt, ra_or_zero(c, op), n);
}
void exec_lswx(Cpu& c, const DecodedOp& op) {
  load_string(c, op.rt, ea_x(c, op), c.xer_byte_count);
}
void exec_stswi(Cpu& c, const DecodedOp& op) {
  const uint32_t n = op.rb ? op.rb : 32;
  store_string(c, op.rt, ra_or_zero(c, op), n);
}
void exec_stswx(Cpu& c, const DecodedOp& op) {
  store_string(c, op.rt, ea_x(c, op), c.xer_byte_count);
}

// ---- reservation -------------------------------------------------------------------------------
void exec_lwarx(Cpu& c, const DecodedOp& op) {
  const uint32_t ea = ea_x(c, op);
  c.reservation = true;
  c.reservation_addr = ea;
  rt(c, op) = c.mem->read32(ea);
}
// One hardware thread: the reservation is lost only by another stwcx. (or a context switch, which
// a single-threaded guest never observes).
void exec_stwcx_rc(Cpu& c, const DecodedOp& op) {
  const uint32_t ea = ea_x(c, op);
  const bool success = c.reservation && c.reservation_addr == ea;
  if (success) {
    c.mem->write32(ea, rt(c, op));
    c.note_store(ea);
  }
  c.reservation = false;
  c.cr = (c.cr & 0x0FFFFFFFu) | ((success ? kCrEq : 0) | c.xer_so) << 28;
}

// ---- cache control: only dcbz and icbi change architected state ---------------------------------
void exec_dcbz(Cpu& c, const DecodedOp& op) {
  const uint32_t line = ea_x(c, op) & ~(kCacheLine - 1);
  c.mem->fill(line, 0, kCacheLine);
  c.note_store(line);
  c.note_store(line + kCacheLine - 1);
}
void exec_icbi(Cpu& c, const DecodedOp&) {
  c.code_flush = true;
}
void exec_dcbst(Cpu&, const DecodedOp&) {}
void exec_dcbf(Cpu&, const DecodedOp&) {}
void exec_dcbt(Cpu&, const DecodedOp&) {}
void exec_dcbtst(Cpu&, const DecodedOp&) {}

}  // namespace rp::emu
