#include "tools/campaign/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace rp::tools::campaign {

ProgressLine::ProgressLine(std::string label, int kept)
    : label_(std::move(label)),
      kept_(kept),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

std::string eta_text(double s) {
  if (!std::isfinite(s) || s < 0) return "ETA -";
  char buf[64];
  const long t = std::lround(s);
  if (t < 60)
    std::snprintf(buf, sizeof buf, "ETA %ld s", t);
  else if (t < 3600)
    std::snprintf(buf, sizeof buf, "ETA %ld min %02ld s", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "ETA %ld h %02ld min", t / 3600, (t % 3600) / 60);
  return buf;
}

void ProgressLine::update(int done, int running, int waiting) {
  const auto now = std::chrono::steady_clock::now();
  const bool last = running == 0 && waiting == 0;
  if (!last && now - last_ < std::chrono::seconds(1)) return;
  if (!tty_ && !last && done == last_done_) return;  // a log gets a line per finished run
  last_ = now;
  last_done_ = done;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = done > 0 ? (running + waiting) * elapsed / done : NAN;
  char kept[32] = "";
  if (kept_ > 0) std::snprintf(kept, sizeof kept, " (%d kept)", kept_);
  std::fprintf(stderr, "%s%s: %d of %d done%s, %d running, %d to go, %s%s", tty_ ? "\r" : "",
               label_.c_str(), kept_ + done, kept_ + done + running + waiting, kept, running,
               waiting, last ? "finished" : eta_text(eta).c_str(),
               tty_ ? (last ? "\033[K\n" : "\033[K") : "\n");
  std::fflush(stderr);
}

}  // namespace rp::tools::campaign
