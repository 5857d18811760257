#pragma once
// A campaign's trials (docs/scenario-format.md, "Campaigns"): the terrains drawn per class from
// the campaign's seed, and each trial's scenario text. Shared by `roverpil campaign` and
// `roverpil dataset`, so the dataset's terrains are drawn exactly as a campaign's are.
#include <cstdint>
#include <string>
#include <vector>

#include "ground/ops/campaign_file.hpp"
#include "tools/campaign/trial.hpp"

namespace rp::tools {

// SplitMix64: a fixed, portable sequence (std:: distributions differ between libraries).
struct Draw {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(const ground::Range& r) {
    return r.lo + (r.hi - r.lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
};

using campaign::Trial;

// One trial per (class, trial, variant); the terrain depends on (class, trial) only, so the
// variants meet the same ground.
std::vector<Trial> make_trials(const ground::Campaign& c);
// A trial's scenario file. A learned variant's carries `learned_model` (learned_model_line), so
// that the text, which decides whether a finished trial is kept, changes with the model.
std::string scenario_text(const ground::Campaign& c, const Trial& t, const ground::Variant& v,
                          const std::string& learned_model = "");
// The comment line naming the model a learned run boots with, by file name and CRC-32 of its
// bytes: runs take the shipped model, which no scenario names, so without it a campaign resumed
// after a new model was trained would keep trials ranked with the old one. Throws
// std::runtime_error when the model cannot be read.
std::string learned_model_line(const std::string& model_path);

}  // namespace rp::tools
