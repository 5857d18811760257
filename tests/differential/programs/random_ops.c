// Random instruction sequences: integer (XO/X/D/M forms, with random OE and Rc), compares, CR
// logic, loads and stores (all widths and forms, misaligned, byte-reversed, dcbz, lwarx/stwcx.)
// and floating point (arithmetic, fused, conversions, compares, rounding-mode changes),
// generated at run time into executable memory, run from random register states, and the
// resulting GPRs, CR, XER, FPRs, FPSCR and memory printed as one hash per 100 batches. Compared
// with qemu-ppc.
// Usage: random_ops [BATCHES [VERBOSE_BATCH]]
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

enum { kBody = 24 };

// State block addressed by r12 in the generated code.
enum { kScratch = 256 };  // bytes the memory instructions may touch, at r12 + kScratchOffset

struct State {
  uint32_t gpr[8];  // r3..r10
  uint32_t xer, cr, saved_cr, pad;
  double fpr[8];  // f1..f8
  double fpscr_in, fpscr_out;
  uint8_t scratch[kScratch] __attribute__((aligned(32)));
};
#define kScratchOffset 128  // offsetof(struct State, scratch), checked in main

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static uint32_t next(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (uint32_t)(rng >> 16);
}
static uint32_t pick(uint32_t n) {
  return next() % n;
}
static uint32_t gr(void) {
  return 3 + pick(8);
}  // r3..r10
static uint32_t fr(void) {
  return 1 + pick(8);
}  // f1..f8

static uint32_t d_form(uint32_t op, uint32_t rt, uint32_t ra, uint32_t imm) {
  return op << 26 | rt << 21 | ra << 16 | (imm & 0xFFFF);
}
static uint32_t x_form(uint32_t op, uint32_t rt, uint32_t ra, uint32_t rb, uint32_t xo,
                       uint32_t rc) {
  return op << 26 | rt << 21 | ra << 16 | rb << 11 | xo << 1 | rc;
}
static uint32_t xo_form(uint32_t rt, uint32_t ra, uint32_t rb, uint32_t oe, uint32_t xo,
                        uint32_t rc) {
  return 31u << 26 | rt << 21 | ra << 16 | rb << 11 | oe << 10 | xo << 1 | rc;
}
static uint32_t m_form(uint32_t op, uint32_t rs, uint32_t ra, uint32_t sh, uint32_t mb, uint32_t me,
                       uint32_t rc) {
  return op << 26 | rs << 21 | ra << 16 | sh << 11 | mb << 6 | me << 1 | rc;
}
static uint32_t a_form(uint32_t op, uint32_t t, uint32_t a, uint32_t b, uint32_t c, uint32_t xo,
                       uint32_t rc) {
  return op << 26 | t << 21 | a << 16 | b << 11 | c << 6 | xo << 1 | rc;
}

static uint32_t random_integer(void) {
  static const uint32_t xo_arith[] = {266, 10, 138, 40, 8, 136, 235, 491, 459};  // OE-capable
  static const uint32_t xo_unary[] = {104, 202, 234, 200, 232};
  static const uint32_t x_logic[] = {28, 60, 444, 412, 316, 476, 124, 284, 24, 536, 792};
  static const uint32_t x_unary[] = {954, 922, 26};
  static const uint32_t d_ops[] = {14, 15, 12, 13, 8, 7, 24, 25, 26, 27, 28, 29};
  const uint32_t rc = pick(2), oe = pick(2);
  switch (pick(9)) {
    case 0:
      return xo_form(gr(), gr(), gr(), oe, xo_arith[pick(9)], rc);
    case 1:
      return xo_form(gr(), gr(), 0, oe, xo_unary[pick(5)], rc);
    case 2:
      return xo_form(gr(), gr(), gr(), 0, pick(2) ? 75 : 11, rc);  // mulhw, mulhwu
    case 3:
      return x_form(31, gr(), gr(), gr(), x_logic[pick(11)], rc);
    case 4:
      return x_form(31, gr(), gr(), pick(2) ? 0 : pick(32), pick(2) ? x_unary[pick(3)] : 824, rc);
    case 5:
      return d_form(d_ops[pick(12)], gr(), gr(), next());
    case 6:
      return m_form(20 + pick(2), gr(), gr(), pick(32), pick(32), pick(32), rc);
    case 7:
      return m_form(23, gr(), gr(), gr(), pick(32), pick(32), rc);
    default:
      switch (pick(5)) {
        case 0:
          return 31u << 26 | pick(8) << 23 | gr() << 16 | gr() << 11 | (pick(2) ? 32u : 0u) << 1;
        case 1:
          return (pick(2) ? 11u : 10u) << 26 | pick(8) << 23 | gr() << 16 | (next() & 0xFFFF);
        case 2: {
          static const uint32_t xl[] = {257, 129, 449, 417, 193, 225, 33, 289};
          return x_form(19, pick(32), pick(32), pick(32), xl[pick(8)], 0);
        }
        case 3:
          return 19u << 26 | pick(8) << 23 | pick(8) << 18;  // mcrf
        default:
          return 31u << 26 | pick(8) << 23 | 512u << 1;  // mcrxr
      }
  }
}

