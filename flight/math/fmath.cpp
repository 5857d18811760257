// Flight elementary functions (see fmath.hpp and docs/flight-math.md).
//
// Every result is computed from IEEE double +, -, *, / (and sqrt for asin/acos) in the order
// written here. Error-free transformations (two_sum, Dekker's two_prod) carry the rounding error
// of the critical steps as a second double, so each function rounds essentially once at the end.
// Coefficients and tables were derived for this project with mpmath (tools described in
// docs/flight-math.md); no code or coefficient table is taken from a public library.
#include "flight/math/fmath.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

// Belt and braces for -ffp-contract=off (set by flight/math/CMakeLists.txt): a build that forgets
// the flag, e.g. GCC in gnu++17 mode, would fuse a*b+c into fmadd on the PowerPC and change bits.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#if defined(__FAST_MATH__)
#error "fmath needs strict IEEE evaluation: do not build it with -ffast-math"
#endif

namespace rp::fm {
namespace {

// ---------------------------------------------------------------------------------------------
// Bits and constants

std::uint64_t to_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

constexpr std::uint64_t kSignMask = 0x8000000000000000ULL;
constexpr std::uint64_t kQuietBit = 0x0008000000000000ULL;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A fixed quiet NaN for invalid operations. Computing one (inf - inf, 0/0) is not portable:
// x86 SSE gives the negative default NaN, PowerPC the positive one.
double invalid() {
  return from_bits(0x7FF8000000000000ULL);
}

// NaN in, the same NaN (quieted) out, by bits so that the payload survives on every target.
double propagate(double nan) {
  return from_bits(to_bits(nan) | kQuietBit);
}

double with_sign_of(double magnitude, double sign_source) {
  return from_bits((to_bits(magnitude) & ~kSignMask) | (to_bits(sign_source) & kSignMask));
}

bool sign_bit(double x) {
  return (to_bits(x) & kSignMask) != 0;
}

// pi/2, pi as a sum of two doubles (hi = nearest double, lo = nearest double to the rest).
constexpr double kPio2Hi = 0x1.921fb54442d18p+0;
constexpr double kPio2Lo = 0x1.1a62633145c07p-54;
constexpr double kPiHi = 0x1.921fb54442d18p+1;
constexpr double kPiLo = 0x1.1a62633145c07p-53;
constexpr double kPio4 = 0x1.921fb54442d18p-1;   // nearest double to pi/4
constexpr double k3Pio4 = 0x1.2d97c7f3321d2p+1;  // nearest double to 3pi/4

// Below this magnitude sin x, tan x, asin x, atan x round to x and cos x to 1: the cubic term is
// under 2^-54 relative, less than half an ulp.
constexpr double kTiny = 0x1p-27;

// ---------------------------------------------------------------------------------------------
// Error-free transformations (valid in round-to-nearest without FMA contraction)

struct DD {
  double hi;
  double lo;
};

// a + b = s.hi + s.lo exactly, any magnitudes.
DD two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  const double e = (a - (s - bb)) + (b - bb);
  return {s, e};
}

// a + b = s.hi + s.lo exactly, requires |a| >= |b| (or a == 0).
DD fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// Veltkamp split: a = hi + lo with 26-bit halves. |a| must stay below 2^995 (no overflow).
DD split(double a) {
  const double c = 0x1.0000002p+27 * a;  // 2^27 + 1
  const double hi = c - (c - a);
  return {hi, a - hi};
}

// a * b = p.hi + p.lo exactly (Dekker), barring overflow/underflow of the partial products.
DD two_prod(double a, double b) {
  const double p = a * b;
  const DD as = split(a);
  const DD bs = split(b);
  const double e = (((as.hi * bs.hi - p) + as.hi * bs.lo) + as.lo * bs.hi) + as.lo * bs.lo;
  return {p, e};
}

// (n.hi + n.lo) / (d.hi + d.lo) to about 2^-104 relative, as hi + lo.
DD dd_div(DD n, DD d) {
  const double q = n.hi / d.hi;
  const DD p = two_prod(q, d.hi);
  const double rem = ((n.hi - p.hi) - p.lo) + (n.lo - q * d.lo);
  return fast_two_sum(q, rem / d.hi);
}

// ---------------------------------------------------------------------------------------------
// Argument reduction for sin/cos/tan: |x| = k*pi/2 + (hi + lo), |hi + lo| <= pi/4 (+ a hair).

struct Reduced {
  unsigned quadrant;  // k mod 4
  double hi;
  double lo;
};

// Cody-Waite: pi/2 = P1 + P2 + P3 + P4 where P1..P3 have 33 significant bits (P3 fewer), so
// k*P1, k*P2, k*P3 are exact for k < 2^20; P4 carries pi/2 on to ~2^-157.
constexpr double kPio2P1 = 0x1.921fb544p+0;
constexpr double kPio2P2 = 0x1.0b4611a6p-34;
constexpr double kPio2P3 = 0x1.3198a2ep-69;
constexpr double kPio2P4 = 0x1.b839a252049c1p-104;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kCodyWaiteLimit = 0x1p19;

Reduced reduce_cody_waite(double ax) {
  // Nearest k by truncation of a positive value (no std::floor: glibc's PowerPC floor switches
  // rounding modes); k < 2^19 fits an int exactly.
  const double fk = static_cast<double>(static_cast<int>(ax * kTwoOverPi + 0.5));
  // ax - k*P1 is exact: both are multiples of 2^-53 and the difference is below 1.
  const double a = ax - fk * kPio2P1;
  const DD s1 = two_sum(a, -(fk * kPio2P2));
  const DD s2 = two_sum(s1.hi, -(fk * kPio2P3));
  const double lo = (s1.lo + s2.lo) - fk * kPio2P4;
  const DD r = two_sum(s2.hi, lo);
  return {static_cast<unsigned>(fk) & 3u, r.hi, r.lo};
}

// Bits of 2/pi after the binary point, 32 per word, most significant first (mpmath, 400 digits).
// 40 words cover the largest exponent (bit 970) plus the 192-bit window used below.
constexpr std::uint32_t kTwoOverPiBits[40] = {
    0xA2F9836E, 0x4E441529, 0xFC2757D1, 0xF534DDC0, 0xDB629599, 0x3C439041, 0xFE5163AB, 0xDEBBC561,
    0xB7246E3A, 0x424DD2E0, 0x06492EEA, 0x09D1921C, 0xFE1DEB1C, 0xB129A73E, 0xE88235F5, 0x2EBB4484,
    0xE99C7026, 0xB45F7E41, 0x3991D639, 0x835339F4, 0x9C845F8B, 0xBDF9283B, 0x1FF897FF, 0xDE05980F,
    0xEF2F118B, 0x5A0A6D1F, 0x6D367ECF, 0x27CB09B7, 0x4F463F66, 0x9E5FEA2D, 0x7527BAC7, 0xEBE5F17B,
    0x3D0739F7, 0x8A5292EA, 0x6BFB5FB1, 0x1F8D5D08, 0x56033046, 0xFC7B6BAB, 0xF0CFBC20, 0x9AF4361D};

// Word j (from the top) of the 2/pi bits starting at bit offset `off` (0 = first bit after the
// point).
std::uint32_t two_over_pi_word(int off, int j) {
  const int w = off / 32 + j;
  const int s = off % 32;
  const std::uint32_t a = kTwoOverPiBits[w];
  if (s == 0) return a;
  return (a << s) | (kTwoOverPiBits[w + 1] >> (32 - s));
}

// 32 bits [pos, pos+32) of a little-endian multi-word integer; bits outside it read as zero.
std::uint32_t bits32(const std::uint32_t* v, int nwords, int pos) {
  const int w = (pos >= 0) ? pos / 32 : -((31 - pos) / 32);  // floor(pos / 32)
  const int s = pos - 32 * w;
  const std::uint32_t lo = (w >= 0 && w < nwords) ? v[w] : 0u;
  const std::uint32_t hi = (w + 1 >= 0 && w + 1 < nwords) ? v[w + 1] : 0u;
  return (s == 0) ? lo : (lo >> s) | (hi << (32 - s));
}

std::uint64_t bits64(const std::uint32_t* v, int nwords, int pos) {
  return (static_cast<std::uint64_t>(bits32(v, nwords, pos + 32)) << 32) | bits32(v, nwords, pos);
}

// 2^e for -1022 <= e <= 1023, exactly.
double pow2(int e) {
  return from_bits(static_cast<std::uint64_t>(e + 1023) << 52);
}

// n < 2^53 to double, exactly, from two 32-bit halves (avoids libgcc's 64-bit conversion on the
// 32-bit target, which is written with fmadd).
double u53_to_double(std::uint64_t n) {
  return static_cast<double>(static_cast<std::uint32_t>(n >> 32)) * 0x1p32 +
         static_cast<double>(static_cast<std::uint32_t>(n));
}

// Payne-Hanek: ax = m * 2^e (m a 53-bit integer). ax * 2/pi mod 4 only needs the 2/pi bits from
// weight 2^(1-e) down: earlier bits make m * bit a multiple of 4. A 192-bit window of those bits
// times m gives the quadrant and a fraction with >= 120 significant bits even for the doubles
// closest to a multiple of pi/2 (|r| > 2^-62), which is then scaled by pi/2 in double-double.
Reduced reduce_payne_hanek(double ax) {
  const std::uint64_t b = to_bits(ax);
  const int e = static_cast<int>(b >> 52) - 1075;  // ax >= 2^19: normal, e >= -33
  const std::uint64_t m = (b & 0x000FFFFFFFFFFFFFULL) | 0x0010000000000000ULL;

  const int first = (e - 1 > 1) ? e - 1 : 1;  // index (1-based) of the first 2/pi bit needed
  std::uint32_t win[6];                       // little-endian window
  for (int j = 0; j < 6; ++j) win[5 - j] = two_over_pi_word(first - 1, j);

  // prod = m * win, 8 little-endian words; value = prod * 2^(e - first - 191).
  const std::uint32_t mw[2] = {static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(m >> 32)};
  std::uint32_t prod[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (int j = 0; j < 6; ++j) {
    std::uint64_t carry = 0;
    for (int i = 0; i < 2; ++i) {
      const std::uint64_t t = static_cast<std::uint64_t>(mw[i]) * win[j] + prod[i + j] + carry;
      prod[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    prod[j + 2] = static_cast<std::uint32_t>(carry);
  }

  const int point = first + 191 - e;  // bit position of weight 2^0 in prod
  unsigned quadrant = bits32(prod, 8, point) & 3u;
  std::uint32_t frac[6];  // the 192 bits below the point, value frac * 2^-192
  for (int j = 0; j < 6; ++j) frac[j] = bits32(prod, 8, point - 192 + 32 * j);

  // Round to the nearest quadrant: a fraction >= 1/2 becomes (fraction - 1), negative.
  const bool negative = (frac[5] >> 31) != 0;
  if (negative) {
    quadrant = (quadrant + 1u) & 3u;
    std::uint64_t borrow = 0;  // frac = 2^192 - frac
    for (int j = 0; j < 6; ++j) {
      const std::uint64_t t = 0ULL - frac[j] - borrow;
      frac[j] = static_cast<std::uint32_t>(t);
      borrow = (t >> 32) & 1u;
    }
  }

  int lead = 5;  // most significant non-zero word, then one above its leading set bit
  while (lead >= 0 && frac[lead] == 0) --lead;
  if (lead < 0) return {quadrant, 0.0, 0.0};  // cannot happen for finite doubles (pi irrational)
  int top = 32 * lead + 32;
  for (std::uint32_t w = frac[lead]; (w & 0x80000000u) == 0; w <<= 1) --top;

  // 106 leading bits as hi (53) + lo (53); the truncation is below 2^-106 relative.
  const std::uint64_t w0 = bits64(frac, 6, top - 64);
  const std::uint64_t w1 = bits64(frac, 6, top - 128);
  const double fhi = u53_to_double(w0 >> 11) * pow2(top - 53 - 192);
  const double flo = u53_to_double(((w0 & 0x7FFULL) << 42) | (w1 >> 22)) * pow2(top - 106 - 192);

  const DD p = two_prod(fhi, kPio2Hi);
  const double lo = p.lo + (fhi * kPio2Lo + flo * kPio2Hi);
  DD r = fast_two_sum(p.hi, lo);
  if (negative) r = {-r.hi, -r.lo};
  return {quadrant, r.hi, r.lo};
}

Reduced reduce(double ax) {
  if (ax <= kPio4) return {0u, ax, 0.0};
  if (ax < kCodyWaiteLimit) return reduce_cody_waite(ax);
  return reduce_payne_hanek(ax);
}

// ---------------------------------------------------------------------------------------------
// sin/cos kernels on |r| <= pi/4 (+2^-20), input r = hi + lo.
//
// sin r = r + r z S(z), z = r^2; cos r = 1 - z/2 + z^2 C(z). S and C are minimax polynomials for
// relative error on z in [0, (pi/4 + 2^-20)^2], degree 6 and 5 (Remez exchange in mpmath); with
// the coefficients rounded to double their relative error is below 2^-54, which the small
// weight of the correction terms (<= 0.1 and <= 0.02) shrinks to below 2^-57 in the result.
// (kS0's own rounding, 2^-55 relative, is likewise weighted by z/6.)

constexpr double kS0 = -0x1.5555555555555p-3;  // leading coefficient of S, ~ -1/6

double poly_sin_tail(double z) {  // (S(z) - kS0) / z
  constexpr double s1 = 0x1.1111111111110p-7;
  constexpr double s2 = -0x1.a01a01a01992ap-13;
  constexpr double s3 = 0x1.71de3a545f19ap-19;
  constexpr double s4 = -0x1.ae64541073d77p-26;
  constexpr double s5 = 0x1.61217d6031f85p-33;
  constexpr double s6 = -0x1.ab16ed41c2463p-41;
  return s1 + z * (s2 + z * (s3 + z * (s4 + z * (s5 + z * s6))));
}

double poly_cos(double z) {
  constexpr double c0 = 0x1.5555555555555p-5;
  constexpr double c1 = -0x1.6c16c16c16962p-10;
  constexpr double c2 = 0x1.a01a019f4dc9bp-16;
  constexpr double c3 = -0x1.27e4fa16d4cc2p-22;
  constexpr double c4 = 0x1.1eeb67f7531abp-29;
  constexpr double c5 = -0x1.907d0693a993ep-37;
  return c0 + z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * c5))));
}

