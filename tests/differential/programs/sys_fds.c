#define _GNU_SOURCE  // pipe2
// Descriptor system calls: dup, dup2, fcntl64 (F_DUPFD, F_GETFD/F_SETFD, F_GETFL/F_SETFL),
// pipe and pipe2, and the guest's own descriptor numbers (lowest free, as Linux allocates).
// Output is compared byte for byte with qemu-ppc's. Numbers are printed relative to the first
// pipe's read end: qemu-ppc's guest shares the host's table, which a test runner may have
// left a descriptor in.
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static void say(const char* what, long r) {
  if (r < 0)
    printf("%-30s -1 %s\n", what, strerror(errno));
  else
    printf("%-30s %ld\n", what, r);
}

int main(void) {
  int p[2];
  say("pipe", pipe(p));
  const int base = p[0];
  printf("pipe descriptors: base, base + %d\n", p[1] - base);
  say("write to the pipe", write(p[1], "through the pipe", 16));
  char buf[32] = {0};
  say("read from the pipe", read(p[0], buf, sizeof buf - 1));
  printf("read back: %s\n", buf);

  int d = dup(p[1]);
  say("dup of the write end - base", d - base);
  say("write through the copy", write(d, "copy", 4));
  memset(buf, 0, sizeof buf);
  say("read", read(p[0], buf, sizeof buf - 1));
  printf("read back: %s\n", buf);
  say("dup2 onto 10", dup2(p[1], 10));
  say("dup2 onto itself", dup2(10, 10));
  say("dup2 of a closed fd", dup2(42, 11));
  say("dup of a closed fd", dup(42));
  say("F_DUPFD from 20", fcntl(p[1], F_DUPFD, 20));
  say("F_DUPFD_CLOEXEC from 20", fcntl(p[1], F_DUPFD_CLOEXEC, 20));
  say("F_GETFD on 21", fcntl(21, F_GETFD));
  say("F_SETFD 0 on 21", fcntl(21, F_SETFD, 0));
  say("F_GETFD on 21", fcntl(21, F_GETFD));
  say("F_GETFL access mode (wr=1)", fcntl(p[1], F_GETFL) & O_ACCMODE);
  say("F_SETFL O_NONBLOCK", fcntl(p[0], F_SETFL, O_NONBLOCK));
  say("F_GETFL has O_NONBLOCK", (fcntl(p[0], F_GETFL) & O_NONBLOCK) != 0);
  say("read from an empty nonblocking", read(p[0], buf, 4));
  say("close 10", close(10));
  say("close 10 again", close(10));

  // dup2 onto stdout: the guest's fd 1 becomes the pipe.
  int saved = dup(1);
  say("saved stdout - base", saved - base);
  fflush(stdout);
  dup2(p[1], 1);
  printf("into the pipe");
  fflush(stdout);
  dup2(saved, 1);
  close(saved);
  memset(buf, 0, sizeof buf);
  say("read what stdout wrote", read(p[0], buf, sizeof buf - 1));
  printf("stdout had written: %s\n", buf);

  int q[2];
  say("pipe2 O_CLOEXEC|O_NONBLOCK", pipe2(q, O_CLOEXEC | O_NONBLOCK));
  printf("pipe2 descriptors: base + %d, base + %d\n", q[0] - base, q[1] - base);
  say("F_GETFD (cloexec=1)", fcntl(q[0], F_GETFD));
  say("F_GETFL has O_NONBLOCK", (fcntl(q[1], F_GETFL) & O_NONBLOCK) != 0);
  say("read from the empty pipe2", read(q[0], buf, 4));
  close(q[1]);
  say("read after the writer closed", read(q[0], buf, 4));
  return 0;
}