// A load or store into the scratch area: the address register is set just before (r12 is the
// state's base and is never a random operand), so every access stays inside the buffer but is
// otherwise random: any alignment, every width, update and indexed forms, byte-reversed, dcbz.
static uint32_t* random_memory(uint32_t* p) {
  static const uint32_t d_loads[] = {34, 40, 42, 32};  // lbz lhz lha lwz
  static const uint32_t d_stores[] = {38, 44, 36};     // stb sth stw
  static const uint32_t x_ops[] = {87, 279, 343, 23, 534, 790, 215, 407, 151, 662, 918};
  static const uint32_t fp_d[] = {48, 50, 52, 54};           // lfs lfd stfs stfd
  static const uint32_t fp_x[] = {535, 599, 663, 727, 983};  // lfsx lfdx stfsx stfdx stfiwx
  const uint32_t offset = kScratchOffset + pick(kScratch - 8);
  const uint32_t base = gr();
  uint32_t index = gr();
  while (index == base) index = gr();
  switch (pick(6)) {
    case 0: {  // D-form through r12
      const uint32_t op = pick(2) ? d_loads[pick(4)] : d_stores[pick(3)];
      *p++ = d_form(op, gr(), 12, offset);
      return p;
    }
    case 1: {  // update form: base = r12 + offset - d, then op d(base)
      const int32_t d = (int32_t)pick(16) - 8;
      const uint32_t op = (pick(2) ? d_loads[pick(4)] : d_stores[pick(3)]) + 1;
      uint32_t t = gr();
      while (t == base) t = gr();  // RT = RA is an invalid form for loads with update
      *p++ = d_form(14, base, 12, offset - (uint32_t)d);
      *p++ = d_form(op, t, base, (uint32_t)d);
      return p;
    }
    case 2: {  // indexed: index = offset, op rt, r12, index
      *p++ = d_form(14, index, 0, offset);
      *p++ = x_form(31, gr(), 12, index, x_ops[pick(11)], 0);
      return p;
    }
    case 3: {  // floating point, D-form or indexed (single loads/stores need 4-byte room)
      if (pick(2)) {
        *p++ = d_form(fp_d[pick(4)], fr(), 12, offset);
      } else {
        *p++ = d_form(14, index, 0, offset);
        *p++ = x_form(31, fr(), 12, index, fp_x[pick(5)], 0);
      }
      return p;
    }
    case 4: {  // dcbz on the line holding r12 + offset
      *p++ = d_form(14, index, 0, offset);
      *p++ = x_form(31, 0, 12, index, 1014, 0);
      return p;
    }
    default: {  // lwarx / stwcx. pair on an aligned word
      *p++ = d_form(14, index, 0, offset & ~3u);
      *p++ = x_form(31, gr(), 12, index, 20, 0);
      *p++ = x_form(31, gr(), 12, index, 150, 1);
      return p;
    }
  }
}

