// The strict YAML readers (ground/ops): scenario, drive sequence, suite and campaign files. The
// only acceptable failure is the reader's own error type with a message naming the file; any
// other exception, a crash or a sanitizer report is a finding. RP_FUZZ_READER picks the reader.
#include <cstdint>
#include <fstream>
#include <string>

#include "fuzz_util.hpp"
#include "ground/ops/campaign_file.hpp"
#include "ground/ops/scenario.hpp"
#include "ground/ops/suite_file.hpp"
#include "ground/sim/sequence.hpp"

namespace {

void check_message(const std::string& what, const std::string& path) {
  if (what.find(path) == std::string::npos) __builtin_trap();  // must say which file
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A valid scenario beside the input, so a suite's entries can reach the scenario reader.
  std::ofstream(rp::fuzz::scratch_dir() + "/ok.yaml")
      << "version: 1\nterrain: flat\nsequence:\n  - autonav_to: {x: 5, y: 0}\n";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rp::fuzz::write_input("input.yaml", data, size);
  try {
#if RP_FUZZ_READER == 1
    (void)rp::ground::load_scenario(path);
#elif RP_FUZZ_READER == 2
    (void)rp::ground::load_sequence(path);
#elif RP_FUZZ_READER == 3
    (void)rp::ground::load_suite(path);
#else
    (void)rp::ground::load_campaign(path);
#endif
  } catch (const rp::ground::ScenarioError& e) {
    check_message(e.what(), path);
  } catch (const rp::ground::SequenceError& e) {
    check_message(e.what(), path);
  }
  return 0;
}
