// Instructions compilers rarely emit but the ISA has and glibc may use: lwarx/stwcx., load/store
// multiple and string, byte-reversed, dcbz, mcrxr, mtcrf, mfcr, CR logic, fres/frsqrte-free FP
// moves, and lmw/stmw. Output compared byte for byte with qemu-ppc.
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint32_t mem[64] __attribute__((aligned(32)));

int main(void) {
  // lwarx / stwcx.: success after a reservation, failure without one.
  uint32_t old, ok1, ok2;
  mem[0] = 5;
  __asm__ volatile(
      "lwarx %0,0,%3\n\taddi %0,%0,1\n\tstwcx. %0,0,%3\n\tmfcr %1\n\t"
      "stwcx. %0,0,%3\n\tmfcr %2"
      : "=&r"(old), "=&r"(ok1), "=&r"(ok2)
      : "r"(&mem[0])
      : "cr0", "memory");
  printf("lwarx/stwcx. %u cr0 %x then %x mem %u\n", old, ok1 >> 28, ok2 >> 28, mem[0]);

  // Byte-reversed.
  uint32_t w = 0x11223344, lw, lh;
  __asm__ volatile("stwbrx %2,0,%3\n\tlwbrx %0,0,%3\n\tlhbrx %1,0,%3"
                   : "=&r"(lw), "=&r"(lh)
                   : "r"(w), "r"(&mem[1])
                   : "memory");
  printf("brx mem=%08x lwbrx=%08x lhbrx=%08x\n", mem[1], lw, lh);

  // lswi / stswi: 7 bytes through r5..r6.
  const char src[16] = "ABCDEFGHIJKLMNO";
  char dst[16] = {0};
  uint32_t r5, r6;
  __asm__ volatile("lswi 5,%2,7\n\tmr %0,5\n\tmr %1,6\n\tstswi 5,%3,7"
                   : "=&r"(r5), "=&r"(r6)
                   : "b"(src), "b"(dst)
                   : "r5", "r6", "memory");
  printf("lswi %08x %08x stswi '%s'\n", r5, r6, dst);

  // lswx / stswx with the count in XER.
  char dst2[16] = {0};
  uint32_t n = 10;
  __asm__ volatile("mtxer %0\n\tlswx 5,0,%1\n\tstswx 5,0,%2"
                   :
                   : "r"(n), "r"(src), "r"(dst2)
                   : "r5", "r6", "r7", "xer", "memory");
  printf("lswx/stswx '%s'\n", dst2);

  // stmw / lmw of r29..r31.
  uint32_t out[3];
  __asm__ volatile(
      "mr 10,29\n\tmr 11,30\n\tmr 12,31\n\t"
      "li 29,29\n\tli 30,30\n\tli 31,31\n\tstmw 29,0(%0)\n\t"
      "li 29,0\n\tli 30,0\n\tli 31,0\n\tlmw 29,0(%0)\n\t"
      "stw 29,0(%1)\n\tstw 30,4(%1)\n\tstw 31,8(%1)\n\t"
      "mr 29,10\n\tmr 30,11\n\tmr 31,12"
      :
      : "b"(&mem[8]), "b"(out)
      : "r10", "r11", "r12", "memory");
  printf("stmw/lmw %u %u %u mem %u %u %u\n", out[0], out[1], out[2], mem[8], mem[9], mem[10]);

  // dcbz zeroes the whole 32-byte line.
  for (int i = 0; i < 16; ++i) mem[16 + i] = 0xFFFFFFFFu;
  __asm__ volatile("dcbz 0,%0" : : "r"(&mem[16 + 3]) : "memory");
  printf("dcbz:");
  for (int i = 0; i < 16; ++i) printf(" %x", mem[16 + i] != 0);
  printf("\n");

  // mcrxr, mtcrf, mfcr, CR logic.
  uint32_t cr1, cr2, xer;
  __asm__ volatile(
      "lis %0,0xE000\n\tmtxer %0\n\tmcrxr 3\n\tmfcr %0\n\tmfxer %2\n\t"
      "lis %1,0x1234\n\tori %1,%1,0x5678\n\tmtcrf 0x5A,%1\n\tcreqv 0,1,2\n\tcrandc 5,6,7\n\t"
      "crorc 9,10,11\n\tcrnor 13,14,15\n\tmcrf 7,0\n\tmfcr %1"
      : "=&r"(cr1), "=&r"(cr2), "=&r"(xer)
      :
      : "cr0", "cr1", "cr2", "cr3", "cr4", "cr5", "cr6", "cr7", "xer");
  printf("mcrxr cr=%08x xer=%08x mtcrf/crlogic cr=%08x\n", cr1 & 0x000F0000, xer, cr2);

  // mftb moves forward; mfpvr says 750 (kernel-emulated on real hardware).
  uint32_t tb1, tb2, pvr;
  __asm__ volatile("mftb %0" : "=r"(tb1));
  for (volatile int i = 0; i < 100000; ++i) {
  }
  __asm__ volatile("mftb %0" : "=r"(tb2));
  __asm__ volatile("mfpvr %0" : "=r"(pvr));
  printf("mftb advances %d pvr version %04x\n", tb2 > tb1, pvr >> 16);

  // Misaligned accesses.
  unsigned char bytes[16];
  for (int i = 0; i < 16; ++i) bytes[i] = (unsigned char)(i * 17);
  uint32_t mis;
  double dmis;
  memcpy(&mis, bytes + 3, 4);
  __asm__ volatile("lwz %0,1(%1)" : "=r"(mis) : "b"(bytes));
  __asm__ volatile("lfd %0,5(%1)" : "=f"(dmis) : "b"(bytes));
  uint64_t dbits;
  memcpy(&dbits, &dmis, 8);
  printf("misaligned %08x %016llx\n", mis, (unsigned long long)dbits);
  return 0;
}
