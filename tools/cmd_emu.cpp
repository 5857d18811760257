// `roverpil emu`: run a static PowerPC program under the RAD750 emulator (docs/emulator.md).
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "emulator/core/emulator.hpp"
#include "emulator/core/stats_json.hpp"
#include "emulator/pil/pil_bridge.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

using rp::tools::UsageError;

// Exit status of a run stopped by --max-instructions / --max-seconds (timeout(1)'s).
constexpr int kLimitExit = 124;

constexpr const char* kDescription =
    "Runs a static powerpc-linux-gnu PROGRAM on the emulated RAD750; its stdin, stdout, stderr "
    "and exit status are passed through. The guest's environment holds only the --env entries. "
    "--pil-domain N serves the guest's fd 3 (frames) and fd 4 (commands) over DDS domain N with "
    "the emulated clock held at each frame's t_ready (the processor-in-the-loop flight, "
    "docs/link.md); a ground that never sends a frame within --pil-watchdog is exit 3. "
    "--profile-functions FILE writes instructions, cycles and calls per ELF symbol, most "
    "instructions first (tab-separated; docs/emulator.md); --profile-blocks FILE the same per "
    "basic block, by address (loop trip counts). --guest-path PATH is the guest's argv[0] and "
    "/proc/self/exe (default: PROGRAM as given, and its absolute path); --file GUEST=HOST opens "
    "HOST when the guest opens exactly GUEST: with both, what the guest sees does not depend on "
    "where files lie (docs/emulator.md). --max-instructions N / --max-seconds S (emulated) stop "
    "the run with exit code 124. SIGINT/SIGTERM stop it with 130/143; --stats is then written, "
    "marked incomplete.";

struct EmuArgs {
  rp::emu::EmulatorOptions options;
  std::string profile = "rad750-200";
  std::string stats_path;
  std::string functions_path;
  std::string blocks_path;
  std::string pil_partition = rp::link::kDefaultPartition;
  double pil_domain = -1;
  double pil_watchdog_s = 120.0;
  double clock_hz = 0;  // > 0: replaces the profile's clock (every latency is in core cycles)
};

