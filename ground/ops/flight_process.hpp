#pragma once
// The flight as a child process of the ground (`roverpil flight` or `roverpil emu ... flight-nav`).
#include <sys/types.h>

#include <string>
#include <vector>

namespace rp::ground {

class FlightProcess {
 public:
  // Starts argv[0] with argv. The child keeps only stdin/out/err and `inherit_fd` (as fd 3): the
  // ground's DDS sockets and open files are not its business. It dies with the ground
  // (PR_SET_PDEATHSIG), so a killed ground never leaves a flight answering on its domain.
  FlightProcess(const std::vector<std::string>& argv, int inherit_fd);
  bool alive();
  // Seconds the flight's main thread has spent runnable but waiting for a CPU
  // (/proc/PID/schedstat), 0 where the kernel does not say. A watchdog adds it to its limit: a
  // flight starved by the host's other work is slow, not unresponsive.
  double runqueue_wait_s() const;
  // Waits up to timeout for a clean exit, then kills.
  void stop(double timeout_s);
  ~FlightProcess() { stop(0.0); }

 private:
  pid_t pid_ = -1;
};

}  // namespace rp::ground
