// Floating-point arithmetic, conversion, compare, move and FPSCR instructions.
#include <cfloat>
#include <cmath>
#include <cstring>

#include "emulator/isa/fpu.hpp"
#include "emulator/isa/sem_common.hpp"

namespace rp::emu {

using namespace sem;
namespace fs = fpscr;

namespace {

constexpr uint64_t kQuietBit = 1ull << 51;
constexpr uint64_t kDefaultNaN = 0x7FF8000000000000ull;  // positive quiet NaN (Book I)

inline uint64_t bits_of(double d) {
  uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}
inline double double_of(uint64_t b) {
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}
inline bool is_nan_bits(uint64_t b) {
  return (b & 0x7FFFFFFFFFFFFFFFull) > 0x7FF0000000000000ull;
}
inline bool is_snan_bits(uint64_t b) {
  return is_nan_bits(b) && !(b & kQuietBit);
}

inline uint32_t fra(const DecodedOp& op) {
  return op.ra;
}
inline uint32_t frb(const DecodedOp& op) {
  return op.rb;
}
inline uint32_t frc(const DecodedOp& op) {
  return op.w.rc_field();
}
inline uint32_t frt(const DecodedOp& op) {
  return op.rt;
}

// Which invalid-operation cause an operation can have when no operand is a NaN.
enum class Kind { Add, Sub, Mul, Div, MulAdd, MulSub, Round };

// The slow path for a NaN result: the architected NaN (first NaN operand in A, B, C order,
// quieted, else the default NaN) and the invalid-operation bits.
uint64_t nan_result(Cpu& c, Kind kind, uint64_t a, uint64_t b, uint64_t cc, int n_operands) {
  const uint64_t ops[3] = {a, b, cc};
  uint32_t causes = 0;
  for (int i = 0; i < n_operands; ++i) {
    if (is_snan_bits(ops[i])) causes |= fs::VXSNAN;
  }
  // Fused forms: infinity x 0 is invalid even when the addend is a quiet NaN (the choice IEEE
  // 754-2008 leaves to the implementation; qemu-ppc makes it too).
  if (kind == Kind::MulAdd || kind == Kind::MulSub) {
    const double fa = double_of(a), fc = double_of(cc);
    if ((std::isinf(fa) && fc == 0) || (fa == 0 && std::isinf(fc))) causes |= fs::VXIMZ;
  }
  for (int i = 0; i < n_operands; ++i) {
    if (is_nan_bits(ops[i])) {
      fs::raise(c, causes);
      return ops[i] | kQuietBit;
    }
  }
  const double da = double_of(a);
  switch (kind) {
    case Kind::Add:
    case Kind::Sub:
      causes |= fs::VXISI;
      break;
    case Kind::Mul:
      causes |= fs::VXIMZ;
      break;
    case Kind::Div:
      causes |= (std::isinf(da) ? fs::VXIDI : fs::VXZDZ);
      break;
    case Kind::MulAdd:
    case Kind::MulSub:
      if (!(causes & fs::VXIMZ)) causes |= fs::VXISI;
      break;
    case Kind::Round:
      break;
  }

  fs::raise(c, causes);
  return kDefaultNaN;
}

// A NaN rounded to single precision keeps the sign and the top 23 fraction bits.
inline uint64_t nan_to_single_precision(uint64_t b) {
  return b & ~((1ull << 29) - 1);
}

inline void write_double(Cpu& c, const DecodedOp& op, double r) {
  c.fpr[frt(op)] = bits_of(r);
  if (op.w.rc()) {
    fs::fold_host_flags(c);
    c.set_cr_field(1, c.fpscr >> 28);
  }
}

// Double-precision result: host arithmetic, NaN fix-up on the (rare) slow path.
inline void finish_double(Cpu& c, const DecodedOp& op, double r, Kind kind, uint64_t a, uint64_t b,
                          uint64_t cc, int n) {
  if (__builtin_expect(std::isnan(r), 0)) r = double_of(nan_result(c, kind, a, b, cc, n));
  write_double(c, op, r);
}

// Single-precision result: a double intermediate rounded once more to single. For +, -, *, / of
// single-precision inputs the double intermediate makes the two roundings equal to one
// (53 >= 2*24 + 2); otherwise (fused forms, or operands that are not single values) the caller
// computes the intermediate with round_to_odd(), which makes the second rounding exact too.
// The negative fused forms round, then negate (Book I: "fmadds, then negate the result").
inline void finish_single(Cpu& c, const DecodedOp& op, double r, Kind kind, uint64_t a, uint64_t b,
                          uint64_t cc, int n, bool negate = false) {
  if (__builtin_expect(std::isnan(r), 0)) {
    write_double(c, op, double_of(nan_to_single_precision(nan_result(c, kind, a, b, cc, n))));
    return;
  }
  const double v = static_cast<double>(static_cast<float>(r));
  // PowerPC detects underflow before rounding, the host after: a result that rounded up to the
  // smallest normal single was tiny for the guest (r is exact or rounded to odd, so the compare
  // is exact).
  if (__builtin_expect(std::fabs(v) == static_cast<double>(FLT_MIN), 0) &&
      std::fabs(r) < static_cast<double>(FLT_MIN)) {
    fs::raise(c, fs::UX | fs::XX);
  }
  write_double(c, op, negate ? -v : v);
}

// The same for double results that came out as the smallest normal double: recompute truncated
// to see whether the exact result was below it.
template <typename Op>
inline void underflow_before_rounding(Cpu& c, double r, Op operation) {
  if (__builtin_expect(std::fabs(r) != DBL_MIN, 1)) return;
  const uint32_t csr = _mm_getcsr();
  _mm_setcsr((csr & ~(fs::kMxFlags | fs::kMxRoundMask)) | (3u << fs::kMxRoundShift));
  double t = operation();
  __asm__ volatile("" : "+x"(t));
  const uint32_t flags = _mm_getcsr() & fs::kMxFlags;
  _mm_setcsr(csr);
  if ((flags & fs::kMxPe) && std::fabs(t) < DBL_MIN) fs::raise(c, fs::UX | fs::XX);
}

// A double holds a single-precision value exactly: no fraction bits below single's, exponent in
// single's normal range (or zero / infinity / NaN). Single denormals take the exact slow path.
inline bool is_single_value(uint64_t b) {
  const uint32_t exp = (b >> 52) & 0x7FF;
  if ((b & 0x1FFFFFFFull) != 0) return false;
  return (exp >= 897 && exp <= 1150) || exp == 0x7FF || (b << 1) == 0;
}

// The operation's exact result rounded to double "to odd": truncate (round toward zero), and if
// anything was lost set the lowest bit. Rounding that to single then gives the correctly rounded
// single result in every rounding mode (53 >= 24 + 2). The guest's sticky flags survive: only
// divide-by-zero is carried over from the truncated operation, the final conversion to single
// raises the rest itself.
template <typename Op>
inline double round_to_odd(Op operation) {
  const uint32_t csr = _mm_getcsr();
  _mm_setcsr((csr & ~(fs::kMxFlags | fs::kMxRoundMask)) | (3u << fs::kMxRoundShift));
  double r = operation();
  __asm__ volatile("" : "+x"(r));  // keep the operation between the two MXCSR writes
  const uint32_t flags = _mm_getcsr() & fs::kMxFlags;
  _mm_setcsr(csr | (flags & fs::kMxZe));
  if ((flags & fs::kMxPe) && !std::isnan(r)) r = double_of(bits_of(r) | 1);
  return r;
}

struct Abc {
  uint64_t a, b, c;
  double da, db, dc;
};
inline Abc operands(const Cpu& c, const DecodedOp& op) {
  const uint64_t a = c.fpr[fra(op)], b = c.fpr[frb(op)], cc = c.fpr[frc(op)];
  return {a, b, cc, double_of(a), double_of(b), double_of(cc)};
}

}  // namespace

// ---- arithmetic --------------------------------------------------------------------------------
#define RP_FP_BINARY(NAME, EXPR, KIND, SECOND)                         \
  void exec_##NAME(Cpu& c, const DecodedOp& op) {                      \
    const Abc o = operands(c, op);                                     \
    const double r = EXPR;                                             \
    underflow_before_rounding(c, r, [&] { return EXPR; });             \
    finish_double(c, op, r, Kind::KIND, o.a, o.SECOND, 0, 2);          \
  }                                                                    \
  void exec_##NAME##s(Cpu& c, const DecodedOp& op) {                   \
    const Abc o = operands(c, op);                                     \
    const double r = is_single_value(o.a) && is_single_value(o.SECOND) \
                         ? (EXPR)                                      \
                         : round_to_odd([&] { return EXPR; });         \
    finish_single(c, op, r, Kind::KIND, o.a, o.SECOND, 0, 2);          \
  }
