// Floating point: arithmetic in both precisions, fused multiply-add, the four rounding modes,
// conversions, NaN / infinity / denormal handling and the FPSCR exception flags glibc exposes.
// Output compared byte for byte with qemu-ppc.
#include <fenv.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint64_t bits(double d) {
  uint64_t b;
  memcpy(&b, &d, 8);
  return b;
}
static uint32_t fbits(float f) {
  uint32_t b;
  memcpy(&b, &f, 4);
  return b;
}
static double from_bits(uint64_t b) {
  double d;
  memcpy(&d, &b, 8);
  return d;
}

static volatile double kD[] = {0.0,
                               -0.0,
                               1.0,
                               -1.0,
                               0.1,
                               1.0 / 3.0,
                               2.5,
                               -2.5,
                               3.5,
                               1e308,
                               -1e308,
                               4.9e-324,
                               2.2250738585072014e-308,
                               1e-310,
                               123456789.123,
                               2147483647.5,
                               -2147483648.6,
                               4294967296.0,
                               INFINITY,
                               -INFINITY,
                               NAN,
                               16777217.0,
                               0.5,
                               1.5};
#define ND (sizeof kD / sizeof kD[0])

static void flags(const char* what) {
  const int f = fetestexcept(FE_ALL_EXCEPT);
  printf("  %s flags:%s%s%s%s%s\n", what, (f & FE_INEXACT) ? " inexact" : "",
         (f & FE_DIVBYZERO) ? " divbyzero" : "", (f & FE_UNDERFLOW) ? " underflow" : "",
         (f & FE_OVERFLOW) ? " overflow" : "", (f & FE_INVALID) ? " invalid" : "");
  feclearexcept(FE_ALL_EXCEPT);
}

static uint32_t fpscr(void) {
  double d;
  __asm__ volatile("mffs %0" : "=f"(d));
  return (uint32_t)bits(d);
}

static double asm_fmadd(double a, double c, double b) {
  double r;
  __asm__("fmadd %0,%1,%2,%3" : "=f"(r) : "f"(a), "f"(c), "f"(b));
  return r;
}
static double asm_fnmsub(double a, double c, double b) {
  double r;
  __asm__("fnmsub %0,%1,%2,%3" : "=f"(r) : "f"(a), "f"(c), "f"(b));
  return r;
}
static double asm_fmadds(double a, double c, double b) {
  double r;
  __asm__("fmadds %0,%1,%2,%3" : "=f"(r) : "f"(a), "f"(c), "f"(b));
  return r;
}
static double asm_fsel(double a, double c, double b) {
  double r;
  __asm__("fsel %0,%1,%2,%3" : "=f"(r) : "f"(a), "f"(c), "f"(b));
  return r;
}
static double asm_fctiw(double b) {
  double r;
  __asm__("fctiw %0,%1" : "=f"(r) : "f"(b));
  return r;
}
static double asm_fctiwz(double b) {
  double r;
  __asm__("fctiwz %0,%1" : "=f"(r) : "f"(b));
  return r;
}
static double asm_frsp(double b) {
  double r;
  __asm__("frsp %0,%1" : "=f"(r) : "f"(b));
  return r;
}

static void arithmetic(void) {
  for (unsigned i = 0; i < ND; ++i) {
    for (unsigned j = 0; j < ND; j += 3) {
      const double a = kD[i], b = kD[j];
      const float fa = (float)a, fb = (float)b;
      printf("%u,%u %016llx %016llx %016llx %016llx | %08x %08x %08x %08x\n", i, j,
             (unsigned long long)bits(a + b), (unsigned long long)bits(a - b),
             (unsigned long long)bits(a * b), (unsigned long long)bits(a / b), fbits(fa + fb),
             fbits(fa - fb), fbits(fa * fb), fbits(fa / fb));
      printf("  fma %016llx %016llx %016llx fsel %016llx\n",
             (unsigned long long)bits(asm_fmadd(a, b, kD[(i + j) % ND])),
             (unsigned long long)bits(asm_fnmsub(a, b, kD[(i + 7) % ND])),
             (unsigned long long)bits(asm_fmadds(fa, fb, (float)kD[(j + 3) % ND])),
             (unsigned long long)bits(asm_fsel(a, b, 7.0)));
      flags("after");
    }
  }
}

static void conversions(void) {
  for (unsigned i = 0; i < ND; ++i) {
    const double d = kD[i];
    feclearexcept(FE_ALL_EXCEPT);
    const uint64_t w = bits(asm_fctiw(d)), wz = bits(asm_fctiwz(d));
    printf("conv %u fctiw=%08x fctiwz=%08x frsp=%016llx", i, (uint32_t)w, (uint32_t)wz,
           (unsigned long long)bits(asm_frsp(d)));
    printf(" (float)=%08x (int)=%d (uint)=%u (ll)=%lld\n", fbits((float)d),
           (d > -2147483649.0 && d < 2147483648.0) ? (int)d : 0,
           (d > -1.0 && d < 4294967296.0) ? (unsigned)d : 0u,
           (fabs(d) < 9e18) ? (long long)d : 0LL);
    flags("conv");
  }
  for (long long v = -5; v <= 5; ++v)
    printf("%g %g ", (double)(v * 1234567891234LL), (double)(unsigned long long)(v * 977));
  printf("\n");
}

