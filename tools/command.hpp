#pragma once
// The roverpil CLI: each subcommand lives in its own tools/cmd_*.cpp and registers itself here.
#include <string>
#include <string_view>
#include <vector>

namespace rp::tools {

// Exit codes shared by every subcommand (docs/architecture.md, "Bad input and faults").
enum Exit : int { kOk = 0, kExpectationFailed = 1, kBadInput = 2, kInfrastructure = 3 };

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};

const std::vector<Command>& commands();

struct Registrar {
  Registrar(const char* name, const char* summary, CommandFn run);
};

// This CLI's own executable, and the build tree it lives in (its tools/ folder's parent): how a
// command finds the programs built beside it (flight-nav for PowerPC, benchmarks) and starts
// copies of itself (the flight process, suite members).
std::string self_executable();
std::string build_dir();
// The learned heuristic's model shipped with the source (flight/learned/model/unet3.rplh, its
// metadata beside it); the flight checks it against its own ACE at boot.
std::string shipped_model();

// A command-line mistake: reported as "roverpil CMD: what" with exit code kBadInput.
struct UsageError {
  std::string what;
};

}  // namespace rp::tools

#define RP_REGISTER_COMMAND(NAME, SUMMARY, FN)            \
  static const ::rp::tools::Registrar rp_registrar_##FN { \
    NAME, SUMMARY, FN                                     \
  }