// Returns -1 to run, else the exit code (help printed, or a mistake reported).
int parse(int argc, char** argv, EmuArgs& a) {
  rp::tools::Cli cli("emu", kDescription);
  auto& app = cli.app();
  app.add_option("--profile", a.profile,
                 "timing profile: a name in emulator/timing/profiles or "
                 "a .json path")
      ->capture_default_str();
  cli.number("--clock-hz", a.clock_hz, 1e6, 1e10,
             "core clock, replacing the profile's (its latencies stay in core cycles) [Hz]")
      ->default_str("the profile's");
  std::string timing = "rad750";
  cli.choice("--timing", timing, {"rad750", "off"}, "timing model, or off (functional only)");
  app.add_option("--stats", a.stats_path, "write run statistics (JSON) to FILE")->type_name("FILE");
  app.add_option("--trace", a.options.trace_path, "write an instruction trace to FILE")
      ->type_name("FILE");
  app.add_option("--profile-functions", a.functions_path, "per-symbol profile to FILE")
      ->type_name("FILE");
  app.add_option("--profile-blocks", a.blocks_path, "per-basic-block profile to FILE")
      ->type_name("FILE");
  app.add_option("--env", a.options.process.env, "an environment entry for the guest (repeatable)")
      ->type_name("NAME=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  cli.number("--pil-domain", a.pil_domain, 1, 100, "serve fds 3/4 over this DDS domain", true)
      ->default_str("off");
  app.add_option("--pil-partition", a.pil_partition, "DDS partition of the run")
      ->capture_default_str();
  cli.number("--pil-watchdog", a.pil_watchdog_s, 1, 3600,
             "host seconds to wait for a frame before giving up [s]");
  double max_instructions = 0, max_seconds = 0;
  cli.number("--max-instructions", max_instructions, 1, 9007199254740992.0,
             "stop after this many guest instructions (exit 124)", true)
      ->default_str("none");
  cli.number("--max-seconds", max_seconds, 1e-9, 1e9,
             "stop after this many emulated seconds (exit 124) [s]")
      ->default_str("none");
  app.add_option("--guest-path", a.options.process.guest_path,
                 "the guest's argv[0] and /proc/self/exe")
      ->type_name("PATH");
  std::vector<std::string> files;
  app.add_option("--file", files, "the guest opening exactly GUEST gets HOST (repeatable)")
      ->type_name("GUEST=HOST")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.prefix_command();  // PROGRAM and everything after it belong to the guest
  app.footer("PROGRAM [ARGS...] follow the options.");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  a.options.max_instructions = static_cast<std::uint64_t>(max_instructions);
  a.options.max_emulated_seconds = max_seconds;
  for (const std::string& m : files) {
    const std::size_t eq = m.find('=');
    if (eq == 0 || eq == std::string::npos || eq + 1 == m.size()) {
      std::fprintf(stderr, "roverpil emu: --file needs GUEST=HOST, got '%s'\n", m.c_str());
      return rp::tools::kBadInput;
    }
    a.options.process.files.emplace_back(m.substr(0, eq), m.substr(eq + 1));
  }
  std::vector<std::string> rest = app.remaining();
  if (!rest.empty() && rest[0] == "--") rest.erase(rest.begin());
  if (rest.empty()) {
    std::fprintf(stderr,
                 "roverpil emu: no PROGRAM given (roverpil emu --help lists the options)\n");
    return rp::tools::kBadInput;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(rest[0], ec)) {
    std::fprintf(stderr, "roverpil emu: PROGRAM %s: %s\n", rest[0].c_str(),
                 std::filesystem::exists(rest[0], ec)
                     ? "cannot open (not a regular file: a directory?)"
                     : "cannot open (no such file)");
    return rp::tools::kBadInput;
  }
  a.options.timing = timing == "rad750";
  a.options.process.program_path = rest[0];
  a.options.process.args.assign(rest.begin() + 1, rest.end());
  a.options.profile_functions = !a.functions_path.empty() || !a.blocks_path.empty();
  return -1;
}

bool write_file(const std::string& path, const std::string& text) {
  if (path.empty()) return true;
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

bool write_profiles(const EmuArgs& a, const rp::emu::RunResult& r) {
  const std::string timing = a.options.timing ? r.stats.profile : "off";
  const std::string& program = a.options.process.program_path;
  return (a.functions_path.empty() ||
          write_file(a.functions_path,
                     rp::emu::format_function_profile(r.functions, program, timing))) &&
         (a.blocks_path.empty() ||
          write_file(a.blocks_path, rp::emu::format_block_profile(r.blocks, program, timing)));
}

}  // namespace

static int cmd_emu(int argc, char** argv) {
  EmuArgs args;
  if (const int rc = parse(argc, argv, args); rc >= 0) return rc;
  try {
    args.options.profile = rp::emu::timing::load_profile(args.profile);
    if (args.clock_hz > 0) args.options.profile.clock_hz = args.clock_hz;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil emu: %s\n", e.what());
    return rp::tools::kBadInput;
  }
  rp::emu::RunResult result;
  std::unique_ptr<rp::emu::PilBridge> pil;
  try {
    if (args.pil_domain >= 0) {
      pil = std::make_unique<rp::emu::PilBridge>(static_cast<std::uint32_t>(args.pil_domain),
                                                 args.pil_partition, args.pil_watchdog_s);
      args.options.devices = {{3, pil->frames()}, {4, pil->commands()}};
    }
    auto emulator = std::make_unique<rp::emu::Emulator>(args.options);
    result = emulator->run();
    // Not destroyed: the process exits next, and freeing each decoded block and schedule one by
    // one took about 1 % of a one-cycle flight run (docs/performance.md, "Issue 12, sixth step");
    // exit() flushes and closes a --trace file as the destructor would.
    emulator.release();
  } catch (const rp::emu::BadProgram& e) {
    std::fprintf(stderr, "roverpil emu: %s\n", e.what());
    return rp::tools::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil emu: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
  std::fflush(stdout);
  // A PIL flight that lost its ground (or wrote garbage) did not do its job, whatever the
  // guest's own exit status says.
  const bool pil_failed = pil && !pil->error().empty();
  if (pil_failed) std::fprintf(stderr, "roverpil emu: PIL bridge: %s\n", pil->error().c_str());
  if (!write_file(args.stats_path, rp::emu::stats_json(result))) {
    std::fprintf(stderr, "roverpil emu: cannot write %s\n", args.stats_path.c_str());
    return rp::tools::kInfrastructure;
  }
  if (!write_profiles(args, result)) {
    std::fprintf(stderr, "roverpil emu: cannot write the profile\n");
    return rp::tools::kInfrastructure;
  }
  if (pil_failed) return rp::tools::kInfrastructure;
  switch (result.reason) {
    case rp::emu::StopReason::Exited:
    case rp::emu::StopReason::Signalled:
      return result.exit_status;
    case rp::emu::StopReason::Fault:    // the guest's SIGSEGV: its status, as a shell reports it
    case rp::emu::StopReason::Illegal:  // the guest's SIGILL
    case rp::emu::StopReason::Interrupted:
      std::fprintf(stderr, "roverpil emu: %s\n", result.message.c_str());
      return result.exit_status;
    case rp::emu::StopReason::Limit:
      std::fprintf(stderr, "roverpil emu: %s\n", result.message.c_str());
      return kLimitExit;
    case rp::emu::StopReason::Unimplemented:
    case rp::emu::StopReason::Trap:
      std::fprintf(stderr, "roverpil emu: %s\n", result.message.c_str());
      return rp::tools::kInfrastructure;
  }
  return rp::tools::kInfrastructure;
}

RP_REGISTER_COMMAND("emu", "run a PowerPC program under the RAD750 emulator", cmd_emu);
