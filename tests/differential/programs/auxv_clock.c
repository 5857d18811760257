// What a 750 Linux kernel gives a process (FACTS.md section 7): the auxiliary vector, the PVR, and
// clocks that run on emulated time. Checked against fixed expectations (auxv_clock.expected), not
// qemu: qemu-ppc reports its own host-derived auxv and wall-clock time.
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/auxv.h>
#include <time.h>

int main(int argc, char** argv) {
  (void)argc;
  printf("AT_HWCAP 0x%08lx\n", getauxval(AT_HWCAP));
  printf("AT_HWCAP2 0x%08lx\n", getauxval(AT_HWCAP2));
  printf("AT_DCACHEBSIZE %lu\n", getauxval(AT_DCACHEBSIZE));
  printf("AT_ICACHEBSIZE %lu\n", getauxval(AT_ICACHEBSIZE));
  printf("AT_PAGESZ %lu\n", getauxval(AT_PAGESZ));
  printf("AT_PLATFORM %s\n", (const char*)getauxval(AT_PLATFORM));
  printf("AT_RANDOM present %d\n", getauxval(AT_RANDOM) != 0);
  printf("AT_EXECFN matches argv[0] %d\n", strcmp((const char*)getauxval(AT_EXECFN), argv[0]) == 0);
  uint32_t pvr;
  __asm__ volatile("mfpvr %0" : "=r"(pvr));
  printf("PVR version 0x%04x\n", pvr >> 16);
  // 1000 iterations of an 8-deep dependent add chain: 8000 cycles, i.e. 40 us at 200 MHz, and
  // 1000 time-base ticks (bus clock / 4 = core / 8 with the default profile's bus ratio of 2).
  // Run once to warm the I-cache, then measure; the call and set-up add a few cycles.
  struct timespec a, b;
  uint32_t tb0 = 0, tb1 = 0;
  for (int pass = 0; pass < 2; ++pass) {
    clock_gettime(CLOCK_MONOTONIC, &a);
    __asm__ volatile("mftb %0" : "=r"(tb0));
    __asm__ volatile(
        "li 3,1000\n\tmtctr 3\n\tli 3,0\n\tli 4,1\n"
        "1:\n\tadd 3,3,4\n\tadd 3,3,4\n\tadd 3,3,4\n\tadd 3,3,4\n\t"
        "add 3,3,4\n\tadd 3,3,4\n\tadd 3,3,4\n\tadd 3,3,4\n\tbdnz 1b"
        :
        :
        : "r3", "r4", "ctr");
    __asm__ volatile("mftb %0" : "=r"(tb1));
    clock_gettime(CLOCK_MONOTONIC, &b);
  }
  const long long ns = (b.tv_sec - a.tv_sec) * 1000000000LL + (b.tv_nsec - a.tv_nsec);
  const uint32_t ticks = tb1 - tb0;
  printf("time base ticks for 8000 cycles: %s\n",
         ticks >= 1000 && ticks <= 1004 ? "1000 (+4)" : "WRONG");
  printf("clock_gettime delta covers the loop: %s\n", ns >= 40000 && ns < 60000 ? "yes" : "NO");
  struct timespec rt;
  clock_gettime(CLOCK_REALTIME, &rt);
  printf("CLOCK_REALTIME year %d\n", 1970 + (int)(rt.tv_sec / 31556952));
  return 0;
}
