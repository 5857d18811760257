// Compute-heavy integer work for the emulator benchmark: sieve, CRC-32, sorting, hashing.
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t crc_table[256];

static void crc_init(void) {
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    crc_table[i] = c;
  }
}

static uint32_t crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  while (n--) c = crc_table[(c ^ *p++) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

static int cmp(const void* a, const void* b) {
  const uint32_t x = *(const uint32_t*)a, y = *(const uint32_t*)b;
  return (x > y) - (x < y);
}

int main(void) {
  enum { kN = 400000 };
  static uint8_t sieve[kN];
  int primes = 0;
  for (int i = 2; i < kN; ++i) {
    if (sieve[i]) continue;
    ++primes;
    for (int j = 2 * i; j < kN; j += i) sieve[j] = 1;
  }
  crc_init();
  uint32_t crc = 0;
  for (int r = 0; r < 8; ++r) crc ^= crc32(sieve, kN) + (uint32_t)r;
  static uint32_t a[100000];
  uint32_t x = 1;
  for (int i = 0; i < 100000; ++i) a[i] = (x = x * 1664525u + 1013904223u);
  qsort(a, 100000, sizeof a[0], cmp);
  uint64_t h = 0;
  for (int i = 0; i < 100000; ++i) h = (h ^ a[i]) * 0x100000001B3ull;
  printf("primes %d crc %08x sorted-hash %016llx\n", primes, crc, (unsigned long long)h);
  return 0;
}
