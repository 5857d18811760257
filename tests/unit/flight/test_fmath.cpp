// rp::fm against glibc on the host (host only: glibc's PowerPC trig cannot run under qemu-ppc).
//
// glibc's double sin/cos/tan/atan/atan2/asin/acos are within about 0.5 ulp of the exact value, so
// a 2 ulp bound here leaves room for the flight's own (< 1 ulp) error. Distances are counted on
// the bit patterns; the maximum seen per function is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "flight/math/fmath.hpp"

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// Doubles in order as integers: -0 and +0 coincide, neighbours differ by one.
std::int64_t ordered(double x) {
  const std::uint64_t b = bits(x);
  const std::int64_t mag = static_cast<std::int64_t>(b & 0x7FFFFFFFFFFFFFFFULL);
  return (b >> 63) ? -mag : mag;
}

// ulp distance; NaN matches only NaN.
std::uint64_t ulp_distance(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) {
    return (std::isnan(a) && std::isnan(b)) ? 0 : std::numeric_limits<std::uint64_t>::max();
  }
  const std::int64_t d = ordered(a) - ordered(b);
  return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

constexpr std::uint64_t kMaxUlp = 2;

struct Worst {
  std::uint64_t ulp = 0;
  std::uint64_t count = 0;   // samples compared
  std::uint64_t differ = 0;  // samples not bit-identical to glibc
  double x = 0.0;
  double y = 0.0;
  double got = 0.0;
  double want = 0.0;

  void add(double xx, double yy, double g, double w) {
    const std::uint64_t u = ulp_distance(g, w);
    ++count;
    if (u != 0) ++differ;
    if (u > ulp) {
      ulp = u;
      x = xx;
      y = yy;
      got = g;
      want = w;
    }
  }
  void report(const char* name) const {
    std::printf("[ fmath    ] %-6s max ulp vs glibc = %llu, %llu of %llu differ", name,
                static_cast<unsigned long long>(ulp), static_cast<unsigned long long>(differ),
                static_cast<unsigned long long>(count));
    if (ulp) std::printf("  (at %a, %a: got %a want %a)", x, y, got, want);
    std::printf("\n");
  }
};

// Sample sets -----------------------------------------------------------------------------------

std::vector<double> uniform(double lo, double hi, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(n);
  for (double& x : v) x = d(rng);
  return v;
}

// |x| log-uniform in [2^lo2, 2^hi2], random sign.
std::vector<double> log_spaced(int lo2, int hi2, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> e(lo2, hi2);
  std::vector<double> v(n);
  for (double& x : v) {
    const double m = std::exp2(e(rng));
    x = (rng() & 1) ? -m : m;
  }
  return v;
}

// Doubles within a few ulp of k*pi/2, where sin/cos/tan reduction cancels the most.
std::vector<double> near_pio2_multiples(int kmax, int step) {
  std::vector<double> v;
  for (int k = 1; k <= kmax; k += step) {
    const double c = k * (rp::fm::kPi / 2.0);
    double x = c;
    for (int i = 0; i < 3; ++i) x = std::nextafter(x, 0.0);
    for (int i = 0; i < 7; ++i, x = std::nextafter(x, 1e300)) {
      v.push_back(x);
      v.push_back(-x);
    }
  }
  return v;
}

std::vector<double> trig_samples() {
  std::vector<double> v = uniform(-4.0 * rp::fm::kPi, 4.0 * rp::fm::kPi, 1000000, 1);
  for (double x : log_spaced(-1074, 1020, 200000, 2)) v.push_back(x);
  for (double x : log_spaced(-30, 30, 100000, 3)) v.push_back(x);
  for (double x : near_pio2_multiples(1000000, 97)) v.push_back(x);
  return v;
}

template <class F, class G>
Worst check_unary(const std::vector<double>& xs, F ours, G ref) {
  Worst w;
  for (double x : xs) w.add(x, 0.0, ours(x), ref(x));
  return w;
}

// Dense comparisons -----------------------------------------------------------------------------

