// Flight elementary functions: the planner's own sin/cos/tan/atan/atan2/asin/acos.
//
// Why not libm: the flight must give bit-identical results on the host (x86_64) and on the
// PowerPC 750, and glibc's static PowerPC trig executes mffscrn, which qemu-ppc 7.2 kills with
// SIGILL (docs/flight-math.md, /work/shared/reference/FACTS.md §7). Every function here uses only
// IEEE double +, -, *, / and sqrt in a fixed order (the library is built with -ffp-contract=off),
// so the same inputs give the same bits on every IEEE-754 target.
//
// Accuracy: within 1 ulp of the exact value over the whole double range (measured max ulp against
// glibc in tests/unit/flight/test_fmath.cpp, bounds in docs/flight-math.md). No heap, no
// exceptions, no errno, no OS calls.
#pragma once

namespace rp::fm {

constexpr double kPi = 0x1.921fb54442d18p+1;  // pi rounded to nearest double

constexpr double deg2rad(double deg) {
  return deg * (kPi / 180.0);
}
constexpr double rad2deg(double rad) {
  return rad * (180.0 / kPi);
}

double sin(double x);
double cos(double x);
// Both at once, sharing the argument reduction; bit-identical to sin(x) and cos(x).
void sincos(double x, double* s, double* c);
double tan(double x);
double atan(double x);
// C99 Annex F semantics for every zero, infinity and quadrant case.
double atan2(double y, double x);
double asin(double x);
double acos(double x);

}  // namespace rp::fm
