// Process and clock system calls: getppid, getrusage, clock_getres. Their values are the host's
// under qemu-ppc and fixed or emulated under roverpil emu, so this prints what holds for both:
// success, plausible ranges and error cases. Output is compared byte for byte with qemu-ppc's.
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

static void say(const char* what, int ok) {
  printf("%-40s %s\n", what, ok ? "yes" : strerror(errno));
}

int main(void) {
  const pid_t ppid = getppid();
  say("getppid > 0 and not getpid", ppid > 0 && ppid != getpid());

  // Burn some CPU so that user time is measurable on both.
  volatile double x = 0;
  for (int i = 0; i < 2000000; ++i) x += i * 0.5;
  struct rusage ru;
  memset(&ru, 0xff, sizeof ru);
  say("getrusage(RUSAGE_SELF)", getrusage(RUSAGE_SELF, &ru) == 0);
  say("user time > 0 and < 60 s",
      (ru.ru_utime.tv_sec > 0 || ru.ru_utime.tv_usec > 0) && ru.ru_utime.tv_sec < 60);
  say("microseconds < 1e6", ru.ru_utime.tv_usec >= 0 && ru.ru_utime.tv_usec < 1000000);
  say("getrusage(RUSAGE_CHILDREN) (none)",
      getrusage(RUSAGE_CHILDREN, &ru) == 0 && ru.ru_utime.tv_sec == 0 && ru.ru_utime.tv_usec == 0);
  errno = 0;
  say("getrusage(42) fails with EINVAL", getrusage(42, &ru) == -1 && errno == EINVAL);

  const clockid_t clocks[] = {CLOCK_REALTIME, CLOCK_MONOTONIC, CLOCK_PROCESS_CPUTIME_ID,
                              CLOCK_MONOTONIC_RAW, CLOCK_BOOTTIME};
  for (unsigned i = 0; i < sizeof clocks / sizeof clocks[0]; ++i) {
    struct timespec res = {-1, -1};
    char what[64];
    snprintf(what, sizeof what, "clock_getres(%d) in (0, 1 ms]", (int)clocks[i]);
    say(what, clock_getres(clocks[i], &res) == 0 && res.tv_sec == 0 && res.tv_nsec > 0 &&
                  res.tv_nsec <= 1000000);
  }
  say("clock_getres with a null pointer", clock_getres(CLOCK_MONOTONIC, NULL) == 0);
  errno = 0;
  struct timespec r;
  say("clock_getres(-5) fails with EINVAL", clock_getres(-5, &r) == -1 && errno == EINVAL);
  return 0;
}
