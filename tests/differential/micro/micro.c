// Timing micro-benchmarks with known answers (docs/timing-model.md, "Validation").
// Usage: micro MODE ITERATIONS. Each mode runs a hand-written loop ITERATIONS times; the test
// (micro.sh) runs two iteration counts and divides the cycle difference by the iteration
// difference, so start-up and exit cancel out.
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define REP4(x) x x x x
#define REP8(x) REP4(x) REP4(x)

static void add_chain(uint32_t n) {  // 8 dependent adds: 8 x 1 cycle
  __asm__ volatile(
      "mtctr %0\n\tli 3,0\n\tli 4,1\n"
      "1:\n\t" REP8("add 3,3,4\n\t") "bdnz 1b"
      :
      : "r"(n)
      : "r3", "r4", "ctr");
}
static void add_pairs(uint32_t n) {  // 8 pairs of independent adds: 8 cycles (dual issue)
  __asm__ volatile(
      "mtctr %0\n\tli 5,0\n\tli 6,1\n\tli 7,0\n"
      "1:\n\t" REP8("add 5,5,6\n\tadd 7,7,6\n\t") "bdnz 1b"
      :
      : "r"(n)
      : "r5", "r6", "r7", "ctr");
}
static void mullw_chain(uint32_t n, uint32_t multiplier) {  // 4 dependent mullw
  __asm__ volatile(
      "mtctr %0\n\tli 3,1\n\tmr 4,%1\n"
      "1:\n\t" REP4("mullw 3,3,4\n\t") "bdnz 1b"
      :
      : "r"(n), "r"(multiplier)
      : "r3", "r4", "ctr");
}
static void divw_chain(uint32_t n) {  // 2 dependent divw: 2 x 19
  __asm__ volatile(
      "mtctr %0\n\tli 3,1000\n\tli 4,1\n"
      "1:\n\t"
      "divw 3,3,4\n\tdivw 3,3,4\n\t"
      "bdnz 1b"
      :
      : "r"(n)
      : "r3", "r4", "ctr");
}
static void lwz_chain(uint32_t n, uint32_t* start) {  // 4 dependent loads: 4 x 2 (L1 hits)
  __asm__ volatile(
      "mtctr %0\n\tmr 3,%1\n"
      "1:\n\t" REP4("lwz 3,0(3)\n\t") "bdnz 1b"
      :
      : "r"(n), "r"(start)
      : "r3", "ctr", "memory");
}
static void lwz_miss_chain(uint32_t n, uint32_t* start) {  // each load misses: 2 + memory + reload
  __asm__ volatile(
      "mtctr %0\n\tmr 3,%1\n"
      "1:\n\t"
      "lwz 3,0(3)\n\t"
      "bdnz 1b"
      :
      : "r"(n), "r"(start)
      : "r3", "ctr", "memory");
}
static void fadds_chain(uint32_t n) {  // 4 dependent fadds: 4 x 3
  __asm__ volatile(
      "mtctr %0\n\tfsub 1,1,1\n\tfsub 2,2,2\n"
      "1:\n\t" REP4("fadds 1,1,2\n\t") "bdnz 1b"
      :
      : "r"(n)
      : "fr1", "fr2", "ctr");
}
static void fmul_chain(uint32_t n) {  // 4 dependent fmul: 4 x 4
  __asm__ volatile(
      "mtctr %0\n\tfsub 1,1,1\n\tfsub 2,2,2\n"
      "1:\n\t" REP4("fmul 1,1,2\n\t") "bdnz 1b"
      :
      : "r"(n)
      : "fr1", "fr2", "ctr");
}
static void fmadd_chain(uint32_t n) {  // 4 dependent fmadd: 4 x 4
  __asm__ volatile(
      "mtctr %0\n\tfsub 1,1,1\n\tfsub 2,2,2\n\tfsub 3,3,3\n"
      "1:\n\t" REP4("fmadd 1,1,2,3\n\t") "bdnz 1b"
      :
      : "r"(n)
      : "fr1", "fr2", "fr3", "ctr");
}
static void fdivs_chain(uint32_t n) {  // 2 dependent fdivs: 2 x 17
  __asm__ volatile(
      "mtctr %0\n\tfsub 1,1,1\n\tfsub 2,2,2\n"
      "1:\n\t"
      "fdivs 1,1,2\n\tfdivs 1,1,2\n\t"
      "bdnz 1b"
      :
      : "r"(n)
      : "fr1", "fr2", "ctr");
}
static void fdiv_chain(uint32_t n) {  // 2 dependent fdiv: 2 x 31
  __asm__ volatile(
      "mtctr %0\n\tfsub 1,1,1\n\tfsub 2,2,2\n"
      "1:\n\t"
      "fdiv 1,1,2\n\tfdiv 1,1,2\n\t"
      "bdnz 1b"
      :
      : "r"(n)
      : "fr1", "fr2", "ctr");
}
// A conditional branch on a compare just before it (so it is predicted, not resolved at dispatch).
// The loop also steps a branch-free 16-bit Galois LFSR so the three patterns run the same code.
#define LFSR_STEP \
  "andi. 12,9,1\n\tneg 12,12\n\tandi. 12,12,0xB400\n\tsrwi 11,9,1\n\txor 9,11,12\n\t"
