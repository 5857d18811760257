#include "emulator/bench/bench.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>

#include "emulator/core/emulator.hpp"

#ifndef RP_QEMU_PPC
#define RP_QEMU_PPC "qemu-ppc"
#endif
#ifndef RP_PINNED_DIR
#define RP_PINNED_DIR ""
#endif

namespace rp::emu {

namespace {

// One way of running one program: host CPU and wall seconds, and what the emulator counted.
struct Timing {
  double cpu = -1, wall = -1;  // -1: could not run
  double emulated = 0;         // emulated seconds (rad750 model only)
  uint64_t instructions = 0;
  bool ok() const { return cpu > 0; }
};

// The guest's output is not the benchmark's: send fd 1 to /dev/null while a program runs.
class SilenceStdout {
 public:
  SilenceStdout() : saved_(dup(1)) {
    std::fflush(stdout);
    const int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    close(null_fd);
  }
  ~SilenceStdout() {
    dup2(saved_, 1);
    close(saved_);
  }
  SilenceStdout(const SilenceStdout&) = delete;
  SilenceStdout& operator=(const SilenceStdout&) = delete;

 private:
  int saved_;
};

Timing run_ours(const BenchProgram& p, bool timing) {
  EmulatorOptions o;
  o.process.program_path = p.argv.at(0);
  o.process.args.assign(p.argv.begin() + 1, p.argv.end());
  o.process.guest_path = "/bench/" + p.name;
  o.timing = timing;
  o.profile = timing::load_profile("rad750-200");
  Emulator e(o);
  SilenceStdout quiet;
  const RunResult r = e.run();
  return {r.stats.host_cpu_seconds, r.stats.host_seconds, r.stats.emulated_seconds,
          r.stats.instructions};
}

// Runs argv as a child with stdout to /dev/null and an empty environment; CPU from wait4.
Timing run_child(const std::vector<std::string>& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    char* no_env[] = {nullptr};
    execve(args[0].c_str(), argv.data(), no_env);
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Timing t;
  if (!WIFEXITED(status) || WEXITSTATUS(status) == 127) return t;  // e.g. SIGILL on mffscrn
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return t;
}

Timing run_qemu(const BenchProgram& p, const std::string& qemu) {
  std::vector<std::string> args{qemu, "-cpu", "750"};
  args.insert(args.end(), p.argv.begin(), p.argv.end());
  return run_child(args);
}

// The baseline emulator's own figures from its --stats (its start-up excluded, like ours).
Timing run_baseline(const BenchProgram& p, const std::string& cli, bool timing,
                    const std::string& stats) {
  std::vector<std::string> args{
      cli,       "emu", "--timing", timing ? "rad750" : "off", "--guest-path", "/bench/" + p.name,
      "--stats", stats};
  args.insert(args.end(), p.argv.begin(), p.argv.end());
  if (!run_child(args).ok()) return {};
  std::ifstream in(stats);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return {};
  return {j.value("host_cpu_seconds", -1.0), j.value("host_seconds", -1.0),
          j.value("emulated_seconds", 0.0), j.value("instructions", uint64_t{0})};
}

// The fastest of n runs (least CPU): the run least disturbed by the neighbours.
template <typename F>
Timing best_of(int n, F run) {
  Timing best;
  for (int i = 0; i < n; ++i) {
    const Timing t = run();
    if (t.ok() && (!best.ok() || t.cpu < best.cpu)) best = t;
  }
  return best;
}

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

bool gunzip(const std::string& from, const std::string& to) {
  const std::string cmd = "gzip -dc '" + from + "' > '" + to + "' && chmod +x '" + to + "'";
  return exists(from) && std::system(cmd.c_str()) == 0;
}

double mips(uint64_t n, double seconds) {
  return seconds > 0 ? static_cast<double>(n) / seconds / 1e6 : 0;
}

// ref: the same way under the baseline build (speedup column); rt: print the real-time factor.
void print_row(const std::string& name, const std::string& way, uint64_t n, const Timing& t,
               const Timing& ref, bool rt_column) {
  if (!t.ok()) {
    std::printf("%-14s %-13s %12s %8s %8s %9s %9s %8s %8s\n", name.c_str(), way.c_str(), "-", "-",
                "-", "-", "-", "-", "-");
    return;
  }
  std::printf("%-14s %-13s %12llu %8.3f %8.3f %9.1f %9.1f ", name.c_str(), way.c_str(),
              static_cast<unsigned long long>(n), t.cpu, t.wall, mips(n, t.cpu), mips(n, t.wall));
  if (ref.ok())
    std::printf("%8.2f ", ref.cpu / t.cpu);
  else
    std::printf("%8s ", "");
  if (rt_column)
    std::printf("%8.3f\n", t.emulated / t.cpu);
  else
    std::printf("%8s\n", "");
}

}  // namespace

std::string default_qemu_path() {
  return RP_QEMU_PPC;
}

std::vector<BenchProgram> default_bench_programs(const std::string& build_dir,
                                                 const std::string& scratch_dir,
                                                 const std::string& cycle_record) {
  std::vector<BenchProgram> out;
  const std::string corpus = build_dir + "/tests/differential/guest/";
  for (const char* name : {"bench_integer", "bench_fp", "stl_containers"}) {
    if (exists(corpus + name)) out.push_back({name, {corpus + name}});
  }
  // --clock none: qemu-ppc cannot run the timed path's libm (FACTS.md section 7); the work is
  // the same planning cycle.
  if (!cycle_record.empty()) {
    const std::string flight = build_dir + "/ppc/flight/app/flight-cycle";
    if (exists(flight)) out.push_back({"flight-cycle", {flight, cycle_record, "--clock", "none"}});
    return out;
  }
  const std::string pinned = RP_PINNED_DIR;
  const std::string fc = scratch_dir + "/flight-cycle.ppc", rec = scratch_dir + "/complex.rpcy";
  if (gunzip(pinned + "/flight-cycle.ppc.gz", fc) && gunzip(pinned + "/complex.rpcy.gz", rec)) {
    out.push_back({"flight-complex", {fc, rec, "--clock", "none"}});
  }
  return out;
}

int bench_emulator(const std::vector<BenchProgram>& programs, const BenchOptions& o) {
  if (programs.empty()) {
    std::fprintf(stderr, "bench emulator: no programs to run (build the differential corpus)\n");
    return 2;
  }
  const std::string stats = "/tmp/rp-bench-" + std::to_string(getpid()) + ".json";
  std::printf("%-14s %-13s %12s %8s %8s %9s %9s %8s %8s\n", "program", "way", "instructions",
              "cpu s", "wall s", "MIPS cpu", "MIPS wall", "speedup", "RT x");
  for (const BenchProgram& p : programs) {
    try {
      const int n = std::max(1, o.repeat);
      const Timing rad = best_of(n, [&] { return run_ours(p, true); });
      const Timing off = best_of(n, [&] { return run_ours(p, false); });
      Timing old_rad, old_off, qemu;
      if (!o.baseline_cli.empty()) {
        old_rad = best_of(n, [&] { return run_baseline(p, o.baseline_cli, true, stats); });
        old_off = best_of(n, [&] { return run_baseline(p, o.baseline_cli, false, stats); });
      }
      if (!o.qemu_path.empty()) qemu = best_of(n, [&] { return run_qemu(p, o.qemu_path); });
      const uint64_t insns = rad.instructions;
      print_row(p.name, "rad750", insns, rad, old_rad, true);
      if (!o.baseline_cli.empty()) print_row(p.name, "baseline rad", insns, old_rad, {}, true);
      print_row(p.name, "off", insns, off, old_off, false);
      if (!o.baseline_cli.empty()) print_row(p.name, "baseline off", insns, old_off, {}, false);
      if (!o.qemu_path.empty()) print_row(p.name, "qemu-ppc", insns, qemu, {}, false);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench emulator: %s: %s\n", p.name.c_str(), e.what());
      std::remove(stats.c_str());
      return 3;
    }
  }
  std::remove(stats.c_str());
  std::printf(
      "(best of %d runs each; cpu s / wall s: host seconds of the run itself, start-up excluded\n"
      " for the emulators, included for qemu-ppc; MIPS = guest instructions (ours) per host\n"
      " second / 1e6; speedup = the baseline build's CPU seconds / this build's, same way;\n"
      " RT x = emulated seconds per host CPU second, rad750-200 model; '-' = could not run)\n",
      std::max(1, o.repeat));
  return 0;
}

}  // namespace rp::emu