RP_FP_BINARY(fadd, o.da + o.db, Add, b)
RP_FP_BINARY(fsub, o.da - o.db, Sub, b)
RP_FP_BINARY(fmul, o.da* o.dc, Mul, c)
RP_FP_BINARY(fdiv, o.da / o.db, Div, b)
#undef RP_FP_BINARY

// Fused multiply-add: one rounding of A*C +- B (std::fma). The negative forms negate the result
// except that NaN results keep their sign (Book I).
#define RP_FP_FUSED(NAME, EXPR, KIND, NEGATE)                      \
  void exec_##NAME(Cpu& c, const DecodedOp& op) {                  \
    const Abc o = operands(c, op);                                 \
    double r = EXPR;                                               \
    underflow_before_rounding(c, r, [&] { return EXPR; });         \
    if (NEGATE && !std::isnan(r)) r = -r;                          \
    finish_double(c, op, r, Kind::KIND, o.a, o.b, o.c, 3);         \
  }                                                                \
  void exec_##NAME##s(Cpu& c, const DecodedOp& op) {               \
    const Abc o = operands(c, op);                                 \
    const double r = round_to_odd([&] { return EXPR; });           \
    finish_single(c, op, r, Kind::KIND, o.a, o.b, o.c, 3, NEGATE); \
  }
