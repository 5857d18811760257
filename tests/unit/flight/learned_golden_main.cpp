// learned_golden MODEL GOLDEN: the flight's inference against PyTorch's logits
// (learned_golden.hpp); exit 0 within |dlogit| <= 1e-4 (1 + |logit|) everywhere, 1 outside it, 2
// unreadable input.
#include <cstdio>

#include "learned_golden.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: learned_golden MODEL GOLDEN\n");
    return 2;
  }
  rp::flight::golden::Golden g;
  rp::flight::golden::Comparison c;
  std::string error;
  if (!rp::flight::golden::read_golden(argv[2], g, error) ||
      !rp::flight::golden::compare(argv[1], g, 1e-4, c, error)) {
    std::fprintf(stderr, "learned_golden: %s\n", error.c_str());
    return 2;
  }
  std::printf("%zu logits, %zu outside 1e-4 (1 + |logit|), max |d| / (1 + |logit|) = %.3g\n",
              c.compared, c.outside, c.max_excess);
  return c.outside == 0 && c.compared > 0 ? 0 : 1;
}
