#pragma once
// Seeded random numbers with our own distributions: std::uniform_real_distribution and friends are
// implementation-defined, and terrains must be identical on every standard library.
#include <cstdint>
#include <random>

namespace rp::ground {

// SplitMix64 finaliser: a well-mixed 64-bit hash, used to derive per-tile seeds and noise lattice
// values from (seed, indices) without any generator state.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline std::uint64_t hash_combine(std::uint64_t h, std::uint64_t v) {
  return mix64(h ^ mix64(v));
}

// Top 53 bits of a 64-bit word as a double in [0, 1).
inline double unit_from_bits(std::uint64_t u) {
  return static_cast<double>(u >> 11) * (1.0 / 9007199254740992.0);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return unit_from_bits(gen_()); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // (0, 1]: safe to take the log of.
  double uniform_open0() { return 1.0 - uniform(); }

 private:
  std::mt19937_64 gen_;  // its output sequence is fixed by the standard, unlike the distributions
};

}  // namespace rp::ground