TEST(FlightMath, SinCosTanAgainstGlibc) {
  const std::vector<double> xs = trig_samples();
  const Worst ws = check_unary(xs, rp::fm::sin, [](double x) { return std::sin(x); });
  const Worst wc = check_unary(xs, rp::fm::cos, [](double x) { return std::cos(x); });
  const Worst wt = check_unary(xs, rp::fm::tan, [](double x) { return std::tan(x); });
  ws.report("sin");
  wc.report("cos");
  wt.report("tan");
  EXPECT_LE(ws.ulp, kMaxUlp);
  EXPECT_LE(wc.ulp, kMaxUlp);
  EXPECT_LE(wt.ulp, kMaxUlp);
}

TEST(FlightMath, SincosIsBitIdenticalToSinAndCos) {
  const std::vector<double> xs = trig_samples();
  std::size_t bad = 0;
  for (double x : xs) {
    double s, c;
    rp::fm::sincos(x, &s, &c);
    if (bits(s) != bits(rp::fm::sin(x)) || bits(c) != bits(rp::fm::cos(x))) ++bad;
  }
  EXPECT_EQ(bad, 0u);
}

TEST(FlightMath, AsinAcosAgainstGlibc) {
  std::vector<double> xs = uniform(-1.0, 1.0, 1000000, 4);
  for (double x : log_spaced(-1074, 0, 100000, 5)) xs.push_back(x);
  for (double x : uniform(0.49, 0.51, 50000, 6)) xs.push_back(x);
  for (double x : log_spaced(-60, -1, 50000, 7)) xs.push_back(x > 0 ? 1.0 - x : -1.0 - x);
  const Worst wa = check_unary(xs, rp::fm::asin, [](double x) { return std::asin(x); });
  const Worst wc = check_unary(xs, rp::fm::acos, [](double x) { return std::acos(x); });
  wa.report("asin");
  wc.report("acos");
  EXPECT_LE(wa.ulp, kMaxUlp);
  EXPECT_LE(wc.ulp, kMaxUlp);
}

TEST(FlightMath, AtanAgainstGlibc) {
  std::vector<double> xs = uniform(-16.0, 16.0, 1000000, 8);
  for (double x : log_spaced(-1074, 1023, 200000, 9)) xs.push_back(x);
  for (double x : log_spaced(-8, 8, 200000, 10)) xs.push_back(x);
  const Worst w = check_unary(xs, rp::fm::atan, [](double x) { return std::atan(x); });
  w.report("atan");
  EXPECT_LE(w.ulp, kMaxUlp);
}

TEST(FlightMath, Atan2AgainstGlibc) {
  // A grid over both signs and magnitudes, plus the planner's range (unit-scale headings).
  std::vector<double> mags = log_spaced(-1074, 1023, 500, 11);
  for (double x : log_spaced(-20, 20, 500, 12)) mags.push_back(x);
  Worst w;
  for (double y : mags) {
    for (double x : mags) w.add(y, x, rp::fm::atan2(y, x), std::atan2(y, x));
  }
  const std::vector<double> ys = uniform(-10.0, 10.0, 400000, 13);
  const std::vector<double> xs = uniform(-10.0, 10.0, 400000, 14);
  for (std::size_t i = 0; i < ys.size(); ++i) {
    w.add(ys[i], xs[i], rp::fm::atan2(ys[i], xs[i]), std::atan2(ys[i], xs[i]));
  }
  w.report("atan2");
  EXPECT_LE(w.ulp, kMaxUlp);
}

// Edge cases: exact bits (sign of zero included) against the C99 Annex F value -----------------

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr double kMinNormal = std::numeric_limits<double>::min();
constexpr double kMax = std::numeric_limits<double>::max();

struct Edge {
  const char* fn;
  double y;  // argument (first argument for atan2)
  double x;  // second argument of atan2
  double want;
};

