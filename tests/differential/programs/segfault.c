// A store through a null pointer: the guest dies with SIGSEGV (exit status 139 as a shell shows
// it), after the output it flushed. Compared with qemu-ppc, which also delivers SIGSEGV.
#include <stdio.h>
#include <stdlib.h>

__attribute__((noinline)) static void store_through(int* p, int v) {
  *p = v;
}

int main(int argc, char** argv) {
  (void)argv;
  int* volatile pointer = (int*)(size_t)(argc - 1);  // null, but the compiler cannot know
  printf("about to store through %p\n", (void*)pointer);
  fflush(stdout);
  store_through(pointer, 42);
  printf("not reached\n");
  return 0;
}
