#pragma once
// Standard normal variates from std::mt19937_64 with our own transform. The standard fixes the
// generator's output sequence but not std::normal_distribution's algorithm, so runs would differ
// between standard libraries; Box-Muller on the top 53 bits of each word is the same everywhere
// (given the same libm for log/sqrt/cos).
#include <cmath>
#include <cstdint>
#include <random>

namespace rp::ground {

class GaussianRng {
 public:
  explicit GaussianRng(std::uint64_t seed) : gen_(seed) {}

  // Uniform in [0, 1): the top 53 bits of one 64-bit word.
  double uniform() { return static_cast<double>(gen_() >> 11) * (1.0 / 9007199254740992.0); }

  // N(0, 1). Box-Muller yields two variates per pair of uniforms; the second is kept for the next
  // call so the stream depends only on the seed and the number of calls.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace rp::ground
