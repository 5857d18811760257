#pragma once
// Single <-> double conversions the way the load/store instructions do them: bit moves defined by
// the architecture (Book I, "Floating-Point Load/Store"), no rounding and no NaN quieting.
#include <cstdint>

namespace rp::emu {

// lfs: a single-precision word to the double-precision register format.
inline uint64_t single_to_double_bits(uint32_t w) {
  const uint32_t exp = (w >> 23) & 0xFF;
  const uint64_t sign = uint64_t{w >> 31} << 63;
  uint64_t frac = w & 0x7FFFFF;
  if (exp == 0xFF) return sign | (uint64_t{0x7FF} << 52) | (frac << 29);  // inf / NaN, unquieted
  if (exp != 0) return sign | (uint64_t{exp - 127 + 1023} << 52) | (frac << 29);
  if (frac == 0) return sign;  // +-0
  int e = 1 - 127;             // denormal: normalise
  while (!(frac & 0x800000)) {
    frac <<= 1;
    --e;
  }
  return sign | (uint64_t(e + 1023) << 52) | ((frac & 0x7FFFFF) << 29);
}

// stfs: the register's double to a single word. Values in single range (as every single-precision
// result is) keep their top bits; smaller ones are denormalised; the rest is undefined in the
// architecture and we truncate.
inline uint32_t double_to_single_bits(uint64_t d) {
  const uint32_t exp = (d >> 52) & 0x7FF;
  const uint32_t sign_and_top = static_cast<uint32_t>((d >> 32) & 0xC0000000u);
  if (exp > 896 || (d & 0x7FFFFFFFFFFFFFFFull) == 0) {
    return sign_and_top | static_cast<uint32_t>((d >> 29) & 0x3FFFFFFF);
  }
  if (exp >= 874) {
    uint64_t frac = (d & 0xFFFFFFFFFFFFFull) | (1ull << 52);
    frac >>= (897 - exp);
    return static_cast<uint32_t>((d >> 32) & 0x80000000u) | static_cast<uint32_t>(frac >> 29);
  }
  return static_cast<uint32_t>((d >> 32) & 0x80000000u);
}

}  // namespace rp::emu