RP_FP_FUSED(fmadd, std::fma(o.da, o.dc, o.db), MulAdd, false)
RP_FP_FUSED(fmsub, std::fma(o.da, o.dc, -o.db), MulSub, false)
RP_FP_FUSED(fnmadd, std::fma(o.da, o.dc, o.db), MulAdd, true)
RP_FP_FUSED(fnmsub, std::fma(o.da, o.dc, -o.db), MulSub, true)
#undef RP_FP_FUSED

// The 750's fres/frsqrte are estimates; we return the correctly rounded reciprocal (what qemu-ppc
// returns too), so programs compare exactly. GCC emits these only under -ffast-math.
void exec_fres(Cpu& c, const DecodedOp& op) {
  const Abc o = operands(c, op);
  finish_single(c, op, 1.0 / o.db, Kind::Div, o.b, 0, 0, 1);
}
void exec_frsqrte(Cpu& c, const DecodedOp& op) {
  const Abc o = operands(c, op);
  if (o.db < 0) {
    fs::raise(c, fs::VXSQRT);
    write_double(c, op, double_of(kDefaultNaN));
    return;
  }
  finish_double(c, op, 1.0 / std::sqrt(o.db), Kind::Round, o.b, 0, 0, 1);
}

void exec_frsp(Cpu& c, const DecodedOp& op) {
  const Abc o = operands(c, op);
  finish_single(c, op, o.db, Kind::Round, o.b, 0, 0, 1);
}

void exec_fsel(Cpu& c, const DecodedOp& op) {
  const Abc o = operands(c, op);
  write_double(c, op, (o.da >= 0.0 && !std::isnan(o.da)) ? o.dc : o.db);
}

