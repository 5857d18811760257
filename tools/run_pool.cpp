#include "tools/run_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <map>

#include "tools/command.hpp"

namespace rp::tools {

namespace {

pid_t start(const PoolRun& e, const std::string& flight) {
  const std::string exe = self_executable();
  std::vector<std::string> args = {exe, "run", e.scenario, "--out", e.out, "--quiet"};
  if (!flight.empty()) args.insert(args.end(), {"--flight", flight});
  if (!e.record_frames.empty()) args.insert(args.end(), {"--record-frames", e.record_frames});
  args.insert(args.end(), e.args.begin(), e.args.end());
  std::vector<char*> argv;  // built before fork: only async-signal-safe calls after it
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(127);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

void run_all(std::vector<PoolRun>& runs, const std::string& flight, int jobs,
             const PoolProgress& progress, const PoolDone& on_done) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  const auto report = [&] {
    if (progress)
      progress(static_cast<int>(next - running.size()), static_cast<int>(running.size()),
               static_cast<int>(runs.size() - next));
  };
  while (next < runs.size() || !running.empty()) {
    // Refilled before reporting, so that a line never shows a slot as idle that is not.
    while (next < runs.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = start(runs[next], flight);
      if (pid < 0) throw UsageError{"cannot start a run process"};
      running[pid] = next++;
    }
    report();
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    PoolRun& e = runs[running[done]];
    running.erase(done);
    e.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 3;
    std::ifstream f(e.out + "/summary.json");
    e.summary = nlohmann::json::parse(f, nullptr, false);
    if (on_done) on_done(e);
  }
  report();
}

}  // namespace rp::tools
