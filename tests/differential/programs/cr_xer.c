// CR0 and XER (SO, OV, CA) after every integer record and overflow form, from several initial
// XER states. Output compared byte for byte with qemu-ppc.
#include <stdint.h>
#include <stdio.h>

static const uint32_t kValues[] = {0,          1,          0x7FFFFFFF, 0x80000000,
                                   0xFFFFFFFF, 0x12345678, 0xFFFF8000};
static const uint32_t kXer[] = {0, 0x20000000, 0x80000000, 0xE0000000};
#define NV (sizeof kValues / sizeof kValues[0])
#define NX (sizeof kXer / sizeof kXer[0])

#define BINARY(NAME, INSN)                                                                      \
  static void NAME(uint32_t a, uint32_t b, uint32_t xer0) {                                     \
    uint32_t r, cr, xer;                                                                        \
    __asm__ volatile("mtxer %5\n\t" INSN " %0,%3,%4\n\tmfcr %1\n\tmfxer %2"                     \
                     : "=&r"(r), "=&r"(cr), "=&r"(xer)                                          \
                     : "r"(a), "r"(b), "r"(xer0)                                                \
                     : "cr0", "xer");                                                           \
    printf("%-8s %08x %08x xer0=%08x -> %08x cr0=%x xer=%08x\n", INSN, a, b, xer0, r, cr >> 28, \
           xer);                                                                                \
  }
#define UNARY(NAME, INSN)                                                                     \
  static void NAME(uint32_t a, uint32_t b, uint32_t xer0) {                                   \
    uint32_t r, cr, xer;                                                                      \
    (void)b;                                                                                  \
    __asm__ volatile("mtxer %4\n\t" INSN " %0,%3\n\tmfcr %1\n\tmfxer %2"                      \
                     : "=&r"(r), "=&r"(cr), "=&r"(xer)                                        \
                     : "r"(a), "r"(xer0)                                                      \
                     : "cr0", "xer");                                                         \
    printf("%-8s %08x xer0=%08x -> %08x cr0=%x xer=%08x\n", INSN, a, xer0, r, cr >> 28, xer); \
  }

BINARY(t_add, "add.")
BINARY(t_addo, "addo.")
BINARY(t_addc, "addc.") BINARY(t_addco, "addco.") BINARY(t_adde, "adde.") BINARY(t_addeo, "addeo.")
    BINARY(t_subf, "subf.") BINARY(t_subfo, "subfo.") BINARY(t_subfc, "subfc.")
        BINARY(t_subfco, "subfco.") BINARY(t_subfe, "subfe.") BINARY(t_subfeo, "subfeo.")
            BINARY(t_mullw, "mullw.") BINARY(t_mullwo, "mullwo.") BINARY(t_mulhw, "mulhw.") BINARY(
                t_mulhwu, "mulhwu.") BINARY(t_divw, "divw.") BINARY(t_divwo, "divwo.")
                BINARY(t_divwu, "divwu.") BINARY(t_divwuo, "divwuo.") BINARY(t_and, "and.") BINARY(
                    t_andc, "andc.") BINARY(t_or, "or.") BINARY(t_orc, "orc.") BINARY(t_xor, "xor.")
                    BINARY(t_nand, "nand.") BINARY(t_nor, "nor.") BINARY(t_eqv, "eqv.")
                        BINARY(t_slw, "slw.") BINARY(t_srw, "srw.") BINARY(t_sraw, "sraw.")
                            UNARY(t_neg, "neg.") UNARY(t_nego, "nego.") UNARY(t_addze, "addze.")
                                UNARY(t_addzeo, "addzeo.") UNARY(t_addme, "addme.")
                                    UNARY(t_addmeo, "addmeo.") UNARY(t_subfze, "subfze.")
                                        UNARY(t_subfzeo, "subfzeo.") UNARY(t_subfme, "subfme.")
                                            UNARY(t_subfmeo, "subfmeo.") UNARY(t_extsb, "extsb.")
                                                UNARY(t_extsh, "extsh.") UNARY(t_cntlzw, "cntlzw.")

                                                    static void immediates(uint32_t a,
                                                                           uint32_t xer0) {
  uint32_t r[6], cr[6], xer;
  __asm__ volatile(
      "mtxer %13\n\t"
      "addic. %0,%12,-1\n\tmfcr %6\n\t"
      "andi. %1,%12,0x8001\n\tmfcr %7\n\t"
      "andis. %2,%12,0x8001\n\tmfcr %8\n\t"
      "rlwinm. %3,%12,3,0,28\n\tmfcr %9\n\t"
      "srawi. %4,%12,5\n\tmfcr %10\n\t"
      "subfic %5,%12,100\n\tmfxer %11"
      : "=&r"(r[0]), "=&r"(r[1]), "=&r"(r[2]), "=&r"(r[3]), "=&r"(r[4]), "=&r"(r[5]), "=&r"(cr[0]),
        "=&r"(cr[1]), "=&r"(cr[2]), "=&r"(cr[3]), "=&r"(cr[4]), "=&r"(xer)
      : "r"(a), "r"(xer0)
      : "cr0", "xer");
  printf("imm %08x xer0=%08x:", a, xer0);
  for (int i = 0; i < 5; ++i) printf(" %08x/%x", r[i], cr[i] >> 28);
  printf(" subfic=%08x xer=%08x\n", r[5], xer);
}

