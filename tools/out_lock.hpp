#pragma once
// An output folder held by one run at a time: an exclusive flock on DIR/.roverpil.lock for the
// length of the run. A second run given the same --out is refused up front (exit 2) instead of
// both reporting "wrote" while one's results overwrite the other's.
#include <string>

namespace rp::tools {

class OutputLock {
 public:
  // Creates `dir` if needed and locks it; throws UsageError naming the folder when another run
  // holds it, or when the folder cannot be created or written.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace rp::tools
