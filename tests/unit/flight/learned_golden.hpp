#pragma once
// The learned heuristic's golden check (docs/learned.md, "Golden file"): a raw heightmap and the
// logits PyTorch computed for it (tools/learn/train.py), against the flight's own preprocessing
// and U-Net. Shared by the unit test (the shipped model, host and PowerPC) and learned_golden
// (any model, for the smoke test). No Python at check time.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "flight/app/posix_io.hpp"
#include "flight/planner/planner.hpp"
#include "interfaces/codec/codec.hpp"
#include "interfaces/codec/messages.hpp"

namespace rp::flight::golden {

struct Golden {
  int map_cells = 0, grid = 0;
  std::vector<float> heights, logits;
};

inline bool read_golden(const std::string& path, Golden& g, std::string& error) {
  std::vector<std::uint8_t> b;
  if (!read_file(path.c_str(), b) || b.size() < 14) {
    error = path + ": cannot be read";
    return false;
  }
  codec::Reader crc(b.data() + b.size() - 4, 4);
  if (std::memcmp(b.data(), "RPGL", 4) != 0 || msg::crc32(b.data(), b.size() - 4) != crc.u32()) {
    error = path + ": not a golden file, or damaged";
    return false;
  }
  codec::Reader r(b.data() + 4, b.size() - 8);
  if (r.u16() != 1) {
    error = path + ": unsupported golden version";
    return false;
  }
  g.map_cells = r.u16();
  g.grid = r.u16();
  g.heights.resize(static_cast<std::size_t>(g.map_cells) * g.map_cells);
  for (float& v : g.heights) v = r.f32();
  g.logits.resize(static_cast<std::size_t>(g.grid) * g.grid * kLearnedHeadings);
  for (float& v : g.logits) v = r.f32();
  if (!r.ok() || r.remaining() != 0) {
    error = path + ": size does not match its header";
    return false;
  }
  return true;
}

struct Comparison {
  std::size_t compared = 0, outside = 0;
  double max_excess = 0;  // max of |dlogit| / (1 + |logit|)
};

// Loads the model for a flight of default parameters, feeds it the golden heightmap and
// compares every logit within |d| <= tolerance * (1 + |logit|).
inline bool compare(const std::string& model, const Golden& g, double tolerance, Comparison& c,
                    std::string& error) {
  PlannerParams p;
  std::vector<std::uint8_t> bytes;
  if (!read_file(model.c_str(), bytes)) {
    error = model + ": cannot be read";
    return false;
  }
  Heightmap map(p.map);
  if (g.map_cells != map.size()) {
    error = "golden heightmap size differs from the flight's";
    return false;
  }
  std::memcpy(map.data(), g.heights.data(), g.heights.size() * sizeof(float));
  LearnedLayer layer(p.learned, p.map);
  LearnedModel m;
  if (!parse_model(bytes.data(), bytes.size(), p, m, error)) return false;
  layer.load(std::move(m));
  layer.infer(map);
  for (std::size_t i = 0; i < g.logits.size(); ++i) {
    const double want = g.logits[i], got = layer.logits()[i];
    const double excess = std::fabs(got - want) / (1.0 + std::fabs(want));
    ++c.compared;
    if (!(excess <= tolerance)) ++c.outside;
    if (!(excess <= c.max_excess)) c.max_excess = excess;
  }
  return true;
}

}  // namespace rp::flight::golden
