// What block schedules time since issue 12's fourth step, with a qemu-ppc output check and a
// cycle pin recorded by the emulator before that step: early-exit multiplies whose multiplier
// changes size class from one execution of a block to the next (one schedule per sequence of
// latencies), dcbz through glibc's memset of zeros, and divides whose latency keeps the pipeline
// from draining between blocks (live-in entries).
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint32_t table[4096];
static double acc[64];
static float big[65536];  // 256 KiB: a line-strided walk misses the 32 KiB D-cache

int main(void) {
  static const uint32_t multipliers[] = {3, 0x1234, 0x123456, 0x12345678, 0xFFFFFF80u, 0x7F};
  uint32_t h = 2166136261u, x = 1;
  for (int round = 0; round < 200; ++round) {
    memset(table, (round % 3) ? round : 0, sizeof table);
    for (int i = 0; i < 4096; i += 7) {
      const uint32_t m = multipliers[(uint32_t)(i + round) % 6];
      x = x * m + (uint32_t)i;
      h = (h ^ x) * 16777619u;
      table[(x >> 7) & 4095] += h;
      h += (uint32_t)(((uint64_t)x * m) >> 32);
    }
    for (int k = 0; k < 64; ++k) {
      acc[k] = acc[k] * 0.999 + (double)(table[k * 61] & 1023) / (k + 1.0);
    }
  }
  for (int i = 0; i < 65536; i += 8) big[i] = (float)(i & 31);
  float q = 0.0f, inv = 1.0f;
  for (int i = 0; i < 65536; i += 8) {  // a miss in each block, a divide in flight at its end
    q += inv;
    inv = 1.0f / (1.0f + big[i]);
  }
  double s = q;
  for (int k = 0; k < 64; ++k) s += acc[k];
  printf("h=%08x x=%08x s=%.17g\n", (unsigned)h, (unsigned)x, s);
  return 0;
}
