#pragma once
// The progress line of `campaign` and `suite`, on stderr only (never in a result file):
//   campaign experiment1: 12 of 80 done (4 kept), 2 running, 66 to go, ETA 14 min
// On a terminal it rewrites itself in place, at most once a second; otherwise (a log file) it
// prints a line when a run ends, at most once a second, and always the last one. The ETA is this
// session's throughput: runs finished per host second since it started.
#include <chrono>
#include <string>

namespace rp::tools::campaign {

class ProgressLine {
 public:
  // `label`: "campaign NAME" or "suite NAME"; `kept`: runs finished before this session.
  ProgressLine(std::string label, int kept = 0);
  // done: runs finished in this session; running; waiting: not started yet.
  void update(int done, int running, int waiting);

 private:
  std::string label_;
  int kept_;
  bool tty_;
  int last_done_ = -1;
  std::chrono::steady_clock::time_point start_, last_{};
};

// "ETA 3 min 20 s", "ETA 2 h 05 min", "ETA -" when nothing has finished yet.
std::string eta_text(double seconds);

}  // namespace rp::tools::campaign