static uint32_t random_float(void) {
  static const uint32_t binary[] = {21, 20, 18};  // fadd fsub fdiv (A, B)
  static const uint32_t fused[] = {29, 28, 31, 30};
  static const uint32_t moves[] = {264, 40, 136, 72, 12, 14, 15};
  const uint32_t rc = pick(4) == 0;
  switch (pick(8)) {
    case 0:
      return a_form(63, fr(), fr(), fr(), 0, binary[pick(3)], rc);
    case 1:
      return a_form(59, fr(), fr(), fr(), 0, binary[pick(3)], rc);  // single
    case 2:
      return a_form(pick(2) ? 63 : 59, fr(), fr(), 0, fr(), 25, rc);  // fmul(s)
    case 3:
      return a_form(pick(2) ? 63 : 59, fr(), fr(), fr(), fr(), fused[pick(4)], rc);
    case 4:
      return a_form(63, fr(), fr(), fr(), fr(), 23, 0);  // fsel
    case 5:
      return x_form(63, fr(), 0, fr(), moves[pick(7)], rc);
    case 6:
      return 63u << 26 | pick(8) << 23 | fr() << 16 | fr() << 11 | (pick(2) ? 32u : 0u) << 1;
    // mtfsfi 7,RN with RN = nearest or toward zero only: in the directed modes fnmadd/fnmsub
    // differ between the architecture (round, then negate: what we do) and qemu-ppc (negate, then
    // round); fp_arith.c covers those modes with the other instructions.
    default:
      return 63u << 26 | 7u << 23 | pick(2) << 12 | 134u << 1;
  }
}

static const double kInteresting[] = {
    0.0,       -0.0,       1.0,       -1.5,         0.1,
    3.0,       1e300,      -1e-300,   4.9e-324,     2.2250738585072014e-308,
    1.0 / 0.0, -1.0 / 0.0, 0.0 / 0.0, 2147483647.5, -2147483648.5,
    0.5,       1e10,       16777217.0};

static double random_double(void) {
  if (pick(3)) return kInteresting[pick(sizeof kInteresting / sizeof kInteresting[0])];
  uint64_t b = (uint64_t)next() << 32 | next();
  double d;
  memcpy(&d, &b, 8);
  return d;
}

static uint32_t* emit_program(uint32_t* w, struct State* s) {
  const uint32_t base = (uint32_t)(uintptr_t)s;
  uint32_t* p = w;
  *p++ = d_form(15, 12, 0, base >> 16);      // lis r12,hi
  *p++ = d_form(24, 12, 12, base & 0xFFFF);  // ori r12,r12,lo
  *p++ = 31u << 26 | 11u << 21 | 19u << 1;   // mfcr r11: CR2-CR4 are the caller's (ABI)
  *p++ = d_form(36, 11, 12, 40);             // stw r11,saved_cr
  for (uint32_t r = 0; r < 8; ++r) *p++ = d_form(32, 3 + r, 12, 4 * r);       // lwz
  *p++ = d_form(32, 11, 12, 32);                                              // lwz r11,xer
  *p++ = 31u << 26 | 11u << 21 | (1u << 16) | 467u << 1;                      // mtxer r11
  *p++ = d_form(32, 11, 12, 36);                                              // lwz r11,cr
  *p++ = 31u << 26 | 11u << 21 | 0xFFu << 12 | 144u << 1;                     // mtcrf 0xff,r11
  for (uint32_t f = 0; f < 8; ++f) *p++ = d_form(50, 1 + f, 12, 48 + 8 * f);  // lfd
  *p++ = d_form(50, 0, 12, 112);                                              // lfd f0,fpscr_in
  *p++ = 63u << 26 | 0xFFu << 17 | 0u << 11 | 711u << 1;                      // mtfsf 0xff,f0
  const int fp_heavy = pick(2);
  for (int i = 0; i < kBody; ++i) {
    if (!pick(4)) {
      p = random_memory(p);
    } else {
      *p++ = (fp_heavy ? pick(3) : !pick(4)) ? random_float() : random_integer();
    }
  }
  for (uint32_t r = 0; r < 8; ++r) *p++ = d_form(36, 3 + r, 12, 4 * r);  // stw
  *p++ = 31u << 26 | 11u << 21 | (1u << 16) | 339u << 1;                 // mfxer r11
  *p++ = d_form(36, 11, 12, 32);
  *p++ = 31u << 26 | 11u << 21 | 19u << 1;  // mfcr r11
  *p++ = d_form(36, 11, 12, 36);
  for (uint32_t f = 0; f < 8; ++f) *p++ = d_form(54, 1 + f, 12, 48 + 8 * f);  // stfd
  *p++ = 63u << 26 | 583u << 1;                                               // mffs f0
  *p++ = d_form(54, 0, 12, 120);
  *p++ = d_form(50, 0, 12, 112);  // restore the caller's FPSCR (RN = nearest)
  *p++ = 63u << 26 | 0xFFu << 17 | 0u << 11 | 711u << 1;
  *p++ = d_form(32, 11, 12, 40);  // and its CR
  *p++ = 31u << 26 | 11u << 21 | 0xFFu << 12 | 144u << 1;
  *p++ = 0x4E800020u;  // blr
  return p;
}

