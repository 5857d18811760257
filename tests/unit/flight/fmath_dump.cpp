// Prints rp::fm results as hex bit patterns, one line per result, for a fixed sample set.
//
// Built for the host and for the PowerPC 750; a ctest runs both (the latter under
// qemu-ppc -cpu 750) and requires byte-identical output. No gtest and no libm trig here: glibc's
// PowerPC trig dies with SIGILL under qemu-ppc 7.2. Samples come from an integer generator so
// that both builds see the same inputs without any floating-point library call.
//
// Line format: "<fn> <arg bits> [<arg2 bits>] <result bits> [<result2 bits>]", all %016llx.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "flight/math/fmath.hpp"

// The sample generator's lo + (hi - lo) * u must not become a fused multiply-add on one target.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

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

// splitmix64: a fixed integer sequence, identical on every target.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi): 53 random bits scaled; exact operations only up to the final affine map.
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(next() >> 11) * 0x1p-53;
    return lo + (hi - lo) * u;
  }
  // Random sign, exponent uniform in [emin, emax] (biased fields), random mantissa.
  double log_spaced(int emin, int emax) {
    const std::uint64_t r = next();
    const std::uint64_t e = static_cast<std::uint64_t>(emin) + (r >> 32) % (emax - emin + 1);
    return from_bits((r & 0x8000000000000000ULL) | (e << 52) | (next() & 0x000FFFFFFFFFFFFFULL));
  }
};

unsigned long long u(double x) {
  return static_cast<unsigned long long>(bits(x));
}

constexpr std::size_t kRawEdges = 32;

// Values every function must get right: zeros, infinities, NaNs with payloads, subnormals,
// boundaries of the algorithms' ranges and their neighbours.
std::vector<double> edge_cases() {
  const std::uint64_t raw[] = {
      0x0000000000000000ULL, 0x8000000000000000ULL,  // +-0
      0x7FF0000000000000ULL, 0xFFF0000000000000ULL,  // +-inf
      0x7FF8000000000000ULL, 0xFFF8000000000000ULL,  // quiet NaNs
      0x7FF0000000000001ULL, 0x7FF4000000001234ULL,  // signalling NaNs with payload
      0xFFF800000000ABCDULL,                         // negative quiet NaN with payload
      0x0000000000000001ULL, 0x8000000000000001ULL,  // +-denorm_min
      0x000FFFFFFFFFFFFFULL, 0x0010000000000000ULL,  // largest subnormal, smallest normal
      0x7FEFFFFFFFFFFFFFULL, 0xFFEFFFFFFFFFFFFFULL,  // +-max
      0x3FF0000000000000ULL, 0x3FEFFFFFFFFFFFFFULL, 0x3FF0000000000001ULL,  // 1 and neighbours
      0xBFF0000000000000ULL, 0xBFEFFFFFFFFFFFFFULL, 0xBFF0000000000001ULL,  // -1 and neighbours
      0x3FE0000000000000ULL, 0x3FDFFFFFFFFFFFFFULL, 0x3FE0000000000001ULL,  // 0.5 and neighbours
      0x3FB0000000000000ULL, 0x3FA0000000000000ULL,  // 1/16, 1/32 (atan table steps)
      0x3E40000000000000ULL, 0x3E3FFFFFFFFFFFFFULL,  // 2^-27 (tiny threshold) and below
      0x4120000000000000ULL, 0x411FFFFFFFFFFFFFULL,  // 2^19 (reduction switch) and below
      0x43B0000000000000ULL,                         // 2^60
      0x7B76AC5B262CA1FFULL,                         // 6381956970095103 * 2^797 (closest to k pi/2)
  };
  static_assert(sizeof raw / sizeof raw[0] == kRawEdges, "kRawEdges counts the table");
  std::vector<double> v;
  for (std::uint64_t b : raw) v.push_back(from_bits(b));
  // Near multiples of pi/4 (octant and quadrant boundaries), a few ulp either side.
  const double pio4 = rp::fm::kPi / 4.0;
  for (int k = -40; k <= 40; ++k) {
    const std::uint64_t c = bits(k * pio4);
    for (int d = -2; d <= 2; ++d) v.push_back(from_bits(c + d));
  }
  return v;
}

std::vector<double> unary_samples(std::uint64_t seed, double lo, double hi, int emin, int emax) {
  std::vector<double> v = edge_cases();
  Rng rng{seed};
  for (int i = 0; i < 6000; ++i) v.push_back(rng.uniform(lo, hi));
  for (int i = 0; i < 4000; ++i) v.push_back(rng.log_spaced(emin, emax));
  for (int i = 0; i < 2000; ++i) v.push_back(from_bits(rng.next()));  // anything at all
  return v;
}

void dump_unary(const char* name, double (*f)(double), const std::vector<double>& xs) {
  for (double x : xs) std::printf("%s %016llx %016llx\n", name, u(x), u(f(x)));
}

}  // namespace

int main() {
  const double pi = rp::fm::kPi;
  const std::vector<double> trig = unary_samples(1, -4.0 * pi, 4.0 * pi, 0, 2046);
  dump_unary("sin", rp::fm::sin, trig);
  dump_unary("cos", rp::fm::cos, trig);
  dump_unary("tan", rp::fm::tan, trig);
  for (double x : trig) {
    double s, c;
    rp::fm::sincos(x, &s, &c);
    std::printf("sincos %016llx %016llx %016llx\n", u(x), u(s), u(c));
  }

  const std::vector<double> inv = unary_samples(2, -1.0, 1.0, 0, 1023);
  dump_unary("asin", rp::fm::asin, inv);
  dump_unary("acos", rp::fm::acos, inv);
  dump_unary("atan", rp::fm::atan, unary_samples(3, -16.0, 16.0, 0, 2046));

  // atan2: the special values crossed with all edge cases, then random pairs of both kinds.
  const std::vector<double> e = edge_cases();
  for (std::size_t i = 0; i < kRawEdges; ++i) {
    const double y = e[i];
    for (double x : e)
      std::printf("atan2 %016llx %016llx %016llx\n", u(y), u(x), u(rp::fm::atan2(y, x)));
  }
  Rng rng{4};
  for (int i = 0; i < 10000; ++i) {
    const double y = rng.uniform(-10.0, 10.0);
    const double x = rng.uniform(-10.0, 10.0);
    std::printf("atan2 %016llx %016llx %016llx\n", u(y), u(x), u(rp::fm::atan2(y, x)));
  }
  for (int i = 0; i < 10000; ++i) {
    const double y = rng.log_spaced(0, 2046);
    const double x = rng.log_spaced(0, 2046);
    std::printf("atan2 %016llx %016llx %016llx\n", u(y), u(x), u(rp::fm::atan2(y, x)));
  }
  return 0;
}
