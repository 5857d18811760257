// plain(): numbers in messages as people write them (strict_yaml.hpp). A file of its own so that
// roverpil-emu can carry it without the YAML reader.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ground/ops/strict_yaml.hpp"

namespace rp::ground {

std::string plain(double v) {
  char buf[40];
  if (v == std::floor(v) && std::fabs(v) < 1e16) {  // whole numbers as such: 100, not 1e+02
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {  // the shortest text that reads back as v
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace rp::ground
