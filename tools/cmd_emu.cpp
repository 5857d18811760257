// `roverpil emu`: run a static PowerPC program under the RAD750 emulator (docs/emulator.md).
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>
#include <string>

#include "emulator/core/emulator.hpp"
#include "emulator/core/stats_json.hpp"
#include "emulator/pil/pil_bridge.hpp"
#include "tools/command.hpp"

namespace {

using rp::tools::UsageError;

// Exit status of a run stopped by --max-instructions / --max-seconds (timeout(1)'s).
constexpr int kLimitExit = 124;

uint64_t parse_count(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
  if (v.empty() || v[0] == '-' || *end || errno || n == 0)
    throw UsageError{flag + " needs a positive whole number, got '" + v + "'"};
  return n;
}

double parse_seconds(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double s = std::strtod(v.c_str(), &end);
  if (v.empty() || *end || !(s > 0) || s > 1e9)
    throw UsageError{flag + " needs a positive number of seconds, got '" + v + "'"};
  return s;
}

constexpr const char* kUsage =
    "usage: roverpil emu [--profile NAME] [--timing rad750|off] [--stats FILE] [--trace FILE]\n"
    "                    [--profile-functions FILE] [--profile-blocks FILE] [--env NAME=VALUE]...\n"
    "                    [--guest-path PATH] [--file GUEST=HOST]... [--max-instructions N]\n"
    "                    [--max-seconds S] [--pil-domain N [--pil-watchdog S]] PROGRAM [ARGS...]\n"
    "Runs a static powerpc-linux-gnu PROGRAM on the emulated RAD750; its stdin, stdout, stderr\n"
    "and exit status are passed through. The guest's environment holds only the --env entries.\n"
    "--pil-domain N serves the guest's fd 3 (frames) and fd 4 (commands) over DDS domain N with "
    "the\n"
    "emulated clock held at each frame's t_ready (the processor-in-the-loop flight, "
    "docs/link.md).\n"
    "--profile-functions FILE writes instructions, cycles and calls per ELF symbol, most\n"
    "instructions first (tab-separated; docs/emulator.md); --profile-blocks FILE the same per\n"
    "basic block, by address (loop trip counts).\n"
    "--guest-path PATH is the guest's argv[0] and /proc/self/exe (default: PROGRAM as given, and\n"
    "its absolute path); --file GUEST=HOST opens HOST when the guest opens exactly GUEST. With\n"
    "both, what the guest sees does not depend on where files lie (docs/emulator.md).\n"
    "--max-instructions N / --max-seconds S (emulated) stop the run with exit code 124.\n"
    "SIGINT/SIGTERM stop it with 130/143; --stats is then written, marked incomplete.\n";

struct EmuArgs {
  rp::emu::EmulatorOptions options;
  std::string profile = "rad750-200";
  std::string stats_path;
  std::string functions_path;
  std::string blocks_path;
  int pil_domain = -1;
  double pil_watchdog_s = 120.0;
};

EmuArgs parse(int argc, char** argv) {
  EmuArgs a;
  int i = 1;
  auto value = [&](const char* flag) -> std::string {
    if (i + 1 >= argc) throw UsageError{std::string(flag) + " needs a value"};
    return argv[++i];
  };
  for (; i < argc && argv[i][0] == '-'; ++i) {
    const std::string f = argv[i];
    if (f == "--profile")
      a.profile = value("--profile");
    else if (f == "--stats")
      a.stats_path = value("--stats");
    else if (f == "--trace")
      a.options.trace_path = value("--trace");
    else if (f == "--profile-functions")
      a.functions_path = value("--profile-functions");
    else if (f == "--profile-blocks")
      a.blocks_path = value("--profile-blocks");
    else if (f == "--pil-domain")
      a.pil_domain = std::stoi(value("--pil-domain"));
    else if (f == "--pil-watchdog")
      a.pil_watchdog_s = std::stod(value("--pil-watchdog"));
    else if (f == "--max-instructions")
      a.options.max_instructions = parse_count(f, value("--max-instructions"));
    else if (f == "--max-seconds")
      a.options.max_emulated_seconds = parse_seconds(f, value("--max-seconds"));
    else if (f == "--guest-path")
      a.options.process.guest_path = value("--guest-path");
    else if (f == "--file") {
      const std::string m = value("--file");
      const size_t eq = m.find('=');
      if (eq == 0 || eq == std::string::npos || eq + 1 == m.size())
        throw UsageError{"--file needs GUEST_PATH=HOST_PATH, got '" + m + "'"};
      a.options.process.files.emplace_back(m.substr(0, eq), m.substr(eq + 1));
    } else if (f == "--env")
      a.options.process.env.push_back(value("--env"));
    else if (f == "--timing") {
      const std::string t = value("--timing");
      if (t != "rad750" && t != "off") throw UsageError{"--timing must be rad750 or off"};
      a.options.timing = t == "rad750";
    } else if (f == "--help" || f == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (f == "--") {
      ++i;
      break;
    } else {
      throw UsageError{"unknown option " + f};
    }
  }
  if (i >= argc) throw UsageError{"no PROGRAM given"};
  a.options.process.program_path = argv[i++];
  a.options.profile_functions = !a.functions_path.empty() || !a.blocks_path.empty();
  for (; i < argc; ++i) a.options.process.args.push_back(argv[i]);
  return a;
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
  try {
    args = parse(argc, argv);
    args.options.profile = rp::emu::timing::load_profile(args.profile);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil emu: %s\n%s", e.what.c_str(), kUsage);
    return rp::tools::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil emu: %s\n", e.what());
    return rp::tools::kBadInput;
  }
  rp::emu::RunResult result;
  std::unique_ptr<rp::emu::PilBridge> pil;
  try {
    if (args.pil_domain >= 0) {
      pil = std::make_unique<rp::emu::PilBridge>(static_cast<std::uint32_t>(args.pil_domain),
                                                 args.pil_watchdog_s);
      args.options.devices = {{3, pil->frames()}, {4, pil->commands()}};
    }
    rp::emu::Emulator emulator(args.options);
    result = emulator.run();
  } catch (const rp::emu::BadProgram& e) {
    std::fprintf(stderr, "roverpil emu: %s\n", e.what());
    return rp::tools::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil emu: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
  std::fflush(stdout);
  if (pil && !pil->error().empty())
    std::fprintf(stderr, "roverpil emu: PIL bridge: %s\n", pil->error().c_str());
  if (!write_file(args.stats_path, rp::emu::stats_json(result))) {
    std::fprintf(stderr, "roverpil emu: cannot write %s\n", args.stats_path.c_str());
    return rp::tools::kInfrastructure;
  }
  if (!write_profiles(args, result)) {
    std::fprintf(stderr, "roverpil emu: cannot write the profile\n");
    return rp::tools::kInfrastructure;
  }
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