// ---- sign and move: pure bit operations, no exceptions -----------------------------------------
constexpr uint64_t kSign = 1ull << 63;
void exec_fmr(Cpu& c, const DecodedOp& op) {
  write_double(c, op, double_of(c.fpr[frb(op)]));
}
void exec_fneg(Cpu& c, const DecodedOp& op) {
  write_double(c, op, double_of(c.fpr[frb(op)] ^ kSign));
}
void exec_fabs(Cpu& c, const DecodedOp& op) {
  write_double(c, op, double_of(c.fpr[frb(op)] & ~kSign));
}
void exec_fnabs(Cpu& c, const DecodedOp& op) {
  write_double(c, op, double_of(c.fpr[frb(op)] | kSign));
}

// ---- conversion to integer ---------------------------------------------------------------------
namespace {
// fctiw(z): the 32-bit result goes to the low word; the high word is undefined in the architecture
// (some cores leave 0xFFF80000 there). We fill it as qemu-ppc 7.2 does, so that a program storing
// the whole register with stfd compares equal: the result sign-extended, except that a NaN operand
// gives 0x00000000_80000000.
inline uint64_t fctiw_register(int32_t result, bool from_nan) {
  if (from_nan) return 0x80000000ull;
  return static_cast<uint64_t>(static_cast<int64_t>(result));
}

// Truncation toward zero by clearing the fraction bits: the host's trunc() may raise its inexact
// flag (x86 roundsd without precision suppression), which would leak into the guest's XX.
double truncate_quietly(double d) {
  uint64_t b = bits_of(d);
  const int exp = static_cast<int>((b >> 52) & 0x7FF) - 1023;
  if (exp >= 52) return d;                          // already an integer (or inf / NaN)
  if (exp < 0) return double_of(b & (1ull << 63));  // |d| < 1: signed zero
  b &= ~((1ull << (52 - exp)) - 1);
  return double_of(b);
}

void convert_to_int32(Cpu& c, const DecodedOp& op, bool toward_zero) {
  const uint64_t b = c.fpr[frb(op)];
  const double d = double_of(b);
  int32_t result;
  if (std::isnan(d)) {
    fs::raise(c, fs::VXCVI | (is_snan_bits(b) ? fs::VXSNAN : 0));
    result = INT32_MIN;
  } else {
    const double r = toward_zero ? truncate_quietly(d) : std::nearbyint(d);
    if (r > 2147483647.0) {
      fs::raise(c, fs::VXCVI);
      result = INT32_MAX;
    } else if (r < -2147483648.0) {
      fs::raise(c, fs::VXCVI);
      result = INT32_MIN;
    } else {
      result = static_cast<int32_t>(r);
      if (r != d) fs::raise(c, fs::XX);
    }
  }
  c.fpr[frt(op)] = fctiw_register(result, std::isnan(d));
  if (op.w.rc()) {
    fs::fold_host_flags(c);
    c.set_cr_field(1, c.fpscr >> 28);
  }
}
}  // namespace

void exec_fctiw(Cpu& c, const DecodedOp& op) {
  convert_to_int32(c, op, false);
}
void exec_fctiwz(Cpu& c, const DecodedOp& op) {
  convert_to_int32(c, op, true);
}

// ---- compare -----------------------------------------------------------------------------------
namespace {
void compare(Cpu& c, const DecodedOp& op, bool ordered) {
  const Abc o = operands(c, op);
  uint32_t field;
  if (std::isnan(o.da) || std::isnan(o.db)) {
    field = kCrSo;  // "unordered" is the fourth bit
    const bool snan = is_snan_bits(o.a) || is_snan_bits(o.b);
    uint32_t causes = snan ? fs::VXSNAN : 0;
    // fcmpo: VXVC for a QNaN, and for an SNaN when invalid-operation traps are disabled.
    if (ordered && (!snan || !(c.fpscr & fs::VE))) causes |= fs::VXVC;
    if (causes) fs::raise(c, causes);
  } else {
    field = o.da < o.db ? kCrLt : o.da > o.db ? kCrGt : kCrEq;
  }
  c.set_cr_field(op.w.crfd(), field);
  c.fpscr = (c.fpscr & ~fs::FPCC) | (field << 12);
}
}  // namespace