static void rounding(void) {
  const int modes[] = {FE_TONEAREST, FE_TOWARDZERO, FE_UPWARD, FE_DOWNWARD};
  const char* names[] = {"nearest", "zero", "up", "down"};
  for (int m = 0; m < 4; ++m) {
    fesetround(modes[m]);
    volatile double one = 1.0, three = 3.0, big = 1e308;
    volatile float fone = 1.0f, fthree = 3.0f;
    printf(
        "%s: fegetround=%d 1/3=%016llx -1/3=%016llx 1f/3f=%08x big*10=%016llx rint(2.5)=%g "
        "rint(-2.5)=%g nearbyint(3.5)=%g lrint(-1.5)=%ld fctiw(2.5)=%d sqrt2=%016llx\n",
        names[m], fegetround() == modes[m], (unsigned long long)bits(one / three),
        (unsigned long long)bits(-one / three), fbits(fone / fthree),
        (unsigned long long)bits(big * 10), rint(2.5), rint(-2.5), nearbyint(3.5), lrint(-1.5),
        (int)(uint32_t)bits(asm_fctiw(2.5)), (unsigned long long)bits(sqrt(2.0)));
    printf("  fpscr=%08x\n", fpscr() & 0xFFF800FF);
    feclearexcept(FE_ALL_EXCEPT);
  }
  fesetround(FE_TONEAREST);
}

static void special(void) {
  volatile double zero = 0.0, inf = INFINITY, nan = NAN, tiny = 4.9e-324;
  const uint64_t snan_bits = 0x7FF4000000000000ull;
  volatile double snan = from_bits(snan_bits);
  feclearexcept(FE_ALL_EXCEPT);
  printf("0/0 %016llx\n", (unsigned long long)bits(zero / zero));
  flags("0/0");
  printf("inf-inf %016llx\n", (unsigned long long)bits(inf - inf));
  flags("inf-inf");
  printf("inf*0 %016llx\n", (unsigned long long)bits(inf * zero));
  flags("inf*0");
  printf("inf/inf %016llx\n", (unsigned long long)bits(inf / inf));
  flags("inf/inf");
  printf("1/0 %016llx\n", (unsigned long long)bits(1.0 / zero));
  flags("1/0");
  printf("nan+1 %016llx\n", (unsigned long long)bits(nan + 1.0));
  flags("nan+1");
  printf("snan+1 %016llx\n", (unsigned long long)bits(snan + 1.0));
  flags("snan+1");
  printf("1+snan %016llx\n", (unsigned long long)bits(1.0 + snan));
  flags("1+snan");
  printf("-nan %016llx\n", (unsigned long long)bits(-nan));
  flags("-nan");
  printf("tiny/2 %016llx\n", (unsigned long long)bits(tiny / 2));
  flags("tiny/2");
  printf("tiny*0.75 %016llx\n", (unsigned long long)bits(tiny * 0.75));
  flags("tiny*.75");
  printf("denorm float %08x\n", fbits((float)1e-40));
  flags("denorm float");
  printf("max*2 %016llx\n", (unsigned long long)bits(DBL_MAX * 2));
  flags("max*2");
  printf("nan<1 %d nan==nan %d inf>max %d isnan %d isinf %d signbit(-0) %d\n",
         nan<1.0, nan == nan, inf> DBL_MAX, isnan(nan), isinf(-inf), signbit(-zero));
  flags("compare");
  printf("fmod %g %g floor %g ceil %g trunc %g round %g sqrt %.17g %.17g\n", fmod(10.5, 3.0),
         fmod(-7.0, 2.5), floor(-2.5), ceil(-2.5), trunc(-2.7), round(2.5), sqrt(3.0),
         sqrt(1e-300));
  flags("libm");
  printf("frexp/ldexp %g %g hypot %.17g copysign %g\n", ldexp(0.75, 10), ldexp(1.0, -1074),
         hypot(3e200, 4e200), copysign(3.0, -0.0));
  printf("fpscr %08x\n", fpscr() & 0xFFF800FF);
}

// Record forms put FPSCR[FX, FEX, VX, OX] in CR1.
static void record_forms(void) {
  const double cases[][2] = {
      {1.0, 2.0}, {1e308, 1e308}, {INFINITY, -INFINITY}, {1.0, 3.0}, {0.0, 0.0}};
  for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    double r1, r2, r3;
    uint32_t cr1, cr2, cr3;
    feclearexcept(FE_ALL_EXCEPT);
    __asm__ volatile("fadd. %0,%3,%4\n\tmfcr %1"
                     : "=f"(r1), "=r"(cr1)
                     : "f"(r1), "f"(cases[i][0]), "f"(cases[i][1])
                     : "cr1");
    __asm__ volatile("fmul. %0,%3,%4\n\tmfcr %1"
                     : "=f"(r2), "=r"(cr2)
                     : "f"(r2), "f"(cases[i][0]), "f"(cases[i][1])
                     : "cr1");
    __asm__ volatile("fdivs. %0,%3,%4\n\tmfcr %1"
                     : "=f"(r3), "=r"(cr3)
                     : "f"(r3), "f"(cases[i][0]), "f"(cases[i][1])
                     : "cr1");
    printf("record %u: %016llx cr1=%x %016llx cr1=%x %016llx cr1=%x fpscr=%08x\n", i,
           (unsigned long long)bits(r1), (cr1 >> 24) & 0xF, (unsigned long long)bits(r2),
           (cr2 >> 24) & 0xF, (unsigned long long)bits(r3), (cr3 >> 24) & 0xF,
           fpscr() & 0xFFF800FF);
  }
  feclearexcept(FE_ALL_EXCEPT);
}

int main(void) {
  record_forms();
  arithmetic();
  conversions();
  rounding();
  special();
  return 0;
}
