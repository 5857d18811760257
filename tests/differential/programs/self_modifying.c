// Code written at run time, called, then rewritten: decoded blocks must not go stale, both with
// the architected sequence (dcbst; sync; icbi; isync) and without it (a store into decoded code).
#include <stdint.h>
#include <stdio.h>
#include <sys/mman.h>

typedef int (*fn)(void);

static void emit(uint32_t* code, int value) {
  code[0] = 0x38600000u | (uint32_t)(value & 0xFFFF);  // li r3,value
  code[1] = 0x4E800020u;                               // blr
}

static void sync_icache(uint32_t* code) {
  __asm__ volatile("dcbst 0,%0\n\tsync\n\ticbi 0,%0\n\tisync" : : "r"(code) : "memory");
}

int main(void) {
  uint32_t* code =
      mmap(0, 4096, PROT_READ | PROT_WRITE | PROT_EXEC, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (code == MAP_FAILED) return 1;
  int total = 0;
  for (int v = 1; v <= 5; ++v) {
    emit(code, v * 11);
    sync_icache(code);
    const int r = ((fn)code)();
    printf("with icbi: %d\n", r);
    total += r;
  }
  for (int v = 1; v <= 3; ++v) {
    emit(code, 100 + v);
    __asm__ volatile("sync\n\tisync" : : : "memory");  // no icbi: only the store says code changed
    const int r = ((fn)code)();
    printf("store only: %d\n", r);
    total += r;
  }
  printf("total %d\n", total);
  return 0;
}
