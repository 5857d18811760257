// printf and strtod of doubles across magnitudes and formats (glibc's multi-precision paths).
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  const double v[] = {0.0,
                      -0.0,
                      1.0,
                      0.1,
                      1.0 / 3.0,
                      2.0 / 3.0,
                      1e-5,
                      123456.789,
                      1e21,
                      1e22,
                      1e23,
                      5e-324,
                      2.2250738585072014e-308,
                      1.7976931348623157e308,
                      9.5,
                      0.125,
                      -273.15,
                      6.02214076e23,
                      3.141592653589793,
                      2.718281828459045};
  for (unsigned i = 0; i < sizeof v / sizeof v[0]; ++i) {
    printf("%u: %f|%e|%g|%.17g|%a|%.0f|%.3e|%10.4f|%-12.5g|%+.2f\n", i, v[i], v[i], v[i], v[i],
           v[i], v[i], v[i], v[i], v[i], v[i]);
    char buf[64];
    snprintf(buf, sizeof buf, "%.17g", v[i]);
    printf("   roundtrip %s\n", strtod(buf, NULL) == v[i] ? "ok" : "BAD");
  }
  printf("%f %f %e\n", 1.0 / 0.0, -1.0 / 0.0, 0.0 / 0.0);
  printf("%.30f\n%.40e\n", 0.1, 1.0 / 7.0);
  printf("%Lf %Lg\n", (long double)1.5, (long double)1e100);
  const char* s[] = {"3.14159",       "1e-400", "1e400", "0x1.8p3",
                     "  -42.5e-1xyz", "nan",    "-inf",  "4.9e-324"};
  for (unsigned i = 0; i < sizeof s / sizeof s[0]; ++i) {
    char* end;
    const double d = strtod(s[i], &end);
    printf("strtod(%s) = %.17g rest='%s'\n", s[i], d, end);
  }
  printf("%d %i %u %x %X %o %ld %lld %hhd %zu %p %s %c %%\n", -5, 42, 3000000000u, 0xBEEF, 0xBEEF,
         8, -1L, -123456789012345LL, (char)200, sizeof(long double), (void*)0x1000, "str", 'x');
  return 0;
}
