// The clocks are emulated time (so two runs print the same elapsed nanoseconds), and an unknown
// system call answers ENOSYS (and is counted in --stats).
#include <errno.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

int main(void) {
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  volatile unsigned sum = 0;
  for (unsigned i = 0; i < 200000; ++i) sum += i * i;
  clock_gettime(CLOCK_MONOTONIC, &b);
  const long long ns = (b.tv_sec - a.tv_sec) * 1000000000LL + (b.tv_nsec - a.tv_nsec);
  printf("elapsed %lld ns (positive %d)\n", ns, ns > 0);
  errno = 0;
  const long r = syscall(4000);
  printf("syscall 4000 -> %ld errno %d (ENOSYS %d)\n", r, errno, errno == ENOSYS);
  return 0;
}
