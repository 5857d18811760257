// Integer edge cases: carries and overflow, shifts by 32 and more, 64-bit arithmetic through
// libgcc, division corner cases, rotates and masks. Output compared byte for byte with qemu-ppc.
#include <limits.h>
#include <stdint.h>
#include <stdio.h>

static const uint32_t kValues[] = {
    0,          1,      2,          3,          0x7F,       0x80,       0xFF,       0x7FFF,
    0x8000,     0xFFFF, 0x7FFFFFFF, 0x80000000, 0x80000001, 0xFFFFFFFE, 0xFFFFFFFF, 0x12345678,
    0xDEADBEEF, 31,     32,         33,         63,         64};
#define N (sizeof kValues / sizeof kValues[0])

static uint32_t asm_slw(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("slw %0,%1,%2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_srw(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("srw %0,%1,%2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_sraw(uint32_t a, uint32_t b, uint32_t* ca) {
  uint32_t r, xer;
  __asm__("li %1,0\n\tmtxer %1\n\tsraw %0,%2,%3\n\tmfxer %1"
          : "=&r"(r), "=&r"(xer)
          : "r"(a), "r"(b));
  *ca = (xer >> 29) & 1;
  return r;
}
static uint32_t asm_divw(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("divw %0,%1,%2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_divwu(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("divwu %0,%1,%2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_mulhw(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("mulhw %0,%1,%2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_mulhwu(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("mulhwu %0,%1,%2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_rlwnm(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("rlwnm %0,%1,%2,4,27" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_rlwnm_wrap(uint32_t a, uint32_t b) {
  uint32_t r;
  __asm__("rlwnm %0,%1,%2,28,3" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
static uint32_t asm_rlwimi(uint32_t a, uint32_t b) {
  uint32_t r = b;
  __asm__("rlwimi %0,%1,12,8,19" : "+r"(r) : "r"(a));
  return r;
}
static uint32_t asm_cntlzw(uint32_t a) {
  uint32_t r;
  __asm__("cntlzw %0,%1" : "=r"(r) : "r"(a));
  return r;
}

static uint32_t checksum = 0;
static void mix(uint32_t v) {
  checksum = (checksum ^ v) * 16777619u + 1;
}

int main(void) {
  for (unsigned i = 0; i < N; ++i) {
    for (unsigned j = 0; j < N; ++j) {
      const uint32_t a = kValues[i], b = kValues[j];
      uint32_t ca;
      int32_t sr;
      mix(a + b);
      mix(a - b);
      mix(a * b);
      mix(__builtin_add_overflow((int32_t)a, (int32_t)b, &sr));
      mix((uint32_t)sr);
      mix(__builtin_sub_overflow((int32_t)a, (int32_t)b, &sr));
      mix((uint32_t)sr);
      mix(__builtin_mul_overflow((int32_t)a, (int32_t)b, &sr));
      mix((uint32_t)sr);
      mix(asm_slw(a, b));
      mix(asm_srw(a, b));
      mix(asm_sraw(a, b, &ca));
      mix(ca);
      mix(asm_divw(a, b));
      mix(asm_divwu(a, b));
      mix(asm_mulhw(a, b));
      mix(asm_mulhwu(a, b));
      mix(asm_rlwnm(a, b));
      mix(asm_rlwnm_wrap(a, b));
      mix(asm_rlwimi(a, b));
      if (b != 0) {
        mix(a / b);
        mix(a % b);
        if (!((int32_t)a == INT_MIN && (int32_t)b == -1)) {
          mix((uint32_t)((int32_t)a / (int32_t)b));
          mix((uint32_t)((int32_t)a % (int32_t)b));
        }
      }
      const uint64_t wa = ((uint64_t)a << 32) | b, wb = ((uint64_t)b << 32) | (a ^ 0x5555);
      mix((uint32_t)(wa * wb));
      mix((uint32_t)((wa * wb) >> 32));
      if (wb) {
        mix((uint32_t)(wa / wb));
        mix((uint32_t)(wa % wb));
      }
      if ((int64_t)wb != 0 && !((int64_t)wa == INT64_MIN && (int64_t)wb == -1)) {
        mix((uint32_t)((int64_t)wa / (int64_t)wb));
        mix((uint32_t)((int64_t)wa % (int64_t)wb));
      }
      mix((uint32_t)(wa >> (b & 63)));
      mix((uint32_t)((int64_t)wa >> (b & 63)));
      mix((uint32_t)(wa << (b & 63)) ^ (uint32_t)((wa << (b & 63)) >> 32));
    }
    printf("row %2u a=%08x cntlzw=%2u ror7=%08x checksum=%08x\n", i, kValues[i],
           asm_cntlzw(kValues[i]), (kValues[i] >> 7) | (kValues[i] << 25), checksum);
  }
  printf("divw corner: %08x %08x %08x\n", asm_divw(0x80000000u, 0xFFFFFFFFu), asm_divw(5, 0),
         asm_divw(0xFFFFFFF0u, 0));
  printf("divwu corner: %08x %08x\n", asm_divwu(5, 0), asm_divwu(0xFFFFFFFFu, 0));
  printf("llabs %lld %llu\n", (long long)(-9223372036854775807LL - 1) / 3,
         18446744073709551615ULL / 7);
  return 0;
}