static void compares(uint32_t a, uint32_t b) {
  uint32_t cr;
  __asm__ volatile(
      "cmpw cr1,%1,%2\n\tcmplw cr6,%1,%2\n\tcmpwi cr7,%1,-5\n\tcmplwi cr2,%1,7\n\t"
      "crxor 0,4,25\n\tcrnand 1,26,27\n\tcror 3,8,9\n\tmfcr %0"
      : "=r"(cr)
      : "r"(a), "r"(b)
      : "cr0", "cr1", "cr2", "cr6", "cr7");
  printf("cmp %08x %08x cr=%08x\n", a, b, cr);
}

int main(void) {
  void (*binary[])(uint32_t, uint32_t, uint32_t) = {
      t_add,   t_addo,   t_addc,  t_addco,  t_adde,  t_addeo,  t_subf,  t_subfo,
      t_subfc, t_subfco, t_subfe, t_subfeo, t_mullw, t_mullwo, t_mulhw, t_mulhwu,
      t_divw,  t_divwo,  t_divwu, t_divwuo, t_and,   t_andc,   t_or,    t_orc,
      t_xor,   t_nand,   t_nor,   t_eqv,    t_slw,   t_srw,    t_sraw};
  void (*unary[])(uint32_t, uint32_t, uint32_t) = {
      t_neg,     t_nego,   t_addze,   t_addzeo, t_addme, t_addmeo, t_subfze,
      t_subfzeo, t_subfme, t_subfmeo, t_extsb,  t_extsh, t_cntlzw};
  for (unsigned f = 0; f < sizeof binary / sizeof binary[0]; ++f)
    for (unsigned x = 0; x < NX; ++x)
      for (unsigned i = 0; i < NV; ++i)
        for (unsigned j = 0; j < NV; ++j) binary[f](kValues[i], kValues[j], kXer[x]);
  for (unsigned f = 0; f < sizeof unary / sizeof unary[0]; ++f)
    for (unsigned x = 0; x < NX; ++x)
      for (unsigned i = 0; i < NV; ++i) unary[f](kValues[i], 0, kXer[x]);
  for (unsigned x = 0; x < NX; ++x)
    for (unsigned i = 0; i < NV; ++i) immediates(kValues[i], kXer[x]);
  for (unsigned i = 0; i < NV; ++i)
    for (unsigned j = 0; j < NV; ++j) compares(kValues[i], kValues[j]);
  return 0;
}