// sin(hi + lo) = sin(hi) + lo cos(hi) to first order; cos(hi) ~ 1 - z/2 is needed because lo
// may be half an ulp of hi. The cubic term -r^3/6 is up to a tenth of the result, so it is
// formed exactly (r^2, r^3 and the product with kS0 by two_prod): rounding it as one double
// would add ~0.3 ulp. The higher terms are under 0.3% of the result and need no care.
DD sin_kernel(double r, double rr) {
  const DD z = two_prod(r, r);
  const DD r3 = two_prod(r, z.hi);  // r^3 = r3.hi + r3.lo + r z.lo
  const DD lead = two_prod(r3.hi, kS0);
  const double rest = (r3.hi * z.hi) * poly_sin_tail(z.hi) + ((r3.lo + r * z.lo) * kS0 + lead.lo);
  const double corr = rr * (1.0 - 0.5 * z.hi);
  const DD s = fast_two_sum(r, lead.hi);
  return fast_two_sum(s.hi, s.lo + (rest + corr));
}

// cos(hi + lo) = cos(hi) - lo sin(hi). r^2 is taken exactly so that 1 - r^2/2, the dominant
// term, rounds only once.
DD cos_kernel(double r, double rr) {
  const DD z = two_prod(r, r);
  const double hz = 0.5 * z.hi;
  const double w = 1.0 - hz;
  const double err = (1.0 - w) - hz;  // exact: both differences are Sterbenz cases
  const double tail = err + ((z.hi * z.hi) * poly_cos(z.hi) - (0.5 * z.lo + r * rr));
  return fast_two_sum(w, tail);
}

