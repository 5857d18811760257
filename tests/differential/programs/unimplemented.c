// Executes eciwx, a user-level 750 instruction (external control) that the emulator does not
// model: the run must stop as "unimplemented instruction" with the address, the word, its
// disassembly and the symbol, and exit code 3. Words the 750 itself rejects are illegal.c's.
#include <stdio.h>

__attribute__((noinline)) static unsigned read_external(unsigned addr) {
  register unsigned a __asm__("r4") = addr;
  register unsigned out __asm__("r3");
  __asm__ volatile(".long 0x7C60226C" : "=r"(out) : "r"(a));  // eciwx r3, 0, r4
  return out;
}

int main(void) {
  printf("before\n");
  fflush(stdout);
  printf("%u\n", read_external(0x1000));
  return 0;
}
