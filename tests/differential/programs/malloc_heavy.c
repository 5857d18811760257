// malloc-heavy: many small and large (mmap) allocations, realloc growth, frees in mixed order.
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void) {
  enum { kSlots = 4096 };
  static void* slot[kSlots];
  static size_t size[kSlots];
  uint32_t rng = 12345, sum = 0;
  for (int round = 0; round < 60000; ++round) {
    rng = rng * 1103515245u + 12345u;
    const int i = (rng >> 8) % kSlots;
    if (slot[i]) {
      const unsigned char* p = slot[i];
      for (size_t k = 0; k < size[i]; k += 61) sum += p[k];
      if ((rng >> 3) & 1) {
        free(slot[i]);
        slot[i] = NULL;
      } else {
        const size_t n = size[i] * 2 + 1;
        slot[i] = realloc(slot[i], n);
        memset((char*)slot[i] + size[i], (int)(n & 0xFF), n - size[i]);
        size[i] = n;
      }
    } else {
      size_t n = (rng >> 12) % 512 + 1;
      if ((rng & 0x3FF) == 7) n = 300000 + (rng >> 20);  // now and then: an mmap'd chunk
      slot[i] = malloc(n);
      memset(slot[i], (int)(i & 0xFF), n);
      size[i] = n;
    }
    if (round % 10000 == 0) printf("round %d sum %08x\n", round, sum);
  }
  size_t live = 0;
  for (int i = 0; i < kSlots; ++i) {
    if (slot[i]) live += size[i];
    free(slot[i]);
  }
  void* c = calloc(1000, 1000);
  printf("live %zu sum %08x calloc-zero %d\n", live, sum, ((char*)c)[999999] == 0);
  free(c);
  return 0;
}
