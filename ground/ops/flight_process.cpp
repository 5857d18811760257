#include "ground/ops/flight_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <stdexcept>

namespace rp::ground {

FlightProcess::FlightProcess(const std::vector<std::string>& argv, int inherit_fd) {
  std::vector<char*> args;  // built before fork: only async-signal-safe calls after it
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t ground = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("cannot start the flight process");
  if (pid_ == 0) {
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != ground) _exit(127);
    int first_closed = 3;
    if (inherit_fd >= 0) {
      // dup2 onto another number clears close-on-exec; onto itself it does not.
      if (inherit_fd != 3 ? dup2(inherit_fd, 3) != 3 : fcntl(3, F_SETFD, 0) != 0) _exit(127);
      first_closed = 4;
    }
    if (syscall(SYS_close_range, first_closed, ~0u, 0) != 0)
      for (int fd = first_closed; fd < 4096; ++fd) close(fd);  // kernels before 5.9
    execv(args[0], args.data());
    _exit(127);
  }
}
double FlightProcess::runqueue_wait_s() const {
  if (pid_ <= 0) return 0.0;
  std::ifstream f("/proc/" + std::to_string(pid_) + "/schedstat");
  unsigned long long on_cpu_ns = 0, waiting_ns = 0;
  if (!(f >> on_cpu_ns >> waiting_ns)) return 0.0;
  return 1e-9 * static_cast<double>(waiting_ns);
}

bool FlightProcess::alive() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    return false;
  }
  return true;
}
void FlightProcess::stop(double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (alive() && std::chrono::steady_clock::now() < end) usleep(20000);
  if (alive()) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
}

}  // namespace rp::ground
