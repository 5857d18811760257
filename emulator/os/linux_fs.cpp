// The guest's descriptors, working directory and file-system calls (docs/emulator.md, "What the
// guest sees"). Guest descriptor numbers are the guest's own: a table maps them to host
// descriptors, so they are allocated as Linux allocates them (lowest free) whatever the emulator
// itself holds open (DDS sockets, the trace file), and dup2 onto 1 redirects the guest's stdout,
// never the emulator's. The working directory is the guest's too (a host directory descriptor):
// chdir never moves the emulator.
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "emulator/os/linux.hpp"

namespace rp::emu {

namespace {

// System call numbers, 32-bit PowerPC (asm/unistd_32.h of the cross toolchain).
enum FsNr : uint32_t {
  kUnlink = 10,
  kChdir = 12,
  kAccess = 33,
  kRename = 38,
  kMkdir = 39,
  kRmdir = 40,
  kDup = 41,
  kPipe = 42,
  kFcntl = 55,
  kDup2 = 63,
  kGetppid = 64,
  kGetrusage = 77,
  kTruncate = 92,
  kFtruncate = 93,
  kFsync = 118,
  kFchdir = 133,
  kFdatasync = 148,
  kTruncate64 = 193,
  kFtruncate64 = 194,
  kGetdents64 = 202,
  kFcntl64 = 204,
  kClockGetres = 247,
  kMkdirat = 287,
  kUnlinkat = 292,
  kRenameat = 293,
  kFaccessat = 298,
  kDup3 = 316,
  kPipe2 = 317,
  kRenameat2 = 357,
  kClockGetres64 = 406,
  kFaccessat2 = 439,
};

constexpr int32_t kMaxGuestFd = 1024;  // RLIMIT_NOFILE as a default Linux sets it
constexpr int32_t kPpid = 999;         // fixed identity (linux.cpp: pid 1000)

int64_t neg_errno() {
  return -static_cast<int64_t>(errno);
}
int64_t check(int r) {
  return r < 0 ? neg_errno() : r;
}
uint64_t join64(uint32_t hi, uint32_t lo) {
  return (uint64_t{hi} << 32) | lo;
}

}  // namespace

void LinuxProcess::init_descriptors() {
  for (int32_t fd = 0; fd <= 2; ++fd) fds_[fd] = fd;
}

int LinuxProcess::host_fd(int32_t guest) const {
  const auto it = fds_.find(guest);
  return it == fds_.end() ? -1 : it->second;
}

int32_t LinuxProcess::add_fd(int host, int32_t lowest) {
  int32_t g = lowest;
  while (fds_.count(g) || devices_.count(g)) ++g;
  if (g >= kMaxGuestFd) {
    ::close(host);
    return -EMFILE;
  }
  fds_[g] = host;
  return g;
}

// The guest's stdio are the emulator's own descriptors: dropped from the table, never closed.
void LinuxProcess::drop_fd(int32_t guest) {
  const auto it = fds_.find(guest);
  if (it == fds_.end()) return;
  if (it->second > 2) ::close(it->second);
  fds_.erase(it);
}

int LinuxProcess::host_dir(int32_t dirfd) const {
  constexpr int32_t kAtFdcwd = -100;  // the same on PowerPC and x86-64
  return dirfd == kAtFdcwd ? cwd_fd_ : host_fd(dirfd);
}

LinuxProcess::HostPath LinuxProcess::resolve(int32_t dirfd, uint32_t path) const {
  std::string p = guest_string(path);
  for (const auto& [guest, host] : files_) {
    if (p == guest) return {AT_FDCWD, host};  // --file: the host path as the emulator was given it
  }
  return {host_dir(dirfd), std::move(p)};
}

int64_t LinuxProcess::sys_openat(int32_t dirfd, uint32_t path, uint32_t flags, uint32_t mode) {
  const HostPath hp = resolve(dirfd, path);
  if (hp.dir == -1) return -EBADF;
  const int fd = openat(hp.dir, hp.path.c_str(), static_cast<int>(host_open_flags(flags)), mode);
  if (fd < 0) return neg_errno();
  return add_fd(fd, 0);
}

int64_t LinuxProcess::sys_close(int32_t fd) {
  if (host_fd(fd) < 0) return -EBADF;
  drop_fd(fd);
  return 0;
}

int64_t LinuxProcess::sys_dup(int32_t fd, int32_t lowest, bool cloexec) {
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  if (lowest < 0 || lowest >= kMaxGuestFd) return -EINVAL;
  const int copy = fcntl(h, cloexec ? F_DUPFD_CLOEXEC : F_DUPFD, 3);
  return copy < 0 ? neg_errno() : add_fd(copy, lowest);
}

int64_t LinuxProcess::sys_dup2(int32_t fd, int32_t to, bool is_dup3, uint32_t flags) {
  const int h = host_fd(fd);
  if (h < 0 || to < 0 || to >= kMaxGuestFd) return -EBADF;
  if (fd == to) return is_dup3 ? -EINVAL : to;
  if (devices_.count(to)) return -EBUSY;
  const bool cloexec = host_open_flags(flags) & O_CLOEXEC;
  const int copy = fcntl(h, cloexec ? F_DUPFD_CLOEXEC : F_DUPFD, 3);
  if (copy < 0) return neg_errno();
  drop_fd(to);
  fds_[to] = copy;
  return to;
}

int64_t LinuxProcess::sys_fcntl(int32_t fd, uint32_t cmd, uint32_t arg) {
  constexpr uint32_t kDupfd = 0, kGetfd = 1, kSetfd = 2, kGetfl = 3, kSetfl = 4,
                     kDupfdCloexec = 1030;
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  switch (cmd) {
    case kDupfd:
    case kDupfdCloexec:
      return sys_dup(fd, static_cast<int32_t>(arg), cmd == kDupfdCloexec);
    case kGetfd:
      return check(fcntl(h, F_GETFD));
    case kSetfd:
      return check(fcntl(h, F_SETFD, static_cast<int>(arg & FD_CLOEXEC)));
    case kGetfl: {
      const int fl = fcntl(h, F_GETFL);
      return fl < 0 ? neg_errno() : guest_open_flags(static_cast<uint32_t>(fl));
    }
    case kSetfl:
      return check(fcntl(h, F_SETFL, static_cast<int>(host_open_flags(arg))));
    default:
      return -EINVAL;  // locks, leases, owners: nothing in a single-process guest needs them
  }
}

int64_t LinuxProcess::sys_pipe2(uint32_t fds, uint32_t flags) {
  int p[2];
  if (pipe2(p, static_cast<int>(host_open_flags(flags) & (O_CLOEXEC | O_NONBLOCK))) < 0)
    return neg_errno();
  const int32_t r = add_fd(p[0], 0);
  if (r < 0) {
    ::close(p[1]);
    return r;
  }
  const int32_t w = add_fd(p[1], 0);
  if (w < 0) {
    drop_fd(r);
    return w;
  }
  mem_.write32(fds, static_cast<uint32_t>(r));
  mem_.write32(fds + 4, static_cast<uint32_t>(w));
  return 0;
}

// struct linux_dirent64 has the same layout on both sides; only the numbers change byte order.
int64_t LinuxProcess::sys_getdents64(int32_t fd, uint32_t buf, uint32_t count) {
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  std::vector<uint8_t> host(count);
  const long n = syscall(SYS_getdents64, h, host.data(), count);
  if (n < 0) return neg_errno();
  for (long off = 0; off < n;) {
    uint64_t ino, doff;
    uint16_t reclen;
    std::memcpy(&ino, &host[off], 8);
    std::memcpy(&doff, &host[off + 8], 8);
    std::memcpy(&reclen, &host[off + 16], 2);
    const uint32_t g = buf + static_cast<uint32_t>(off);
    mem_.copy_in(g, &host[off], reclen);  // type and name as they are
    mem_.write64(g, ino);
    mem_.write64(g + 8, doff);
    mem_.write16(g + 16, reclen);
    off += reclen;
  }
  return n;
}

int64_t LinuxProcess::sys_chdir(int32_t dirfd, uint32_t path) {
  int dir;
  if (path) {
    const HostPath hp = resolve(dirfd, path);
    if (hp.dir == -1) return -EBADF;
    dir = openat(hp.dir, hp.path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  } else {  // fchdir
    const int h = host_fd(dirfd);
    if (h < 0) return -EBADF;
    struct stat st;
    if (fstat(h, &st) < 0) return neg_errno();
    if (!S_ISDIR(st.st_mode)) return -ENOTDIR;
    dir = fcntl(h, F_DUPFD_CLOEXEC, 3);
  }
  if (dir < 0) return neg_errno();
  if (cwd_fd_ != AT_FDCWD) ::close(cwd_fd_);
  cwd_fd_ = dir;
  return 0;
}

// The guest's working directory: the host's until the guest changes it.
int64_t LinuxProcess::sys_getcwd(uint32_t buf, uint32_t size) {
  char cwd[4096];
  if (cwd_fd_ == AT_FDCWD) {
    if (!getcwd(cwd, sizeof cwd)) return neg_errno();
  } else {
    const std::string link = "/proc/self/fd/" + std::to_string(cwd_fd_);
    const ssize_t n = readlink(link.c_str(), cwd, sizeof cwd - 1);
    if (n < 0) return neg_errno();
    cwd[n] = 0;
  }
  const uint32_t n = static_cast<uint32_t>(std::strlen(cwd)) + 1;
  if (n > size) return -ERANGE;
  mem_.copy_in(buf, cwd, n);
  return n;
}

// Path calls: (dirfd, path) resolved against the guest's working directory and --file mappings.
int64_t LinuxProcess::path_call(uint32_t nr, const uint32_t* a) {
  const auto s32 = [](uint32_t v) { return static_cast<int32_t>(v); };
  constexpr int32_t kCwd = -100;
  const bool at = nr == kMkdirat || nr == kUnlinkat || nr == kRenameat || nr == kRenameat2 ||
                  nr == kFaccessat || nr == kFaccessat2;
  const int32_t dirfd = at ? s32(a[0]) : kCwd;
  const uint32_t* p = at ? a + 1 : a;  // the arguments after the directory
  const HostPath hp = resolve(dirfd, p[0]);
  if (hp.dir == -1) return -EBADF;
  const char* path = hp.path.c_str();
  switch (nr) {
    case kUnlink:
      return check(unlinkat(hp.dir, path, 0));
    case kUnlinkat:
      return check(unlinkat(hp.dir, path, static_cast<int>(p[1] & AT_REMOVEDIR)));
    case kRmdir:
      return check(unlinkat(hp.dir, path, AT_REMOVEDIR));
    case kMkdir:
    case kMkdirat:
      return check(mkdirat(hp.dir, path, p[1]));
    case kAccess:
    case kFaccessat:
      return check(faccessat(hp.dir, path, static_cast<int>(p[1]), 0));
    case kFaccessat2:
      return check(faccessat(hp.dir, path, static_cast<int>(p[1]),
                             static_cast<int>(p[2] & (AT_EACCESS | AT_SYMLINK_NOFOLLOW))));
    case kRename:
    case kRenameat:
    case kRenameat2: {
      const HostPath to = resolve(at ? s32(p[1]) : kCwd, at ? p[2] : p[1]);
      if (to.dir == -1) return -EBADF;
      const unsigned flags = nr == kRenameat2 ? p[3] : 0;
      return check(
          static_cast<int>(syscall(SYS_renameat2, hp.dir, path, to.dir, to.path.c_str(), flags)));
    }
    case kTruncate:
      return truncate_at(hp, a[1]);
    case kTruncate64:  // (path, pad, hi, lo): 64-bit arguments sit in aligned register pairs
      return truncate_at(hp, join64(a[2], a[3]));
    default:
      return -ENOSYS;
  }
}

int64_t LinuxProcess::truncate_at(const HostPath& hp, uint64_t length) {
  const int fd = openat(hp.dir, hp.path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return neg_errno();
  const int r = ftruncate(fd, static_cast<off_t>(length));
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return check(r);
}

// Process statistics: the emulated CPU's busy time as user time (deterministic), nothing else.
int64_t LinuxProcess::sys_getrusage(int32_t who, uint32_t buf) {
  constexpr int32_t kSelf = 0, kChildren = -1, kThread = 1;
  if (who != kSelf && who != kChildren && who != kThread) return -EINVAL;
  mem_.fill(buf, 0, 72);  // 2 timevals (32-bit) and 14 longs
  if (who != kChildren) {
    const uint64_t us = now_ns_() / 1000;
    mem_.write32(buf, static_cast<uint32_t>(us / 1000000));
    mem_.write32(buf + 4, static_cast<uint32_t>(us % 1000000));
  }
  return 0;
}

// Every clock reads the emulated clock in whole nanoseconds (what Linux reports with
// high-resolution timers).
int64_t LinuxProcess::sys_clock_getres(uint32_t clock, uint32_t ts, bool time64) {
  constexpr uint32_t kClockTai = 11, kUnused = 10;
  if (clock > kClockTai || clock == kUnused) return -EINVAL;
  if (!ts) return 0;
  if (time64) {
    mem_.write64(ts, 0);
    mem_.write32(ts + 8, 0);
    mem_.write32(ts + 12, 1);
  } else {
    mem_.write32(ts, 0);
    mem_.write32(ts + 4, 1);
  }
  return 0;
}

bool LinuxProcess::dispatch_fs(uint32_t nr, const uint32_t* a, int64_t* r) {
  const auto s32 = [](uint32_t v) { return static_cast<int32_t>(v); };
  switch (nr) {
    case kUnlink:
    case kUnlinkat:
    case kRmdir:
    case kMkdir:
    case kMkdirat:
    case kAccess:
    case kFaccessat:
    case kFaccessat2:
    case kRename:
    case kRenameat:
    case kRenameat2:
    case kTruncate:
    case kTruncate64:
      *r = path_call(nr, a);
      return true;
    case kChdir:
      *r = sys_chdir(-100, a[0]);
      return true;
    case kFchdir:
      *r = sys_chdir(s32(a[0]), 0);
      return true;
    case kFtruncate:
    case kFtruncate64: {
      const int h = host_fd(s32(a[0]));
      const uint64_t len = nr == kFtruncate ? a[1] : join64(a[2], a[3]);
      *r = h < 0 ? -EBADF : check(ftruncate(h, static_cast<off_t>(len)));
      return true;
    }
    case kFsync:
    case kFdatasync: {
      const int h = host_fd(s32(a[0]));
      *r = h < 0 ? -EBADF : check(nr == kFsync ? fsync(h) : fdatasync(h));
      return true;
    }
    case kDup:
      *r = sys_dup(s32(a[0]), 0, false);
      return true;
    case kDup2:
    case kDup3:
      *r = sys_dup2(s32(a[0]), s32(a[1]), nr == kDup3, nr == kDup3 ? a[2] : 0);
      return true;
    case kFcntl:
    case kFcntl64:
      *r = sys_fcntl(s32(a[0]), a[1], a[2]);
      return true;
    case kPipe:
      *r = sys_pipe2(a[0], 0);
      return true;
    case kPipe2:
      *r = sys_pipe2(a[0], a[1]);
      return true;
    case kGetdents64:
      *r = sys_getdents64(s32(a[0]), a[1], a[2]);
      return true;
    case kGetppid:
      *r = kPpid;
      return true;
    case kGetrusage:
      *r = sys_getrusage(s32(a[0]), a[1]);
      return true;
    case kClockGetres:
    case kClockGetres64:
      *r = sys_clock_getres(a[0], a[1], nr == kClockGetres64);
      return true;
    default:
      return false;
  }
}

}  // namespace rp::emu