// ---------------------------------------------------------------------------------------------
// atan core: c + sign * atan(t) for 0 <= t = t_hi + t_lo <= 1, c a double-double constant.
//
// atan t = atan(i/16) + atan(u), u = (t - i/16) / (1 + t i/16), i = round(16 t), so |u| <= 1/32
// and the Taylor series to u^11 is exact to 2^-63 relative. atan(i/16) is tabulated as
// double-double (mpmath); u is formed in double-double, and all large terms are summed with
// two_sum so the result rounds once.

constexpr DD kAtanTable[17] = {
    {0x0.0p+0, 0x0.0p+0},
    {0x1.ff55bb72cfdeap-5, -0x1.c934d86d23f1dp-60},
    {0x1.fd5ba9aac2f6ep-4, -0x1.cd37686760c17p-59},
    {0x1.7b97b4bce5b02p-3, 0x1.347b0b4f881cap-58},
    {0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
    {0x1.362773707ebccp-2, -0x1.963a544b672d8p-57},
    {0x1.6f61941e4def1p-2, -0x1.c63aae6f6e918p-56},
    {0x1.a64eec3cc23fdp-2, -0x1.24dec1b50b7ffp-56},
    {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
    {0x1.0657e94db30d0p-1, -0x1.d5b495f6349e6p-56},
    {0x1.1e00babdefeb4p-1, -0x1.928df287a668fp-58},
    {0x1.345f01cce37bbp-1, 0x1.1021137c71102p-55},
    {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56},
    {0x1.5d58987169b18p-1, 0x1.0028e4bc5e7cap-57},
    {0x1.700a7c5784634p-1, -0x1.8c34d25aadef6p-56},
    {0x1.819d0b7158a4dp-1, -0x1.bf76229d3b917p-56},
    {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55},
};

double poly_atan(double z) {  // (atan(u)/u - 1)/z, Taylor: -1/3 + z/5 - z^2/7 + z^3/9 - z^4/11
  return -1.0 / 3.0 + z * (1.0 / 5.0 + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0))));
}

