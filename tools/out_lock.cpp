#include "tools/out_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "tools/command.hpp"

namespace rp::tools {

OutputLock::OutputLock(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError{"--out " + dir + ": cannot create the folder" +
                     (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)"))};
  const std::string path = dir + "/.roverpil.lock";
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw UsageError{"--out " + dir + ": cannot write there (" + std::strerror(errno) + ")"};
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    fd_ = -1;
    throw UsageError{"--out " + dir + ": another roverpil run is writing there; give each run " +
                     "its own folder"};
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock; the file stays, empty and harmless
}

}  // namespace rp::tools
