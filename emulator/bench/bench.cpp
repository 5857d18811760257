#include "emulator/bench/bench.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>

#include "emulator/core/emulator.hpp"

namespace rp::emu {

namespace {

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

 private:
  int saved_;
};

RunResult run_ours(const BenchProgram& p, bool timing) {
  EmulatorOptions o;
  o.process.program_path = p.argv.at(0);
  o.process.args.assign(p.argv.begin() + 1, p.argv.end());
  o.timing = timing;
  o.profile = timing::load_profile("rad750-200");
  Emulator e(o);
  SilenceStdout quiet;
  return e.run();
}

struct QemuTime {
  double wall = -1, cpu = -1;
};

QemuTime run_qemu(const BenchProgram& p, const std::string& qemu) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    std::vector<char*> argv{const_cast<char*>(qemu.c_str()), const_cast<char*>("-cpu"),
                            const_cast<char*>("750")};
    for (const auto& a : p.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(qemu.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  QemuTime t;
  if (!WIFEXITED(status) || WEXITSTATUS(status) == 127) return t;  // e.g. SIGILL on mffscrn
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return t;
}

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

}  // namespace

#ifndef RP_QEMU_PPC
#define RP_QEMU_PPC "qemu-ppc"
#endif

std::string default_qemu_path() {
  return RP_QEMU_PPC;
}

std::vector<BenchProgram> default_bench_programs(const std::string& build_dir,
                                                 const std::string& cycle_record) {
  std::vector<BenchProgram> out;
  const std::string corpus = build_dir + "/tests/differential/guest/";
  for (const char* name : {"bench_integer", "bench_fp", "stl_containers", "eigen_small"}) {
    if (exists(corpus + name)) out.push_back({name, {corpus + name}});
  }
  const std::string flight = build_dir + "/ppc/flight/app/flight-cycle";
  if (!cycle_record.empty() && exists(flight)) {
    // --clock none: qemu-ppc cannot run the timed path's libm (FACTS.md section 7) either way,
    // and the report is the same.
    out.push_back({"flight-cycle", {flight, cycle_record, "--clock", "none"}});
  }
  return out;
}

int bench_emulator(const std::vector<BenchProgram>& programs, const std::string& qemu_path) {
  if (programs.empty()) {
    std::fprintf(stderr, "bench emulator: no programs to run (build the differential corpus)\n");
    return 2;
  }
  // CPU seconds, not wall seconds: on a shared host the wall clock measures the neighbours too.
  std::printf("%-14s %12s %9s %9s %9s %9s %9s %9s %8s %8s\n", "program", "instructions", "rad750 s",
              "off s", "qemu s", "MIPS rad", "MIPS off", "MIPS qemu", "rad/qemu", "RT x");
  for (const BenchProgram& p : programs) {
    try {
      const RunResult timed = run_ours(p, true);
      const RunResult fast = run_ours(p, false);
      const QemuTime q = run_qemu(p, qemu_path);
      const double n = static_cast<double>(timed.stats.instructions);
      const double rt = timed.stats.host_cpu_seconds > 0
                            ? timed.stats.emulated_seconds / timed.stats.host_cpu_seconds
                            : 0;
      std::printf("%-14s %12llu %9.3f %9.3f %9.3f %9.1f %9.1f %9.1f %8.2f %8.3f\n", p.name.c_str(),
                  static_cast<unsigned long long>(timed.stats.instructions),
                  timed.stats.host_cpu_seconds, fast.stats.host_cpu_seconds, q.cpu,
                  timed.stats.mips_cpu, fast.stats.mips_cpu, q.cpu > 0 ? n / q.cpu / 1e6 : 0.0,
                  q.cpu > 0 ? timed.stats.host_cpu_seconds / q.cpu : 0.0, rt);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench emulator: %s: %s\n", p.name.c_str(), e.what());
      return 3;
    }
  }
  std::printf(
      "(host CPU seconds; MIPS = guest instructions per host CPU second, qemu's with our\n"
      " instruction count; RT x = emulated seconds per host CPU second, rad750-200 model;\n"
      " qemu s = -1: qemu-ppc could not run it)\n");
  return 0;
}

}  // namespace rp::emu