double atan_core(DD t, DD c, double sign) {
  const int i = static_cast<int>(t.hi * 16.0 + 0.5);
  const double ci = i * 0.0625;
  const DD num = {t.hi - ci, t.lo};  // t.hi - ci is exact (Sterbenz, or ci == 0)
  const DD tc = two_prod(t.hi, ci);
  const double den_hi = 1.0 + tc.hi;
  const double den_lo = ((1.0 - den_hi) + tc.hi) + (tc.lo + t.lo * ci);
  const DD u = dd_div(num, {den_hi, den_lo});

  const double z = u.hi * u.hi;
  const double p = (u.hi * z) * poly_atan(z);
  const DD s1 = two_sum(c.hi, sign * kAtanTable[i].hi);
  const DD s2 = two_sum(s1.hi, sign * u.hi);
  const double tail = (s1.lo + s2.lo) + (c.lo + sign * ((kAtanTable[i].lo + u.lo) + p));
  return s2.hi + tail;
}

// 1/a as double-double, for 1 <= a < 2^60.
DD recip(double a) {
  const double y = 1.0 / a;
  const DD p = two_prod(y, a);
  return {y, y * ((1.0 - p.hi) - p.lo)};
}

// num/den (0 < num <= den, both finite) as double-double. Tiny quotients are returned as one
// correctly rounded division (the low part no longer matters, and may underflow); otherwise both
// are scaled by a power of two to keep Dekker's products clear of overflow and underflow.
DD ratio(double num, double den) {
  const int en = static_cast<int>(to_bits(num) >> 52);
  const int ed = static_cast<int>(to_bits(den) >> 52);
  if (ed - en > 62) return {num / den, 0.0};
  if (den > 0x1p500) {
    num *= 0x1p-600;
    den *= 0x1p-600;
  } else if (den < 0x1p-500) {
    num *= 0x1p600;
    den *= 0x1p600;
  }
  const double q = num / den;
  const DD p = two_prod(q, den);
  return {q, ((num - p.hi) - p.lo) / den};
}