double call(const std::string& fn, double y, double x) {
  if (fn == "sin") return rp::fm::sin(y);
  if (fn == "cos") return rp::fm::cos(y);
  if (fn == "tan") return rp::fm::tan(y);
  if (fn == "atan") return rp::fm::atan(y);
  if (fn == "asin") return rp::fm::asin(y);
  if (fn == "acos") return rp::fm::acos(y);
  return rp::fm::atan2(y, x);
}

bool same(double a, double b) {
  return std::isnan(a) ? std::isnan(b) : bits(a) == bits(b);
}

TEST(FlightMath, EdgeCases) {
  const double pi = rp::fm::kPi;
  const double pio2 = 0x1.921fb54442d18p+0;
  const double pio4 = 0x1.921fb54442d18p-1;
  const double tpio4 = 0x1.2d97c7f3321d2p+1;
  const Edge table[] = {
      {"sin", 0.0, 0, 0.0},
      {"sin", -0.0, 0, -0.0},
      {"sin", kInf, 0, kNaN},
      {"sin", -kInf, 0, kNaN},
      {"sin", kNaN, 0, kNaN},
      {"sin", kDenorm, 0, kDenorm},
      {"sin", -kDenorm, 0, -kDenorm},
      {"sin", kMinNormal, 0, kMinNormal},
      {"sin", 0x1p-30, 0, 0x1p-30},
      {"cos", 0.0, 0, 1.0},
      {"cos", -0.0, 0, 1.0},
      {"cos", kInf, 0, kNaN},
      {"cos", -kInf, 0, kNaN},
      {"cos", kNaN, 0, kNaN},
      {"cos", kDenorm, 0, 1.0},
      {"tan", 0.0, 0, 0.0},
      {"tan", -0.0, 0, -0.0},
      {"tan", kInf, 0, kNaN},
      {"tan", -kInf, 0, kNaN},
      {"tan", kNaN, 0, kNaN},
      {"tan", -kDenorm, 0, -kDenorm},
      {"atan", 0.0, 0, 0.0},
      {"atan", -0.0, 0, -0.0},
      {"atan", kInf, 0, pio2},
      {"atan", -kInf, 0, -pio2},
      {"atan", kNaN, 0, kNaN},
      {"atan", kDenorm, 0, kDenorm},
      {"atan", 1.0, 0, pio4},
      {"atan", -1.0, 0, -pio4},
      {"atan", kMax, 0, pio2},
      {"asin", 0.0, 0, 0.0},
      {"asin", -0.0, 0, -0.0},
      {"asin", 1.0, 0, pio2},
      {"asin", -1.0, 0, -pio2},
      {"asin", 0x1.0000000000001p0, 0, kNaN},
      {"asin", -1.5, 0, kNaN},
      {"asin", kInf, 0, kNaN},
      {"asin", kNaN, 0, kNaN},
      {"asin", -kDenorm, 0, -kDenorm},
      {"acos", 1.0, 0, 0.0},
      {"acos", -1.0, 0, pi},
      {"acos", 0.0, 0, pio2},
      {"acos", -0.0, 0, pio2},
      {"acos", 2.0, 0, kNaN},
      {"acos", -kInf, 0, kNaN},
      {"acos", kNaN, 0, kNaN},
      // atan2, C99 F.9.1.4
      {"atan2", 0.0, 0.0, 0.0},
      {"atan2", -0.0, 0.0, -0.0},
      {"atan2", 0.0, -0.0, pi},
      {"atan2", -0.0, -0.0, -pi},
      {"atan2", 0.0, -1.0, pi},
      {"atan2", -0.0, -1.0, -pi},
      {"atan2", 0.0, 1.0, 0.0},
      {"atan2", -0.0, 1.0, -0.0},
      {"atan2", -1.0, 0.0, -pio2},
      {"atan2", -1.0, -0.0, -pio2},
      {"atan2", 1.0, 0.0, pio2},
      {"atan2", 1.0, -0.0, pio2},
      {"atan2", 1.0, -kInf, pi},
      {"atan2", -1.0, -kInf, -pi},
      {"atan2", 1.0, kInf, 0.0},
      {"atan2", -1.0, kInf, -0.0},
      {"atan2", kInf, 1.0, pio2},
      {"atan2", -kInf, -1.0, -pio2},
      {"atan2", kInf, -kInf, tpio4},
      {"atan2", -kInf, -kInf, -tpio4},
      {"atan2", kInf, kInf, pio4},
      {"atan2", -kInf, kInf, -pio4},
      {"atan2", kNaN, 1.0, kNaN},
      {"atan2", 1.0, kNaN, kNaN},
      {"atan2", kNaN, kNaN, kNaN},
      {"atan2", kInf, kNaN, kNaN},
      {"atan2", 1.0, 1.0, pio4},
      {"atan2", -1.0, -1.0, -tpio4},
      {"atan2", kDenorm, 1.0, kDenorm},
      {"atan2", -kDenorm, -1.0, -pi},
      {"atan2", kMax, kDenorm, pio2},
      {"atan2", kDenorm, kMax, 0.0},
      {"atan2", kDenorm, kDenorm, pio4},
  };
  for (const Edge& e : table) {
    const double got = call(e.fn, e.y, e.x);
    EXPECT_TRUE(same(got, e.want)) << e.fn << "(" << std::hexfloat << e.y << ", " << e.x
                                   << ") = " << got << ", want " << e.want;
  }
}

