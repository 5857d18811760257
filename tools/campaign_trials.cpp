// See campaign_trials.hpp.
#include "tools/campaign_trials.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "interfaces/codec/messages.hpp"

namespace rp::tools {

std::vector<Trial> make_trials(const ground::Campaign& c) {
  std::vector<Trial> out;
  Draw draw{c.seed};
  std::uint64_t terrain_index = 0;
  for (const ground::CampaignClass& tc : c.classes)
    for (int i = 0; i < c.trials; ++i) {
      char spec[160];
      const std::uint64_t seed = c.seed * 100003u + ++terrain_index;
      double cfa = 0, slope = 0;
      do {
        // Rounded as the terrain spec writes them, so that class and weight are the run's.
        cfa = std::round(draw.uniform(tc.cfa) * 1e4) / 1e4;
        slope = std::round(draw.uniform(tc.slope_deg) * 1e2) / 1e2;
      } while (!ground::in_paper_class(tc, cfa, slope));
      std::snprintf(spec, sizeof spec, "random:cfa=%.4f,slope=%.2f,aspect=%.1f,seed=%llu,clear=3",
                    cfa, slope, draw.uniform({0, 360}),
                    static_cast<unsigned long long>(seed % 1000000007u));
      const double w = ground::terrain_weight(tc, cfa, slope);
      for (const ground::Variant& v : c.variants)
        out.push_back({tc.name, v.name, i, spec, seed, cfa, slope, w});
    }
  return out;
}

std::string learned_model_line(const std::string& model_path) {
  std::ifstream f(model_path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  if (!f.good() && !f.eof())
    throw std::runtime_error("the learned heuristic's model " + model_path + " cannot be read");
  if (bytes.empty())
    throw std::runtime_error("the learned heuristic's model " + model_path +
                             " is missing or empty");
  char line[160];
  std::snprintf(line, sizeof line, "# learned model: %s, CRC-32 %08x\n",
                std::filesystem::path(model_path).filename().c_str(),
                static_cast<unsigned>(
                    msg::crc32(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())));
  return line;
}

std::string scenario_text(const ground::Campaign& c, const Trial& t, const ground::Variant& v,
                          const std::string& learned_model) {
  std::ostringstream o;
  if (v.heuristic == "learned") o << learned_model;
  o << "version: 1\nname: " << t.cls << "_" << t.index << "_" << t.variant << "\nseed: " << t.seed
    << "\nterrain: \"" << t.terrain << "\"\nflight: " << c.flight
    << "\nplanner: {heuristic: " << v.heuristic << ", tree: " << v.tree
    << ", min_evaluations: " << v.min_evaluations
    << ", first_feasible: " << (v.first_feasible ? "true" : "false")
    << "}\ntime_limit_s: " << c.time_limit_s << "\nsequence:\n  - autonav_to: {x: " << c.goal_m
    << ", y: 0, tolerance: 1.0}\n";
  return o.str();
}

}  // namespace rp::tools
