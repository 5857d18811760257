#include "tools/campaign/trial_store.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ground/ops/run_files.hpp"

namespace rp::tools::campaign {

bool TrialResult::ran() const {
  return (exit_code == 0 || exit_code == 1) && summary.is_object() && summary.contains("outcome") &&
         summary.value("complete", false);
}

TrialStore::TrialStore(std::string out_dir) : dir_(std::move(out_dir) + "/trials") {
  std::filesystem::create_directories(dir_);
}

std::string TrialStore::scenario_path(const std::string& name) const {
  return dir_ + "/" + name + ".yaml";
}
std::string TrialStore::run_dir(const std::string& name) const {
  return dir_ + "/" + name;
}
std::string TrialStore::exit_code_path(const std::string& name) const {
  return run_dir(name) + "/exit_code";
}

namespace {

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

}  // namespace

bool TrialStore::keep_or_reset(const std::string& name, const std::string& text, bool write) const {
  const bool same_scenario = read_all(scenario_path(name)) == text;
  if (same_scenario && read_run(name).ran()) return true;
  if (write) {
    std::error_code ec;
    std::filesystem::remove(exit_code_path(name), ec);
    if (!same_scenario) ground::write_atomically(scenario_path(name), text);
  }
  return false;
}

TrialResult TrialStore::read(const std::string& name, const std::string& text) const {
  // A result of another scenario (the campaign file was edited since) is not this trial's.
  return read_all(scenario_path(name)) == text ? read_run(name) : TrialResult{};
}

TrialResult TrialStore::read_run(const std::string& name) const {
  TrialResult r;
  std::istringstream code(read_all(exit_code_path(name)));
  if (!(code >> r.exit_code)) return {};
  std::ifstream s(run_dir(name) + "/summary.json");
  r.summary = nlohmann::json::parse(s, nullptr, false);
  return r;
}

void TrialStore::record_exit(const std::string& name, int exit_code) const {
  std::filesystem::create_directories(run_dir(name));  // a run killed early made none
  ground::write_atomically(exit_code_path(name), std::to_string(exit_code) + "\n");
}

}  // namespace rp::tools::campaign
