#include "emulator/timing/profile.hpp"

#include <dirent.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#ifndef RP_PROFILE_DIR
#define RP_PROFILE_DIR "emulator/timing/profiles"
#endif

namespace rp::emu::timing {

namespace {

using nlohmann::json;

// Profile files hold {"value": N, "source": "..."} per parameter so that every number carries its
// citation; a bare number is accepted too.
const json& value_of(const json& entry) {
  return entry.is_object() ? entry.at("value") : entry;
}

void read_cache(const json& j, CacheGeometry& g, const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const json& v = value_of(it.value());
    if (it.key() == "size_bytes")
      g.size_bytes = v.get<uint32_t>();
    else if (it.key() == "ways")
      g.ways = v.get<uint32_t>();
    else if (it.key() == "line_bytes")
      g.line_bytes = v.get<uint32_t>();
    else
      throw std::runtime_error(where + ": unknown key '" + it.key() + "'");
  }
}

void validate(const TimingProfile& p, const std::string& where) {
  auto check_cache = [&](const CacheGeometry& g, const char* what) {
    const uint32_t sets = g.ways && g.line_bytes ? g.size_bytes / (g.ways * g.line_bytes) : 0;
    if (g.line_bytes != 32 || sets == 0 || (sets & (sets - 1)) != 0) {
      throw std::runtime_error(where + ": " + what +
                               ": need 32-byte lines and a power-of-two number of sets");
    }
  };
  check_cache(p.l1i, "l1i");
  check_cache(p.l1d, "l1d");
  if (p.l1i.ways != 8 || p.l1d.ways != 8) {
    throw std::runtime_error(where + ": L1 caches are 8-way (pseudo-LRU tree)");
  }
  if (p.l2_enabled) check_cache(p.l2, "l2");
  if (!(p.clock_hz > 0) || p.bus_ratio == 0 || p.timebase_divider == 0) {
    throw std::runtime_error(where + ": clock_hz, bus_ratio and timebase_divider must be positive");
  }
}

}  // namespace

std::string profile_directory() {
  const char* env = std::getenv("ROVERPIL_PROFILE_DIR");
  return env ? env : RP_PROFILE_DIR;
}

std::vector<std::string> profile_names() {
  std::vector<std::string> names;
  if (DIR* d = opendir(profile_directory().c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, ".json") == 0)
        names.push_back(n.substr(0, n.size() - 5));
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

TimingProfile load_profile(const std::string& name_or_path) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".json") == 0);
  const std::string path =
      is_path ? name_or_path : profile_directory() + "/" + name_or_path + ".json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("timing profile '" + name_or_path + "': cannot open " + path);
  json j;
  try {
    j = json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  TimingProfile p;
  p.name = is_path ? path : name_or_path;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string where = path + ": key '" + k + "'";
    try {
      if (k == "description") continue;
      if (k == "l1i" || k == "l1d" || k == "l2") {
        read_cache(it.value(), k == "l1i" ? p.l1i : k == "l1d" ? p.l1d : p.l2, where);
        continue;
      }
      const json& v = value_of(it.value());
      if (k == "clock_hz")
        p.clock_hz = v.get<double>();
      else if (k == "bus_ratio")
        p.bus_ratio = v.get<uint32_t>();
      else if (k == "l1_reload_cycles")
        p.l1_reload_cycles = v.get<uint32_t>();
      else if (k == "l1_castout_cycles")
        p.l1_castout_cycles = v.get<uint32_t>();
      else if (k == "l2_enabled")
        p.l2_enabled = v.get<bool>();
      else if (k == "l2_latency_cycles")
        p.l2_latency_cycles = v.get<uint32_t>();
      else if (k == "memory_latency_bus_cycles")
        p.memory_latency_bus_cycles = v.get<uint32_t>();
      else if (k == "mispredict_refetch_cycles")
        p.mispredict_refetch_cycles = v.get<uint32_t>();
      else if (k == "btic_miss_cycles")
        p.btic_miss_cycles = v.get<uint32_t>();
      else if (k == "indirect_branch_cycles")
        p.indirect_branch_cycles = v.get<uint32_t>();
      else if (k == "syscall_cycles")
        p.syscall_cycles = v.get<uint32_t>();
      else if (k == "timebase_divider")
        p.timebase_divider = v.get<uint32_t>();
      else if (k == "cache_flush_interval_cycles")
        p.cache_flush_interval_cycles = v.get<uint64_t>();
      else
        throw std::runtime_error(where + ": unknown key");
    } catch (const json::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
  }
  validate(p, path);
  return p;
}

}  // namespace rp::emu::timing