TEST(FlightMath, NaNPayloadPropagates) {
  const double snan_like = from_bits(0x7FF0000000001234ULL);
  const double qnan_neg = from_bits(0xFFF8000000005678ULL);
  EXPECT_EQ(bits(rp::fm::sin(snan_like)), 0x7FF8000000001234ULL);
  EXPECT_EQ(bits(rp::fm::cos(qnan_neg)), 0xFFF8000000005678ULL);
  EXPECT_EQ(bits(rp::fm::atan2(1.0, qnan_neg)), 0xFFF8000000005678ULL);
}

TEST(FlightMath, Degrees) {
  static_assert(rp::fm::deg2rad(180.0) == rp::fm::kPi, "deg2rad is exact at 180");
  static_assert(rp::fm::rad2deg(rp::fm::kPi) == 180.0, "rad2deg inverts at pi");
  EXPECT_LE(ulp_distance(rp::fm::deg2rad(30.0), rp::fm::kPi / 6.0), 1u);
  EXPECT_LE(ulp_distance(rp::fm::rad2deg(0.5), 0.5 * 180.0 / rp::fm::kPi), 1u);
}

TEST(FlightMath, HugeArgumentsReduceExactly) {
  // Payne-Hanek territory and both sides of the Cody-Waite/Payne-Hanek switch at 2^19.
  for (double x : {kMax, -kMax, 0x1p1000, 0x1.5p900, 1e300, 1e22, 0x1p19, 0x1p19 - 0x1p-33,
                   0x1.921fb54442d18p+19}) {
    EXPECT_LE(ulp_distance(rp::fm::sin(x), std::sin(x)), kMaxUlp) << std::hexfloat << x;
    EXPECT_LE(ulp_distance(rp::fm::cos(x), std::cos(x)), kMaxUlp) << std::hexfloat << x;
    EXPECT_LE(ulp_distance(rp::fm::tan(x), std::tan(x)), kMaxUlp) << std::hexfloat << x;
  }
  // 6381956970095103 * 2^797 is the double closest to a multiple of pi/2 (x - k pi/2 ~ 4.7e-19).
  // glibc 2.36 is 8 ulp off in cos and 14 ulp in tan there, so the reference is the correctly
  // rounded value from mpmath at 500 digits.
  const double x = 0x1.6ac5b262ca1ffp+849;
  EXPECT_EQ(bits(rp::fm::sin(x)), bits(1.0));
  EXPECT_LE(ulp_distance(rp::fm::cos(x), -0x1.14ae72e6ba22fp-61), 1u);
  EXPECT_LE(ulp_distance(rp::fm::tan(x), -0x1.d9ba9a7975636p+60), 1u);
  EXPECT_LE(ulp_distance(rp::fm::tan(-x), 0x1.d9ba9a7975636p+60), 1u);
}

}  // namespace