void exec_fcmpu(Cpu& c, const DecodedOp& op) {
  compare(c, op, false);
}
void exec_fcmpo(Cpu& c, const DecodedOp& op) {
  compare(c, op, true);
}

// ---- FPSCR moves -------------------------------------------------------------------------------
namespace {
// Writes to the FPSCR cannot set FEX and VX directly: they are recomputed from the other bits.
void write_fpscr(Cpu& c, uint32_t value) {
  const uint32_t old_value = c.fpscr;
  uint32_t v = value & ~(fs::FEX | fs::VX);
  // FX is written explicitly by these instructions, so only the summaries are recomputed.
  v = fs::with_summaries(old_value | fs::kStickyExceptions, v);
  c.fpscr = (v & ~fs::FX) | (value & fs::FX);
  fs::load_rounding_mode(c);
}
}  // namespace

// mffs; also mffscrn/mffscrni (same opcode, other reserved bits), which a 750 executes as mffs
// (FACTS.md section 7). The high word of FRT is undefined; we write zero.
void exec_mffs(Cpu& c, const DecodedOp& op) {
  // The host's flags are raised but left set (no MXCSR load): raising them again later changes
  // nothing while the FPSCR keeps their bits, and every instruction that can clear those bits
  // (mtfs*, mcrfs) clears the host's flags too.
  fs::raise_host_flags(c, _mm_getcsr());
  c.fpr[frt(op)] = c.fpscr;
  if (op.w.rc()) c.set_cr_field(1, c.fpscr >> 28);
}

void exec_mtfsf(Cpu& c, const DecodedOp& op) {
  fs::raise_host_flags(c, _mm_getcsr());  // cleared by write_fpscr
  uint32_t mask = 0;
  for (int f = 0; f < 8; ++f) {
    if (op.w.fm() & (0x80u >> f)) mask |= 0xF0000000u >> (4 * f);
  }
  const uint32_t value = static_cast<uint32_t>(c.fpr[frb(op)]);
  write_fpscr(c, (c.fpscr & ~mask) | (value & mask));
  if (op.w.rc()) c.set_cr_field(1, c.fpscr >> 28);
}

void exec_mtfsfi(Cpu& c, const DecodedOp& op) {
  fs::raise_host_flags(c, _mm_getcsr());  // cleared by write_fpscr
  const int shift = 28 - 4 * static_cast<int>(op.w.crfd());
  write_fpscr(c, (c.fpscr & ~(0xFu << shift)) | (op.w.u_imm() << shift));
  if (op.w.rc()) c.set_cr_field(1, c.fpscr >> 28);
}

void exec_mtfsb0(Cpu& c, const DecodedOp& op) {
  fs::raise_host_flags(c, _mm_getcsr());  // cleared by write_fpscr
  write_fpscr(c, c.fpscr & ~(1u << (31 - op.rt)));
  if (op.w.rc()) c.set_cr_field(1, c.fpscr >> 28);
}

void exec_mtfsb1(Cpu& c, const DecodedOp& op) {
  fs::raise_host_flags(c, _mm_getcsr());  // cleared by write_fpscr
  const uint32_t bit = 1u << (31 - op.rt);
  write_fpscr(c, c.fpscr | bit | ((bit & fs::kStickyExceptions) ? fs::FX : 0));
  if (op.w.rc()) c.set_cr_field(1, c.fpscr >> 28);
}

// mcrfs: copy an FPSCR field to a CR field and clear the exception bits copied.
void exec_mcrfs(Cpu& c, const DecodedOp& op) {
  fs::fold_host_flags(c);
  const int shift = 28 - 4 * static_cast<int>(op.w.crfs());
  c.set_cr_field(op.w.crfd(), (c.fpscr >> shift) & 0xF);
  const uint32_t clearable = (0xFu << shift) & (fs::FX | fs::OX | fs::kStickyExceptions);
  const uint32_t v = fs::with_summaries(~0u, c.fpscr & ~clearable);
  c.fpscr = (v & ~fs::FX) | (c.fpscr & ~clearable & fs::FX);
}

}  // namespace rp::emu
