// Words a 750 rejects in user mode: the guest gets SIGILL (exit status 132 as a shell reports
// it), as under qemu-ppc -cpu 750. MODE: zero (the word 0x00000000), fsqrt (not on the 750,
// FACTS.md section 6), mfmsr (privileged).
#include <stdio.h>
#include <string.h>

__attribute__((noinline)) static void execute(const char* mode) {
  if (!strcmp(mode, "zero")) __asm__ volatile(".long 0x00000000");
  if (!strcmp(mode, "fsqrt")) __asm__ volatile(".long 0xFC20102C");  // fsqrt f1, f2
  if (!strcmp(mode, "mfmsr")) __asm__ volatile(".long 0x7C6000A6");  // mfmsr r3
}

int main(int argc, char** argv) {
  printf("before %s\n", argc > 1 ? argv[1] : "(none)");
  fflush(stdout);
  execute(argc > 1 ? argv[1] : "zero");
  printf("after: not reached\n");
  return 0;
}
