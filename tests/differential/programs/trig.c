// glibc's double-precision sin/cos/asin/atan2 (and exp/log/pow). qemu-ppc 7.2 dies with SIGILL on
// the mffscrn these reach (FACTS.md section 7), so this program is compared with its host build
// instead: glibc's correctly-rounded-in-practice double paths give the same bits on both.
#include <math.h>
#include <stdio.h>

int main(void) {
  for (int i = -40; i <= 40; ++i) {
    const double x = i * 0.173;
    printf("%4d sin %.17g cos %.17g atan2 %.17g", i, sin(x), cos(x), atan2(x, 1.5 - x));
    if (x >= -1 && x <= 1) printf(" asin %.17g", asin(x));
    printf("\n");
  }
  printf("big %.17g %.17g %.17g\n", sin(1e22), cos(1e6), atan2(-0.0, -1.0));
  return 0;
}