// ---------------------------------------------------------------------------------------------
// asin kernel: asin w = w + w z R(z), z = w^2 <= 1/4. R is a minimax polynomial for relative
// error on [0, 1/4] (Remez exchange in mpmath), degree 12; rounded to double its relative error
// is 2^-53, weighted by z R <= 0.05 in the result. As in sin_kernel, the leading w^3 kA0 term
// (up to 8% of the result after the half-angle doubling) is formed exactly.

constexpr double kA0 = 0x1.5555555555556p-3;  // R(0) ~ 1/6

double poly_asin_tail(double z) {  // (R(z) - kA0) / z
  constexpr double a1 = 0x1.3333333332e84p-4;
  constexpr double a2 = 0x1.6db6db6e387efp-5;
  constexpr double a3 = 0x1.f1c71c19d687cp-6;
  constexpr double a4 = 0x1.6e8bb25d9c092p-6;
  constexpr double a5 = 0x1.1c4d28730e581p-6;
  constexpr double a6 = 0x1.c9d08ac38f29bp-7;
  constexpr double a7 = 0x1.7817e3d077db8p-7;
  constexpr double a8 = 0x1.529dca730b597p-7;
  constexpr double a9 = 0x1.62a77ade765a8p-8;
  constexpr double a10 = 0x1.1f190b13f9c2fp-6;
  constexpr double a11 = -0x1.ecc904c0ef52cp-7;
  constexpr double a12 = 0x1.d936aeadef148p-6;
  return a1 +
         z * (a2 +
              z * (a3 +
                   z * (a4 +
                        z * (a5 +
                             z * (a6 +
                                  z * (a7 +
                                       z * (a8 + z * (a9 + z * (a10 + z * (a11 + z * a12))))))))));
}

