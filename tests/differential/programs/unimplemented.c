// Executes fsqrt, which the 750 does not have (FACTS.md section 6): the emulator must stop with
// the address, the word, its disassembly and the symbol, and exit code 3.
#include <stdio.h>

__attribute__((noinline)) static double square_root_the_hard_way(double x) {
  register double in __asm__("fr2") = x;
  register double out __asm__("fr1");
  __asm__ volatile(".long 0xFC20102C" : "=f"(out) : "f"(in));  // fsqrt f1,f2
  return out;
}

int main(void) {
  printf("before\n");
  fflush(stdout);
  printf("%g\n", square_root_the_hard_way(2.0));
  return 0;
}