static uint64_t hash_state(const struct State* s, uint64_t h) {
  const unsigned char* b = (const unsigned char*)s;
  const size_t saved_cr = offsetof(struct State, saved_cr);
  for (size_t i = 0; i < sizeof *s; ++i) {
    // The caller's CR (saved and restored around the generated code) is not a result.
    if (i >= saved_cr && i < saved_cr + 4) continue;
    // FPSCR FR, FI and FPRF (0x0007F000) are not modelled by roverpil emu after arithmetic:
    // mask them out of the big-endian low word (byte 1: bits 23-16, byte 2: bits 15-8).
    unsigned char v = b[i];
    const size_t fpscr_lo = offsetof(struct State, fpscr_out) + 4;
    if (i == fpscr_lo + 1) v &= (unsigned char)~0x07;
    if (i == fpscr_lo + 2) v &= 0x0F;
    h = (h ^ v) * 0x100000001B3ull;
  }
  return h;
}

_Static_assert(offsetof(struct State, scratch) == kScratchOffset, "kScratchOffset");

int main(int argc, char** argv) {
  const int batches = argc > 1 ? atoi(argv[1]) : 20000;
  const int verbose = argc > 2 ? atoi(argv[2]) : -1;
  uint32_t* code =
      mmap(0, 4096, PROT_READ | PROT_WRITE | PROT_EXEC, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  static struct State s;
  uint64_t total = 0xCBF29CE484222325ull;
  for (int batch = 0; batch < batches; ++batch) {
    for (int r = 0; r < 8; ++r) {
      static const uint32_t edge[] = {0, 1, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 31, 32, 0xFFFF8000};
      s.gpr[r] = pick(3) ? next() : edge[pick(8)];
    }
    s.xer = next() & 0xE000007F;
    s.cr = next();
    for (int f = 0; f < 8; ++f) s.fpr[f] = random_double();
    s.fpscr_in = 0;
    for (int i = 0; i < kScratch; ++i) s.scratch[i] = (uint8_t)next();
    uint32_t* end = emit_program(code, &s);
    for (uint32_t* a = code; a < end; a += 8) __asm__ volatile("dcbst 0,%0" : : "r"(a) : "memory");
    __asm__ volatile("sync" : : : "memory");
    for (uint32_t* a = code; a < end; a += 8) __asm__ volatile("icbi 0,%0" : : "r"(a) : "memory");
    __asm__ volatile("isync" : : : "memory");
    ((void (*)(void))code)();
    const uint64_t h = hash_state(&s, 0xCBF29CE484222325ull);
    total = (total ^ h) * 0x100000001B3ull;
    if (batch == verbose) {
      for (uint32_t* a = code + 22; a < end - 28; ++a) printf("  %08x\n", *a);
      for (int r = 0; r < 8; ++r) printf("r%d=%08x ", r + 3, s.gpr[r]);
      printf("\nxer=%08x cr=%08x\n", s.xer, s.cr);
      for (int f = 0; f < 8; ++f) {
        uint64_t b;
        memcpy(&b, &s.fpr[f], 8);
        printf("f%d=%016llx ", f + 1, (unsigned long long)b);
      }
      uint64_t fb;
      memcpy(&fb, &s.fpscr_out, 8);
      printf("\nfpscr=%016llx\n", (unsigned long long)fb);
    }
    if (batch % 100 == 99) printf("batch %d hash %016llx\n", batch, (unsigned long long)total);
  }
  return 0;
}