// asin(w.hi + w.lo) - w.hi = lead + rest, |w| <= 1/2. lead is the exact double nearest
// w.hi^3 kA0; rest holds everything else, including w.lo (1 + w^2/2) (first order).
struct AsinTail {
  double lead;
  double rest;
};

AsinTail asin_tail(DD w) {
  const DD z = two_prod(w.hi, w.hi);
  const DD w3 = two_prod(w.hi, z.hi);  // w^3 = w3.hi + w3.lo + w z.lo
  const DD lead = two_prod(w3.hi, kA0);
  const double higher = (w3.hi * z.hi) * poly_asin_tail(z.hi);
  const double rest =
      (higher + ((w3.lo + w.hi * z.lo) * kA0 + lead.lo)) + w.lo * (1.0 + 0.5 * z.hi);
  return {lead.hi, rest};
}

// sqrt(v) as double-double, 0 <= v <= 1/4 (v - hi^2 is exact by Sterbenz).
DD sqrt_dd(double v) {
  const double hi = std::sqrt(v);
  if (hi == 0.0) return {0.0, 0.0};
  const DD sq = two_prod(hi, hi);
  return {hi, ((v - sq.hi) - sq.lo) / (2.0 * hi)};
}

// For 1/2 < |x| <= 1: asin|x| = pi/2 - 2 asin w and acos|x| = 2 asin w with w = sqrt((1-|x|)/2);
// asin w = w.hi + lead + rest.
struct HalfAngle {
  double w;
  double lead;
  double rest;
};

HalfAngle half_angle(double ax) {
  const DD w = sqrt_dd(0.5 * (1.0 - ax));  // 1 - ax exact (Sterbenz), halving exact
  const AsinTail t = asin_tail(w);
  return {w.hi, t.lead, t.rest};
}

// c - 2 asin w, for c = pi/2 (asin) or pi (acos of negative x).
double minus_twice(DD c, const HalfAngle& h) {
  const DD s1 = two_sum(c.hi, -2.0 * h.w);
  const DD s2 = two_sum(s1.hi, -2.0 * h.lead);
  return s2.hi + ((s1.lo + s2.lo) + (c.lo - 2.0 * h.rest));
}

bool is_nan(double x) {
  return x != x;
}

}  // namespace

// -----------------------------------------------------------------------------------------------
// Public functions

double sin(double x) {
  const double ax = std::fabs(x);
  if (is_nan(x)) return propagate(x);
  if (ax == kInf) return invalid();
  if (ax < kTiny) return x;  // keeps -0 and subnormals exact
  const Reduced r = reduce(ax);
  const DD v = (r.quadrant & 1u) ? cos_kernel(r.hi, r.lo) : sin_kernel(r.hi, r.lo);
  const double s = (r.quadrant & 2u) ? -v.hi : v.hi;
  return sign_bit(x) ? -s : s;
}

double cos(double x) {
  const double ax = std::fabs(x);
  if (is_nan(x)) return propagate(x);
  if (ax == kInf) return invalid();
  if (ax < kTiny) return 1.0;
  const Reduced r = reduce(ax);
  const DD v = (r.quadrant & 1u) ? sin_kernel(r.hi, r.lo) : cos_kernel(r.hi, r.lo);
  return ((r.quadrant + 1u) & 2u) ? -v.hi : v.hi;  // quadrants 1 and 2 are negative
}

void sincos(double x, double* s, double* c) {
  const double ax = std::fabs(x);
  if (is_nan(x)) {
    *s = *c = propagate(x);
    return;
  }
  if (ax == kInf) {
    *s = *c = invalid();
    return;
  }
  if (ax < kTiny) {
    *s = x;
    *c = 1.0;
    return;
  }
  const Reduced r = reduce(ax);
  const double sk = sin_kernel(r.hi, r.lo).hi;
  const double ck = cos_kernel(r.hi, r.lo).hi;
  const double sv = (r.quadrant & 1u) ? ck : sk;
  const double cv = (r.quadrant & 1u) ? sk : ck;
  const double sq = (r.quadrant & 2u) ? -sv : sv;
  *s = sign_bit(x) ? -sq : sq;
  *c = ((r.quadrant + 1u) & 2u) ? -cv : cv;
}

