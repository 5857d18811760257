// The function profile's test program (function_profile.sh): hot_loop() runs exactly 1000
// times and executes nearly every instruction of the run; cold_once() runs once.
#include <stdio.h>

__attribute__((noinline)) unsigned hot_loop(unsigned x) {
  for (int i = 0; i < 1000; ++i) {
    x = x * 1103515245u + 12345u;  // a dependent chain the compiler cannot fold
    __asm__ volatile("" : "+r"(x));
  }
  return x;
}

__attribute__((noinline)) unsigned cold_once(unsigned x) {
  return x ^ 0x5A5A5A5Au;
}

int main(void) {
  unsigned x = 1;
  for (int i = 0; i < 1000; ++i) x = hot_loop(x);
  printf("%u\n", cold_once(x));
  return 0;
}
