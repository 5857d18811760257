#include "tools/domain_lease.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "tools/command.hpp"

namespace rp::tools {

bool DomainLease::try_lock(int id) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("roverpil-dds-domain-" + std::to_string(id) + ".lock"))
                               .string();
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) throw UsageError{"cannot open the DDS domain lock " + path};
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    return false;
  }
  id_ = id;
  fd_ = fd;
  return true;
}

DomainLease::DomainLease(long long requested) {
  if (requested >= 0) {
    if (requested < 1 || requested > kMaxDomain)
      throw UsageError{"--domain " + std::to_string(requested) + ": outside 1.." +
                       std::to_string(kMaxDomain) +
                       " (higher ids map to UDP ports in the kernel's ephemeral range)"};
    if (!try_lock(static_cast<int>(requested)))
      throw UsageError{"--domain " + std::to_string(requested) +
                       ": in use by another roverpil run on this machine"};
    return;
  }
  const int start = static_cast<int>(getpid() % kMaxDomain);
  for (int k = 0; k < kMaxDomain; ++k)
    if (try_lock(1 + (start + k) % kMaxDomain)) return;
  throw UsageError{"no free DDS domain: " + std::to_string(kMaxDomain) +
                   " roverpil runs are active on this machine"};
}

DomainLease::~DomainLease() {
  if (fd_ >= 0) close(fd_);  // closing the descriptor releases the flock
}

}  // namespace rp::tools