// tan r = sin r / cos r with both kernels in double-double and a double-double division: the
// result rounds once, to within about 0.6 ulp. Odd quadrants give -cos r / sin r.
double tan(double x) {
  const double ax = std::fabs(x);
  if (is_nan(x)) return propagate(x);
  if (ax == kInf) return invalid();
  if (ax < kTiny) return x;
  const Reduced r = reduce(ax);
  const DD s = sin_kernel(r.hi, r.lo);
  const DD c = cos_kernel(r.hi, r.lo);
  const double t = (r.quadrant & 1u) ? -dd_div(c, s).hi : dd_div(s, c).hi;
  return sign_bit(x) ? -t : t;
}

double atan(double x) {
  const double ax = std::fabs(x);
  if (is_nan(x)) return propagate(x);
  if (ax < kTiny) return x;
  double a;
  if (ax <= 1.0) {
    a = atan_core({ax, 0.0}, {0.0, 0.0}, 1.0);
  } else if (ax < 0x1p60) {
    a = atan_core(recip(ax), {kPio2Hi, kPio2Lo}, -1.0);  // pi/2 - atan(1/|x|)
  } else {
    a = kPio2Hi;  // pi/2 - 1/|x| rounds to the double nearest pi/2 (infinity included)
  }
  return sign_bit(x) ? -a : a;
}

double atan2(double y, double x) {
  if (is_nan(y)) return propagate(y);
  if (is_nan(x)) return propagate(x);
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  double a;
  if (ay == 0.0) {
    a = sign_bit(x) ? kPiHi : 0.0;  // atan2(+-0, +-0 or x) per Annex F
  } else if (ay == kInf) {
    a = (ax == kInf) ? (sign_bit(x) ? k3Pio4 : kPio4) : kPio2Hi;
  } else if (ax == kInf) {
    a = sign_bit(x) ? kPiHi : 0.0;
  } else if (ax == 0.0) {
    a = kPio2Hi;
  } else if (ay <= ax) {  // atan(ay/ax), or pi - that for x < 0
    a = sign_bit(x) ? atan_core(ratio(ay, ax), {kPiHi, kPiLo}, -1.0)
                    : atan_core(ratio(ay, ax), {0.0, 0.0}, 1.0);
  } else {  // pi/2 -+ atan(ax/ay)
    a = atan_core(ratio(ax, ay), {kPio2Hi, kPio2Lo}, sign_bit(x) ? 1.0 : -1.0);
  }
  return with_sign_of(a, y);
}

double asin(double x) {
  const double ax = std::fabs(x);
  if (is_nan(x)) return propagate(x);
  if (ax > 1.0) return invalid();
  if (ax < kTiny) return x;
  double a;
  if (ax <= 0.5) {
    const AsinTail t = asin_tail({ax, 0.0});
    const DD s = fast_two_sum(ax, t.lead);
    a = s.hi + (s.lo + t.rest);
  } else {
    a = minus_twice({kPio2Hi, kPio2Lo}, half_angle(ax));
  }
  return sign_bit(x) ? -a : a;
}

double acos(double x) {
  const double ax = std::fabs(x);
  if (is_nan(x)) return propagate(x);
  if (ax > 1.0) return invalid();
  if (ax <= 0.5) {  // pi/2 - asin x; the result is >= pi/3, so asin's tail needs no extra care
    const double z = x * x;
    const double p = (x * z) * (kA0 + z * poly_asin_tail(z));
    const DD s1 = two_sum(kPio2Hi, -x);
    const DD s2 = two_sum(s1.hi, -p);
    return s2.hi + ((s1.lo + s2.lo) + kPio2Lo);
  }
  const HalfAngle h = half_angle(ax);
  if (sign_bit(x)) return minus_twice({kPiHi, kPiLo}, h);
  const DD s = fast_two_sum(h.w, h.lead);
  return 2.0 * (s.hi + (s.lo + h.rest));
}

}  // namespace rp::fm
