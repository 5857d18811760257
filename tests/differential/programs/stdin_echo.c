// stdin, stdout, stderr and the exit status pass through `roverpil emu`: echo stdin upper-cased
// to stdout, count bytes on stderr, exit with the line count.
#include <ctype.h>
#include <stdio.h>

int main(void) {
  int c, lines = 0;
  long bytes = 0;
  while ((c = getchar()) != EOF) {
    putchar(toupper(c));
    lines += c == '\n';
    ++bytes;
  }
  fprintf(stderr, "%ld bytes\n", bytes);
  return lines;
}
