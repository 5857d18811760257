// THE timing table. Each row cites FACTS.md section 6 ("F6") or says "assumption" (A) where the
// sources are silent; docs/timing-model.md reproduces this table. Keyed by Insn, so the decoder
// and the semantics never see these numbers.
#include "emulator/timing/latency_table.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

namespace rp::emu::timing {

namespace {

using B = Behaviour;
using U = Unit;

struct Row {
  Insn id;
  InsnTiming t;
};

// Shorthands for the common classes.
constexpr InsnTiming kInt{U::AnyIU, 1, 1, B::Plain};  // F6: add/logic/shift/rotate/cmp 1
constexpr InsnTiming kMul{U::IU1, 5, 5,
                          B::MulByOperandSize};       // F6: 2-5 (2-6 mulhwu); not pipelined (A)
constexpr InsnTiming kDiv{U::IU1, 19, 19, B::Plain};  // F6: divw/divwu 19, not pipelined
constexpr InsnTiming kLoad{U::LSU, 2, 1, B::Load};    // F6: 2 load-use, 1 per clock
constexpr InsnTiming kLoadU{U::LSU, 2, 1, B::LoadUpdate};
constexpr InsnTiming kStore{U::LSU, 1, 1, B::Store};  // A: stores retire into the queue
constexpr InsnTiming kStoreU{U::LSU, 1, 1, B::StoreUpdate};
constexpr InsnTiming kCacheHint{U::LSU, 1, 1, B::Plain};    // A: dcbt/dcbst/dcbf/icbi
constexpr InsnTiming kCr{U::SRU, 1, 1, B::Plain};           // A: CR logical in the SRU
constexpr InsnTiming kSync{U::SRU, 2, 2, B::Serialising};   // A
constexpr InsnTiming kBranch{U::BPU, 1, 1, B::Branch};      // F6: BPU, folded
constexpr InsnTiming kFpSingle{U::FPU, 3, 1, B::Plain};     // F6: single add/mul/madd 3, pipelined
constexpr InsnTiming kFpDoubleAdd{U::FPU, 3, 1, B::Plain};  // A: double add like single add
constexpr InsnTiming kFpDoubleMul{U::FPU, 4, 2, B::Plain};  // F6: double fmul/fmadd 4, repeat 2
constexpr InsnTiming kFpMove{U::FPU, 3, 1, B::Plain};       // F6: fabs/fneg/fmr, frsp, fctiw(z) 3
constexpr InsnTiming kFpscr{U::FPU, 3, 3, B::Serialising};  // A: FPSCR moves serialise the FPU

constexpr Row kRows[] = {
    // integer
    {Insn::addi, kInt},
    {Insn::addis, kInt},
    {Insn::addic, kInt},
    {Insn::addic_rc, kInt},
    {Insn::subfic, kInt},
    {Insn::add, kInt},
    {Insn::addc, kInt},
    {Insn::adde, kInt},
    {Insn::addze, kInt},
    {Insn::addme, kInt},
    {Insn::subf, kInt},
    {Insn::subfc, kInt},
    {Insn::subfe, kInt},
    {Insn::subfze, kInt},
    {Insn::subfme, kInt},
    {Insn::neg, kInt},
    {Insn::ori, kInt},
    {Insn::oris, kInt},
    {Insn::xori, kInt},
    {Insn::xoris, kInt},
    {Insn::andi_rc, kInt},
    {Insn::andis_rc, kInt},
    {Insn::and_, kInt},
    {Insn::andc, kInt},
    {Insn::or_, kInt},
    {Insn::orc, kInt},
    {Insn::xor_, kInt},
    {Insn::nand, kInt},
    {Insn::nor, kInt},
    {Insn::eqv, kInt},
    {Insn::extsb, kInt},
    {Insn::extsh, kInt},
    {Insn::cntlzw, kInt},
    {Insn::rlwinm, kInt},
    {Insn::rlwnm, kInt},
    {Insn::rlwimi, kInt},
    {Insn::slw, kInt},
    {Insn::srw, kInt},
    {Insn::sraw, kInt},
    {Insn::srawi, kInt},
    {Insn::cmpi, kInt},
    {Insn::cmp, kInt},
    {Insn::cmpli, kInt},
    {Insn::cmpl, kInt},
    {Insn::twi, kInt},
    {Insn::tw, kInt},
    {Insn::mulli, {U::IU1, 3, 1, B::Plain}},  // F6: mulli 3; pipelined (A)
    {Insn::mullw, kMul},
    {Insn::mulhw, kMul},
    {Insn::mulhwu, kMul},
    {Insn::divw, kDiv},
    {Insn::divwu, kDiv},
    // load / store
    {Insn::lwz, kLoad},
    {Insn::lbz, kLoad},
    {Insn::lhz, kLoad},
    {Insn::lha, kLoad},
    {Insn::lwzx, kLoad},
    {Insn::lbzx, kLoad},
    {Insn::lhzx, kLoad},
    {Insn::lhax, kLoad},
    {Insn::lwbrx, kLoad},
    {Insn::lhbrx, kLoad},  // F6: byte-reversed like the others
    {Insn::lwzu, kLoadU},
    {Insn::lbzu, kLoadU},
    {Insn::lhzu, kLoadU},
    {Insn::lhau, kLoadU},
    {Insn::lwzux, kLoadU},
    {Insn::lbzux, kLoadU},
    {Insn::lhzux, kLoadU},
    {Insn::lhaux, kLoadU},
    {Insn::lfs, kLoad},
    {Insn::lfd, kLoad},
    {Insn::lfsx, kLoad},
    {Insn::lfdx, kLoad},
    {Insn::lfsu, kLoadU},
    {Insn::lfdu, kLoadU},
    {Insn::lfsux, kLoadU},
    {Insn::lfdux, kLoadU},
    {Insn::stw, kStore},
    {Insn::stb, kStore},
    {Insn::sth, kStore},
    {Insn::stwx, kStore},
    {Insn::stbx, kStore},
    {Insn::sthx, kStore},
    {Insn::stwbrx, kStore},
    {Insn::sthbrx, kStore},
    {Insn::stfs, kStore},
    {Insn::stfd, kStore},
    {Insn::stfsx, kStore},
    {Insn::stfdx, kStore},
    {Insn::stfiwx, kStore},
    {Insn::stwu, kStoreU},
    {Insn::stbu, kStoreU},
    {Insn::sthu, kStoreU},
    {Insn::stwux, kStoreU},
    {Insn::stbux, kStoreU},
    {Insn::sthux, kStoreU},
    {Insn::stfsu, kStoreU},
    {Insn::stfdu, kStoreU},
    {Insn::stfsux, kStoreU},
    {Insn::stfdux, kStoreU},
    {Insn::lwarx, {U::LSU, 3, 1, B::Load}},        // F6: lwarx 3
    {Insn::stwcx_rc, {U::LSU, 8, 8, B::Store}},    // F6: stwcx. 8
    {Insn::lmw, {U::LSU, 2, 1, B::LoadMultiple}},  // F6: 2 + n, serialising
    {Insn::lswi, {U::LSU, 2, 1, B::LoadMultiple}},
    {Insn::lswx, {U::LSU, 2, 1, B::LoadMultiple}},
    {Insn::stmw, {U::LSU, 2, 1, B::StoreMultiple}},
    {Insn::stswi, {U::LSU, 2, 1, B::StoreMultiple}},
    {Insn::stswx, {U::LSU, 2, 1, B::StoreMultiple}},
    {Insn::dcbz, {U::LSU, 1, 1, B::CacheLine}},  // A
    {Insn::dcbst, kCacheHint},
    {Insn::dcbf, kCacheHint},
    {Insn::dcbt, kCacheHint},
    {Insn::dcbtst, kCacheHint},
    {Insn::icbi, kCacheHint},
    // branch, CR, system
    {Insn::b, kBranch},
    {Insn::bc, kBranch},
    {Insn::bclr, kBranch},
    {Insn::bcctr, kBranch},
    {Insn::mcrf, kCr},
    {Insn::crand, kCr},
    {Insn::crandc, kCr},
    {Insn::cror, kCr},
    {Insn::crorc, kCr},
    {Insn::crxor, kCr},
    {Insn::crnand, kCr},
    {Insn::crnor, kCr},
    {Insn::creqv, kCr},
    {Insn::mfcr, kCr},
    {Insn::mtcrf, kCr},
    {Insn::mcrxr, kCr},
    {Insn::mfspr, {U::SRU, 3, 1, B::Plain}},  // F6: mfspr (LR, CTR) 3
    {Insn::mtspr, {U::SRU, 2, 1, B::Plain}},  // F6: mtspr (LR, CTR) 2
    {Insn::mftb, {U::SRU, 3, 1, B::Plain}},   // A: like mfspr
    {Insn::sync, kSync},
    {Insn::isync, kSync},
    {Insn::eieio, kSync},
    {Insn::sc, {U::SRU, 2, 2, B::Serialising}},  // A; the kernel's time is profile.syscall_cycles
    // floating point
    {Insn::fadds, kFpSingle},
    {Insn::fsubs, kFpSingle},
    {Insn::fmuls, kFpSingle},
    {Insn::fmadds, kFpSingle},
    {Insn::fmsubs, kFpSingle},
    {Insn::fnmadds, kFpSingle},
    {Insn::fnmsubs, kFpSingle},
    {Insn::fadd, kFpDoubleAdd},
    {Insn::fsub, kFpDoubleAdd},
    {Insn::fmul, kFpDoubleMul},
    {Insn::fmadd, kFpDoubleMul},
    {Insn::fmsub, kFpDoubleMul},
    {Insn::fnmadd, kFpDoubleMul},
    {Insn::fnmsub, kFpDoubleMul},
    {Insn::fdivs, {U::FPU, 17, 17, B::Plain}},  // F6: fdivs 17, not pipelined
    {Insn::fdiv, {U::FPU, 31, 31, B::Plain}},   // F6: fdiv 31, not pipelined
    {Insn::fres, {U::FPU, 10, 10, B::Plain}},   // A
    {Insn::frsqrte, {U::FPU, 3, 1, B::Plain}},  // A
    {Insn::fsel, kFpMove},                      // A: like fmr
    {Insn::fmr, kFpMove},
    {Insn::fneg, kFpMove},
    {Insn::fabs, kFpMove},
    {Insn::fnabs, kFpMove},
    {Insn::frsp, kFpMove},
    {Insn::fctiw, kFpMove},
    {Insn::fctiwz, kFpMove},
    {Insn::fcmpu, kFpMove},
    {Insn::fcmpo, kFpMove},  // A: compare like a move, result in CR
    {Insn::mffs, kFpscr},
    {Insn::mtfsf, kFpscr},
    {Insn::mtfsfi, kFpscr},
    {Insn::mtfsb0, kFpscr},
    {Insn::mtfsb1, kFpscr},
    {Insn::mcrfs, kFpscr},
    // never executed (the run stops), present so that the table is total
    {Insn::unimplemented, {U::SRU, 1, 1, B::Serialising}},
};

struct DenseTable {
  std::array<InsnTiming, kInsnCount> rows{};
  std::array<bool, kInsnCount> filled{};
  DenseTable() {
    for (const Row& r : kRows) {
      const int i = static_cast<int>(r.id);
      if (filled[i]) {
        std::fprintf(stderr, "timing table: %s listed twice\n", mnemonic(r.id));
        std::abort();
      }
      rows[i] = r.t;
      filled[i] = true;
    }
    for (int i = 0; i < kInsnCount; ++i) {
      if (!filled[i]) {
        std::fprintf(stderr, "timing table: no row for %s\n", mnemonic(static_cast<Insn>(i)));
        std::abort();
      }
    }
  }
};

const DenseTable& table() {
  static const DenseTable t;
  return t;
}

}  // namespace

const InsnTiming& timing_of(Insn id) {
  return table().rows[static_cast<int>(id)];
}
const InsnTiming* timing_rows() {
  return table().rows.data();
}

}  // namespace rp::emu::timing
