// String and memory functions (glibc's PowerPC assembly versions: dcbz, string instructions).
#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t hash(const void* p, size_t n) {
  const unsigned char* b = p;
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 16777619u;
  return h;
}

static int cmp_int(const void* a, const void* b) {
  const int x = *(const int*)a, y = *(const int*)b;
  return (x > y) - (x < y);
}

int main(void) {
  static char buf[8192], dst[8192];
  for (int i = 0; i < 8192; ++i) buf[i] = (char)(i * 7 + 3);
  for (size_t off = 0; off < 40; off += 3) {
    for (size_t len = 0; len < 600; len += 37) {
      memset(dst, 0xAA, sizeof dst);
      memcpy(dst + off, buf + (off * 5) % 64, len);
      const uint32_t h1 = hash(dst, 1024);
      memmove(dst + off + 5, dst + off, len);
      const uint32_t h2 = hash(dst, 1024);
      memset(dst + off, (int)len, len);
      const uint32_t h3 = hash(dst, 1024);
      printf("%zu %zu %08x %08x %08x %d\n", off, len, h1, h2, h3,
             memcmp(dst, buf, len) > 0   ? 1
             : memcmp(dst, buf, len) < 0 ? -1
                                         : 0);
    }
  }
  memset(dst, 0, sizeof dst);  // large: dcbz path
  printf("zero %08x\n", hash(dst, sizeof dst));
  const char* words[] = {"alpha", "beta", "gamma", "delta", "epsilon", "", "a", "alphabet"};
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const int c = strcmp(words[i], words[j]), n = strncmp(words[i], words[j], 3);
      printf("%c%c", c < 0 ? '<' : c > 0 ? '>' : '=', n < 0 ? '<' : n > 0 ? '>' : '=');
    }
    printf(" %zu %s %s\n", strlen(words[i]), strchr(words[i], 'a') ? strchr(words[i], 'a') : "-",
           strrchr(words[i], 'a') ? strrchr(words[i], 'a') : "-");
  }
  char s[256] = "The quick brown fox jumps over the lazy dog";
  printf("%s|%s|%zu|%zu\n", strstr(s, "fox"), strstr(s, "cat") ? "yes" : "no", strspn(s, "The "),
         strcspn(s, "xyz"));
  strcat(s, " again");
  char* tok = strtok(s, " ");
  while (tok) {
    printf("[%s]", tok);
    tok = strtok(NULL, " ");
  }
  printf("\n");
  char out[128];
  snprintf(out, sizeof out, "%s-%d-%05.1f", "fmt", 42, 3.14159);
  printf("%s %ld %lu %lld %s\n", out, strtol("-123abc", NULL, 10), strtoul("ff", NULL, 16),
         strtoll("9223372036854775807", NULL, 0), strdup("dup"));
  int arr[500];
  for (int i = 0; i < 500; ++i) arr[i] = (i * 7919) % 1009 - 500;
  qsort(arr, 500, sizeof arr[0], cmp_int);
  printf("qsort %d %d %d %08x\n", arr[0], arr[250], arr[499], hash(arr, sizeof arr));
  int key = arr[123];
  int* found = bsearch(&key, arr, 500, sizeof arr[0], cmp_int);
  printf("bsearch %d toupper %c isdigit %d\n", found ? *found : -1, toupper('q'),
         isdigit('7') != 0);
  return 0;
}
