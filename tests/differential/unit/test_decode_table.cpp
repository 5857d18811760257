// The decode table against an independent copy of the expected opcode assignments (typed from the
// architecture book's opcode maps, not generated from insn_list.def): an edit to the real table
// fails here unless this expectation changes in the same commit.
#include <gtest/gtest.h>

#include <cstring>

#include "emulator/isa/decode.hpp"

namespace {

using rp::emu::identify;
using rp::emu::Insn;
using rp::emu::mnemonic;

constexpr uint32_t primary(uint32_t op) {
  return op << 26;
}
constexpr uint32_t ext(uint32_t op, uint32_t xo10) {
  return (op << 26) | (xo10 << 1);
}

struct Expected {
  uint32_t word;
  const char* mnemonic;
};

const Expected kExpected[] = {
    {primary(3), "twi"},
    {primary(7), "mulli"},
    {primary(8), "subfic"},
    {primary(10), "cmpli"},
    {primary(11), "cmpi"},
    {primary(12), "addic"},
    {primary(13), "addic."},
    {primary(14), "addi"},
    {primary(15), "addis"},
    {primary(16), "bc"},
    {primary(17) | 2, "sc"},
    {primary(18), "b"},
    {primary(20), "rlwimi"},
    {primary(21), "rlwinm"},
    {primary(23), "rlwnm"},
    {primary(24), "ori"},
    {primary(25), "oris"},
    {primary(26), "xori"},
    {primary(27), "xoris"},
    {primary(28), "andi."},
    {primary(29), "andis."},
    {primary(32), "lwz"},
    {primary(33), "lwzu"},
    {primary(34), "lbz"},
    {primary(35), "lbzu"},
    {primary(36), "stw"},
    {primary(37), "stwu"},
    {primary(38), "stb"},
    {primary(39), "stbu"},
    {primary(40), "lhz"},
    {primary(41), "lhzu"},
    {primary(42), "lha"},
    {primary(43), "lhau"},
    {primary(44), "sth"},
    {primary(45), "sthu"},
    {primary(46), "lmw"},
    {primary(47), "stmw"},
    {primary(48), "lfs"},
    {primary(49), "lfsu"},
    {primary(50), "lfd"},
    {primary(51), "lfdu"},
    {primary(52), "stfs"},
    {primary(53), "stfsu"},
    {primary(54), "stfd"},
    {primary(55), "stfdu"},
    {ext(19, 0), "mcrf"},
    {ext(19, 16), "bclr"},
    {ext(19, 33), "crnor"},
    {ext(19, 129), "crandc"},
    {ext(19, 150), "isync"},
    {ext(19, 193), "crxor"},
    {ext(19, 225), "crnand"},
    {ext(19, 257), "crand"},
    {ext(19, 289), "creqv"},
    {ext(19, 417), "crorc"},
    {ext(19, 449), "cror"},
    {ext(19, 528), "bcctr"},
    {ext(31, 0), "cmp"},
    {ext(31, 4), "tw"},
    {ext(31, 8), "subfc"},
    {ext(31, 8 | 512), "subfc"},
    {ext(31, 10), "addc"},
    {ext(31, 11), "mulhwu"},
    {ext(31, 19), "mfcr"},
    {ext(31, 20), "lwarx"},
    {ext(31, 23), "lwzx"},
    {ext(31, 24), "slw"},
    {ext(31, 26), "cntlzw"},
    {ext(31, 28), "and"},
    {ext(31, 32), "cmpl"},
    {ext(31, 40), "subf"},
    {ext(31, 40 | 512), "subf"},
    {ext(31, 54), "dcbst"},
    {ext(31, 55), "lwzux"},
    {ext(31, 60), "andc"},
    {ext(31, 75), "mulhw"},
    {ext(31, 86), "dcbf"},
    {ext(31, 87), "lbzx"},
    {ext(31, 104), "neg"},
    {ext(31, 119), "lbzux"},
    {ext(31, 124), "nor"},
    {ext(31, 136), "subfe"},
    {ext(31, 138), "adde"},
    {ext(31, 144), "mtcrf"},
    {ext(31, 150) | 1, "stwcx."},
    {ext(31, 151), "stwx"},
    {ext(31, 183), "stwux"},
    {ext(31, 200), "subfze"},
    {ext(31, 202), "addze"},
    {ext(31, 215), "stbx"},
    {ext(31, 232), "subfme"},
    {ext(31, 234), "addme"},
    {ext(31, 235), "mullw"},
    {ext(31, 235 | 512), "mullw"},
    {ext(31, 246), "dcbtst"},
    {ext(31, 247), "stbux"},
    {ext(31, 266), "add"},
    {ext(31, 266 | 512), "add"},
    {ext(31, 278), "dcbt"},
    {ext(31, 279), "lhzx"},
    {ext(31, 284), "eqv"},
    {ext(31, 311), "lhzux"},
    {ext(31, 316), "xor"},
    {ext(31, 343), "lhax"},
    {ext(31, 375), "lhaux"},
    {ext(31, 407), "sthx"},
    {ext(31, 412), "orc"},
    {ext(31, 439), "sthux"},
    {ext(31, 444), "or"},
    {ext(31, 459), "divwu"},
    {ext(31, 476), "nand"},
    {ext(31, 491), "divw"},
    {ext(31, 491 | 512), "divw"},
    {ext(31, 512), "mcrxr"},
    {ext(31, 533), "lswx"},
    {ext(31, 534), "lwbrx"},
    {ext(31, 535), "lfsx"},
    {ext(31, 536), "srw"},
    {ext(31, 567), "lfsux"},
    {ext(31, 597), "lswi"},
    {ext(31, 598), "sync"},
    {ext(31, 599), "lfdx"},
    {ext(31, 631), "lfdux"},
    {ext(31, 661), "stswx"},
    {ext(31, 662), "stwbrx"},
    {ext(31, 663), "stfsx"},
    {ext(31, 695), "stfsux"},
    {ext(31, 725), "stswi"},
    {ext(31, 727), "stfdx"},
    {ext(31, 759), "stfdux"},
    {ext(31, 790), "lhbrx"},
    {ext(31, 792), "sraw"},
    {ext(31, 824), "srawi"},
    {ext(31, 854), "eieio"},
    {ext(31, 918), "sthbrx"},
    {ext(31, 922), "extsh"},
    {ext(31, 954), "extsb"},
    {ext(31, 982), "icbi"},
    {ext(31, 983), "stfiwx"},
    {ext(31, 1014), "dcbz"},
    // SPR moves decode only for the SPRs modelled: LR is SPR 8 (field halves swapped: 8 << 16)
    {ext(31, 339) | (8u << 16), "mfspr"},
    {ext(31, 467) | (9u << 16), "mtspr"},
    {ext(31, 371) | (12u << 16) | (8u << 11), "mftb"},
    {ext(59, 18), "fdivs"},
    {ext(59, 20), "fsubs"},
    {ext(59, 21), "fadds"},
    {ext(59, 24), "fres"},
    {ext(59, 25 | (3 << 5)), "fmuls"},
    {ext(59, 28), "fmsubs"},
    {ext(59, 29 | (31 << 5)), "fmadds"},
    {ext(59, 30), "fnmsubs"},
    {ext(59, 31), "fnmadds"},
    {ext(63, 0), "fcmpu"},
    {ext(63, 12), "frsp"},
    {ext(63, 14), "fctiw"},
    {ext(63, 15), "fctiwz"},
    {ext(63, 18), "fdiv"},
    {ext(63, 20), "fsub"},
    {ext(63, 21), "fadd"},
    {ext(63, 23 | (5 << 5)), "fsel"},
    {ext(63, 25 | (7 << 5)), "fmul"},
    {ext(63, 26), "frsqrte"},
    {ext(63, 28), "fmsub"},
    {ext(63, 29 | (2 << 5)), "fmadd"},
    {ext(63, 30), "fnmsub"},
    {ext(63, 31), "fnmadd"},
    {ext(63, 32), "fcmpo"},
    {ext(63, 38), "mtfsb1"},
    {ext(63, 40), "fneg"},
    {ext(63, 64), "mcrfs"},
    {ext(63, 70), "mtfsb0"},
    {ext(63, 72), "fmr"},
    {ext(63, 134), "mtfsfi"},
    {ext(63, 136), "fnabs"},
    {ext(63, 264), "fabs"},
    {ext(63, 583), "mffs"},
    {ext(63, 711), "mtfsf"},
    // mffscrn (RA field 22) and mffscrni (23): executed as mffs on the 750 (FACTS.md section 7)
    {ext(63, 583) | (22u << 16), "mffs"},
    {ext(63, 583) | (23u << 16), "mffs"},
};

const uint32_t kNotOn750[] = {
    ext(63, 22),  // fsqrt
    ext(59, 22),  // fsqrts
    ext(31, 83),  // mfmsr: supervisor
    ext(19, 50),  // rfi: supervisor
    primary(4),   // AltiVec
    primary(62),  // 64-bit std
    0,
};

TEST(DecodeTable, EveryExpectedEncodingDecodesToItsMnemonic) {
  for (const Expected& e : kExpected) {
    EXPECT_STREQ(mnemonic(identify(e.word)), e.mnemonic) << std::hex << "word 0x" << e.word;
  }
}

TEST(DecodeTable, EveryTableEntryIsExpected) {
  // The reverse direction: each Insn the decoder knows appears in the independent list.
  for (int i = 0; i < rp::emu::kInsnCount; ++i) {
    const Insn id = static_cast<Insn>(i);
    if (id == Insn::unimplemented) continue;
    bool found = false;
    for (const Expected& e : kExpected) found |= std::strcmp(e.mnemonic, mnemonic(id)) == 0;
    EXPECT_TRUE(found) << mnemonic(id) << " is decoded but not in the expected table";
  }
}

TEST(DecodeTable, InstructionsThe750LacksAreUnimplemented) {
  for (uint32_t w : kNotOn750) EXPECT_EQ(identify(w), Insn::unimplemented) << std::hex << w;
  // SPR moves to SPRs the 750 user mode lacks (VRSAVE: no AltiVec) decode as unimplemented.
  EXPECT_EQ(rp::emu::decode(ext(31, 339) | (256u << 16), 0).id, Insn::unimplemented);
}

TEST(DecodeTable, PrecomputesImmediates) {
  // addis r3,0,0x1234 -> 0x12340000; b +8 from 0x100 -> 0x108; rlwinm mask MB=28, ME=3 wraps.
  EXPECT_EQ(rp::emu::decode(primary(15) | (3u << 21) | 0x1234, 0).imm, 0x12340000u);
  EXPECT_EQ(rp::emu::decode(primary(18) | 8, 0x100).imm, 0x108u);
  EXPECT_EQ(rp::emu::decode(primary(18) | 0x03FFFFFC, 0x100).imm, 0xFCu);  // b -4
  EXPECT_EQ(rp::emu::decode(primary(21) | (28u << 6) | (3u << 1), 0).imm, 0xF000000Fu);
}

}  // namespace
