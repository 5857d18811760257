// setjmp / longjmp across frames, with callee-saved integer and FP registers live.
#include <setjmp.h>
#include <stdio.h>

static jmp_buf env;
static int depth_reached;

static void dive(int depth, double acc) {
  volatile double local = acc * 1.5 + depth;
  depth_reached = depth;
  if (depth == 25) longjmp(env, (int)local % 1000 + 1);
  dive(depth + 1, local);
}

int main(void) {
  volatile int count = 0;
  volatile double keep = 2.75;
  register double live = 1.25;
  const int r = setjmp(env);
  if (r == 0) {
    dive(0, 1.0);
  }
  ++count;
  printf("setjmp returned %d after depth %d count %d keep %.3f live %.3f\n", r, depth_reached,
         count, keep, live);
  if (count < 3) {
    depth_reached = 0;
    longjmp(env, count * 100);
  }
  sigjmp_buf senv;
  if (sigsetjmp(senv, 1) == 0) {
    printf("sigsetjmp first\n");
    siglongjmp(senv, 9);
  } else {
    printf("siglongjmp back\n");
  }
  return 3;
}