static void branch_never(uint32_t n) {
  __asm__ volatile(
      "mtctr %0\n\tli 9,0x5A5\n\tli 10,0\n"
      "1:\n\t" LFSR_STEP "cmpwi 10,1\n\tbeq 2f\n\tnop\n2:\n\tbdnz 1b"
      :
      : "r"(n)
      : "r9", "r10", "r11", "r12", "ctr", "cr0");
}
static void branch_always(uint32_t n) {
  __asm__ volatile(
      "mtctr %0\n\tli 9,0x5A5\n\tli 10,1\n"
      "1:\n\t" LFSR_STEP "cmpwi 10,1\n\tbeq 2f\n\tnop\n2:\n\tbdnz 1b"
      :
      : "r"(n)
      : "r9", "r10", "r11", "r12", "ctr", "cr0");
}
static void branch_random(uint32_t n) {
  __asm__ volatile(
      "mtctr %0\n\tli 9,0x5A5\n\tli 10,1\n"
      "1:\n\t" LFSR_STEP "andi. 10,9,1\n\tbeq 2f\n\tnop\n2:\n\tbdnz 1b"
      :
      : "r"(n)
      : "r9", "r10", "r11", "r12", "ctr", "cr0");
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: micro MODE ITERATIONS\n");
    return 2;
  }
  const char* mode = argv[1];
  const uint32_t n = (uint32_t)strtoul(argv[2], NULL, 10);
  static uint32_t self[8] __attribute__((aligned(32)));
  self[0] = (uint32_t)(uintptr_t)&self[0];  // a load chain that always hits
  // A chain through 64 lines 4 KiB apart: all in one L1 set, so with 8 ways every load misses.
  enum { kStride = 4096, kNodes = 64 };
  uint8_t* ring = malloc((size_t)kStride * kNodes + 64);
  uint8_t* base = (uint8_t*)(((uintptr_t)ring + 31) & ~(uintptr_t)31);
  for (int i = 0; i < kNodes; ++i) {
    *(uint32_t*)(base + (size_t)i * kStride) =
        (uint32_t)(uintptr_t)(base + (size_t)((i + 1) % kNodes) * kStride);
  }
  if (!strcmp(mode, "add"))
    add_chain(n);
  else if (!strcmp(mode, "add_pairs"))
    add_pairs(n);
  else if (!strcmp(mode, "mullw_small"))
    mullw_chain(n, 3);
  else if (!strcmp(mode, "mullw_16"))
    mullw_chain(n, 0x1234);
  else if (!strcmp(mode, "mullw_large"))
    mullw_chain(n, 0x12345678);
  else if (!strcmp(mode, "divw"))
    divw_chain(n);
  else if (!strcmp(mode, "lwz_hit"))
    lwz_chain(n, self);
  else if (!strcmp(mode, "lwz_miss"))
    lwz_miss_chain(n, (uint32_t*)base);
  else if (!strcmp(mode, "fadds"))
    fadds_chain(n);
  else if (!strcmp(mode, "fmul"))
    fmul_chain(n);
  else if (!strcmp(mode, "fmadd"))
    fmadd_chain(n);
  else if (!strcmp(mode, "fdivs"))
    fdivs_chain(n);
  else if (!strcmp(mode, "fdiv"))
    fdiv_chain(n);
  else if (!strcmp(mode, "branch_never"))
    branch_never(n);
  else if (!strcmp(mode, "branch_always"))
    branch_always(n);
  else if (!strcmp(mode, "branch_random"))
    branch_random(n);
  else {
    fprintf(stderr, "micro: unknown mode %s\n", mode);
    return 2;
  }
  return 0;
}
