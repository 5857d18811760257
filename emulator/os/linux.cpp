#include "emulator/os/linux.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace rp::emu {

namespace {

// Guest address-space layout (our choice; a 750 Linux kernel's exact placement is not observable
// by correct programs): heap above the image, mmap area, stack below 2 GiB.
constexpr uint32_t kMmapBase = 0x40000000u;
constexpr uint32_t kMmapEnd = 0x78000000u;
constexpr uint32_t kStackTop = 0x7FFF0000u;
constexpr uint32_t kPage = 4096;
constexpr uint32_t kStackLimit = 8u << 20;  // what ugetrlimit(RLIMIT_STACK) reports

// Fixed identity: the run must not depend on who runs it.
constexpr int32_t kPid = 1000, kUid = 1000, kGid = 1000;
constexpr uint64_t kRealtimeEpochNs = 1767225600ull * 1000000000ull;  // 2026-01-01T00:00:00Z

// System call numbers, 32-bit PowerPC (asm/unistd_32.h of the cross toolchain).
enum Nr : uint32_t {
  kExit = 1,
  kRead = 3,
  kWrite = 4,
  kOpen = 5,
  kClose = 6,
  kTime = 13,
  kLseek = 19,
  kGetpid = 20,
  kGetuid = 24,
  kKill = 37,
  kBrk = 45,
  kGetgid = 47,
  kGeteuid = 49,
  kGetegid = 50,
  kIoctl = 54,
  kGettimeofday = 78,
  kReadlink = 85,
  kMmap = 90,
  kMunmap = 91,
  kUname = 122,
  kMprotect = 125,
  kLlseek = 140,
  kReadv = 145,
  kWritev = 146,
  kSchedYield = 158,
  kNanosleep = 162,
  kRtSigaction = 173,
  kRtSigprocmask = 174,
  kGetcwd = 182,
  kSigaltstack = 185,
  kUgetrlimit = 190,
  kMmap2 = 192,
  kMadvise = 205,
  kGettid = 207,
  kFutex = 221,
  kSetTidAddress = 232,
  kExitGroup = 234,
  kClockGettime = 246,
  kClockNanosleep = 248,
  kTgkill = 250,
  kOpenat = 286,
  kSetRobustList = 300,
  kPrlimit64 = 325,
  kGetrandom = 359,
  kStatx = 383,
  kMremap = 163,
  kSysinfo = 116,
  kRseq = 387,
  kClockGettime64 = 403,
  kClockNanosleep64 = 407,
};

// Auxiliary vector keys (elf.h / the PowerPC kernel's AT_* additions).
enum At : uint32_t {
  kAtNull = 0,
  kAtPhdr = 3,
  kAtPhent = 4,
  kAtPhnum = 5,
  kAtPagesz = 6,
  kAtBase = 7,
  kAtFlags = 8,
  kAtEntry = 9,
  kAtUid = 11,
  kAtEuid = 12,
  kAtGid = 13,
  kAtEgid = 14,
  kAtPlatform = 15,
  kAtHwcap = 16,
  kAtClktck = 17,
  kAtDcachebsize = 19,
  kAtIcachebsize = 20,
  kAtUcachebsize = 21,
  kAtIgnoreppc = 22,
  kAtSecure = 23,
  kAtRandom = 25,
  kAtHwcap2 = 26,
  kAtExecfn = 31,
};
constexpr uint32_t kHwcap750 = 0x8C000001u;  // FACTS.md section 7: 32-bit, FPU, MMU; no AltiVec

// PowerPC open(2) flags that differ from the x86-64 host's.
constexpr uint32_t kPpcDirectory = 040000, kPpcNofollow = 0100000, kPpcLargefile = 0200000,
                   kPpcDirect = 0400000;

constexpr uint32_t kSameOpenFlags = O_ACCMODE | O_CREAT | O_EXCL | O_NOCTTY | O_TRUNC | O_APPEND |
                                    O_NONBLOCK | O_DSYNC | O_CLOEXEC | O_NOATIME | O_PATH |
                                    __O_TMPFILE;

}  // namespace

uint32_t host_open_flags(uint32_t f) {
  uint32_t h = f & kSameOpenFlags;
  if (f & kPpcDirectory) h |= O_DIRECTORY;
  if (f & kPpcNofollow) h |= O_NOFOLLOW;
  if (f & kPpcDirect) h |= O_DIRECT;
  (void)kPpcLargefile;  // always large on the host
  return h;
}

uint32_t guest_open_flags(uint32_t h) {
  uint32_t f = (h & kSameOpenFlags) | kPpcLargefile;
  if (h & O_DIRECTORY) f |= kPpcDirectory;
  if (h & O_NOFOLLOW) f |= kPpcNofollow;
  if (h & O_DIRECT) f |= kPpcDirect;
  return f;
}

namespace {

int64_t neg_errno() {
  return -static_cast<int64_t>(errno);
}

uint32_t align_down(uint32_t v, uint32_t a) {
  return v & ~(a - 1);
}
uint32_t align_up(uint32_t v, uint32_t a) {
  return (v + a - 1) & ~(a - 1);
}

}  // namespace

LinuxProcess::LinuxProcess(GuestMemory& mem, std::function<uint64_t()> now_ns)
    : mem_(mem), now_ns_(std::move(now_ns)) {
  free_maps_[kMmapBase] = kMmapEnd - kMmapBase;
}

void LinuxProcess::start(Cpu& cpu, const LoadedProgram& prog, const ProcessImage& image) {
  exe_path_ = image.program_path;
  guest_path_ = image.guest_path;
  files_ = image.files;
  init_descriptors();
  brk_start_ = brk_ = align_up(prog.image_end, kPage);
  // The stack: RLIMIT_STACK below the top, as the kernel would let it grow.
  mem_.map(kStackTop - kStackLimit, kStackLimit);

  // Strings and AT_RANDOM at the top; then the pointer block, 16-byte aligned, below them.
  uint32_t top = kStackTop;
  auto push_string = [&](const std::string& s) {
    top -= static_cast<uint32_t>(s.size() + 1);
    mem_.copy_in(top, s.c_str(), s.size() + 1);
    return top;
  };
  std::vector<uint32_t> argv, envp;
  argv.push_back(push_string(guest_path_.empty() ? image.program_path : guest_path_));
  for (const auto& a : image.args) argv.push_back(push_string(a));
  for (const auto& e : image.env) envp.push_back(push_string(e));
  const uint32_t platform = push_string("ppc750");
  const uint32_t execfn = argv[0];
  top = align_down(top, 16) - 16;
  const uint32_t random_bytes = top;
  uint8_t rnd[16];
  for (auto& b : rnd)
    b = static_cast<uint8_t>(
        (random_state_ = random_state_ * 6364136223846793005ull + 1442695040888963407ull) >> 56);
  mem_.copy_in(random_bytes, rnd, sizeof rnd);

  const std::vector<std::pair<uint32_t, uint32_t>> auxv = {
      {kAtIgnoreppc, kAtIgnoreppc},
      {kAtIgnoreppc, kAtIgnoreppc},
      {kAtDcachebsize, 32},
      {kAtIcachebsize, 32},
      {kAtUcachebsize, 0},
      {kAtHwcap, kHwcap750},
      {kAtPagesz, kPage},
      {kAtClktck, 100},
      {kAtPhdr, prog.phdr_addr},
      {kAtPhent, prog.phent},
      {kAtPhnum, prog.phnum},
      {kAtBase, 0},
      {kAtFlags, 0},
      {kAtEntry, prog.entry},
      {kAtUid, kUid},
      {kAtEuid, kUid},
      {kAtGid, kGid},
      {kAtEgid, kGid},
      {kAtSecure, 0},
      {kAtRandom, random_bytes},
      {kAtHwcap2, 0},
      {kAtExecfn, execfn},
      {kAtPlatform, platform},
      {kAtNull, 0},
  };
  std::vector<uint32_t> words;
  words.push_back(static_cast<uint32_t>(argv.size()));
  words.insert(words.end(), argv.begin(), argv.end());
  words.push_back(0);
  words.insert(words.end(), envp.begin(), envp.end());
  words.push_back(0);
  for (const auto& [k, v] : auxv) {
    words.push_back(k);
    words.push_back(v);
  }
  uint32_t sp = align_down(top - static_cast<uint32_t>(words.size() * 4), 16);
  for (size_t i = 0; i < words.size(); ++i)
    mem_.write32(sp + static_cast<uint32_t>(4 * i), words[i]);
  cpu.gpr[1] = sp;
  cpu.pc = prog.entry;
}

void LinuxProcess::system_call(Cpu& cpu) {
  const uint32_t args[6] = {cpu.gpr[3], cpu.gpr[4], cpu.gpr[5], cpu.gpr[6], cpu.gpr[7], cpu.gpr[8]};
  const int64_t r = dispatch(cpu, cpu.gpr[0], args);
  // ABI: on error r3 = positive errno and CR0.SO set (FACTS.md section 7).
  if (r < 0 && r > -4096) {
    cpu.gpr[3] = static_cast<uint32_t>(-r);
    cpu.cr |= 1u << 28;
  } else {
    cpu.gpr[3] = static_cast<uint32_t>(r);
    cpu.cr &= ~(1u << 28);
  }
}

int64_t LinuxProcess::dispatch(Cpu& cpu, uint32_t nr, const uint32_t* a) {
  const auto s32 = [](uint32_t v) { return static_cast<int32_t>(v); };
  switch (nr) {
    case kExit:
    case kExitGroup:
      return sys_exit(s32(a[0]));
    case kRead:
      return sys_read(s32(a[0]), a[1], a[2]);
    case kWrite:
      return sys_write(s32(a[0]), a[1], a[2]);
    case kReadv:
      return sys_iov(s32(a[0]), a[1], a[2], false);
    case kWritev:
      return sys_iov(s32(a[0]), a[1], a[2], true);
    case kOpen:
      return sys_openat(AT_FDCWD, a[0], a[1], a[2]);
    case kOpenat:
      return sys_openat(s32(a[0]), a[1], a[2], a[3]);
    case kClose:
      return sys_close(s32(a[0]));
    case kLseek: {
      const int h = host_fd(s32(a[0]));
      if (h < 0) return -EBADF;
      const off_t r = lseek(h, s32(a[1]), s32(a[2]));
      return r < 0 ? neg_errno() : r;
    }
    case kLlseek:
      return sys_llseek(s32(a[0]), a[1], a[2], a[3], a[4]);
    case kStatx:
      return sys_statx(s32(a[0]), a[1], a[2], a[3], a[4]);
    case kBrk:
      return sys_brk(a[0]);
    case kMmap:
      return sys_mmap(a[0], a[1], a[2], a[3], s32(a[4]), a[5]);
    case kMmap2:
      return sys_mmap(a[0], a[1], a[2], a[3], s32(a[4]), uint64_t{a[5]} * kPage);
    case kMunmap:
      return sys_munmap(a[0], a[1]);
    case kMprotect:
    case kMadvise:
      return 0;  // no protection modelled; advice is advice
    case kClockGettime:
      return sys_clock_gettime(a[0], a[1], false);
    case kClockGettime64:
      return sys_clock_gettime(a[0], a[1], true);
    case kGettimeofday:
      return sys_gettimeofday(a[0]);
    case kTime: {
      const uint32_t t = static_cast<uint32_t>(realtime_ns() / 1000000000ull);
      if (a[0]) mem_.write32(a[0], t);
      return t;
    }
    case kNanosleep:
      return sys_nanosleep(a[0], false);
    case kClockNanosleep:
      return sys_nanosleep(a[2], false);
    case kClockNanosleep64:
      return sys_nanosleep(a[2], true);
    case kUname:
      return sys_uname(a[0]);
    case kGetcwd:
      return sys_getcwd(a[0], a[1]);
    case kReadlink:
      return sys_readlink(a[0], a[1], a[2]);
    case kUgetrlimit:
      return sys_getrlimit(a[0], a[1]);
    case kPrlimit64:
      return sys_prlimit64(a[0], a[1], a[2], a[3]);
    case kGetrandom:
      return sys_getrandom(a[0], a[1]);
    case kGetpid:
    case kGettid:
    case kSetTidAddress:
      return kPid;
    case kGetuid:
    case kGeteuid:
      return kUid;
    case kGetgid:
    case kGetegid:
      return kGid;
    case kIoctl:
      return -ENOTTY;  // no terminals: stdio is fully buffered, output is the same
    case kRtSigaction:
    case kRtSigprocmask:
    case kSigaltstack:
      // No signal is ever delivered, so recording handlers is enough; old values read as zero.
      if (nr == kRtSigaction && a[2]) mem_.fill(a[2], 0, 16);
      if (nr == kRtSigprocmask && a[2]) mem_.fill(a[2], 0, 8);
      return 0;
    case kSchedYield:
      return 0;
    case kFutex:
      return (a[1] & 0x7F) == 1 ? 0 : -EAGAIN;  // one thread: WAKE wakes nobody
    case kKill:
    case kTgkill:
      return sys_kill(s32(nr == kKill ? a[1] : a[2]));
    case kSetRobustList:
    case kRseq:
      return -ENOSYS;  // glibc copes (FACTS.md section 7); deliberate, not counted
    case kMremap:
    case kSysinfo:
      // glibc falls back without them (realloc copies; qsort and sysconf assume no memory
      // limit), and answering them would change what the pinned programs execute. Deliberate,
      // not counted (docs/emulator.md).
      return -ENOSYS;
    default: {
      int64_t r = 0;
      return dispatch_fs(nr, a, &r) ? r : unimplemented(nr);
    }
  }
  (void)cpu;
}

int64_t LinuxProcess::unimplemented(uint32_t nr) {
  ++unimplemented_count_;
  ++unimplemented_[nr];
  return -ENOSYS;
}

int64_t LinuxProcess::sys_exit(int32_t status) {
  exited_ = true;
  exit_status_ = status & 0xFF;
  return 0;
}

// A signal the guest sends itself. No handler ever runs (none is delivered), so a signal whose
// default action is to terminate ends the run; those ignored by default are ignored.
int64_t LinuxProcess::sys_kill(int32_t sig) {
  constexpr int32_t kSigchld = 17, kSigcont = 18, kSigurg = 23, kSigwinch = 28;
  if (sig == 0 || sig == kSigchld || sig == kSigcont || sig == kSigurg || sig == kSigwinch) {
    return 0;
  }
  exited_ = true;
  fatal_signal_ = sig;
  exit_status_ = 128 + sig;  // what a shell reports for a process killed by sig
  return 0;
}

std::string LinuxProcess::guest_string(uint32_t addr) const {
  const char* p = reinterpret_cast<const char*>(mem_.host(addr));
  return std::string(p, strnlen(p, 4096));
}

int64_t LinuxProcess::sys_brk(uint32_t addr) {
  if (addr == 0 || addr < brk_start_ || addr >= kMmapBase) return brk_;
  // Memory given back and taken again must read as zero, as fresh kernel pages do.
  if (addr < brk_) {
    mem_.fill(addr, 0, align_up(addr, kPage) - addr);
    mem_.unmap(align_up(addr, kPage), align_up(brk_, kPage) - align_up(addr, kPage));
  } else {
    mem_.map(brk_, addr - brk_);
  }
  brk_ = addr;
  return brk_;
}

int64_t LinuxProcess::sys_mmap(uint32_t addr, uint32_t len, uint32_t, uint32_t flags, int32_t fd,
                               uint64_t offset) {
  constexpr uint32_t kMapFixed = 0x10, kMapAnonymous = 0x20;
  if (len == 0) return -EINVAL;
  len = align_up(len, kPage);
  uint32_t where = 0;
  if (flags & kMapFixed) {
    if (addr % kPage) return -EINVAL;  // as Linux
    where = addr;
  } else {
    auto it = std::find_if(free_maps_.begin(), free_maps_.end(),
                           [len](const auto& r) { return r.second >= len; });
    if (it == free_maps_.end()) return -ENOMEM;
    where = it->first;
    const uint32_t rest = it->second - len;
    free_maps_.erase(it);
    if (rest) free_maps_[where + len] = rest;
  }
  mem_.map(where, len);
  mem_.zero_pages(where, len);
  if (!(flags & kMapAnonymous)) {
    const int h = host_fd(fd);
    if (h < 0) return -EBADF;
    const ssize_t n = pread(h, mem_.host(where), len, static_cast<off_t>(offset));
    if (n < 0) return neg_errno();
  }
  return where;
}

int64_t LinuxProcess::sys_munmap(uint32_t addr, uint32_t len) {
  len = align_up(len, kPage);
  if (addr < kMmapBase || addr + len > kMmapEnd) {
    mem_.unmap(addr, len);  // e.g. a MAP_FIXED mapping elsewhere
    return 0;
  }
  mem_.unmap(addr, len);
  // Return the range to the free list, merging with neighbours.
  uint32_t start = addr, length = len;
  auto next = free_maps_.lower_bound(start);
  if (next != free_maps_.end() && next->first == start + length) {
    length += next->second;
    next = free_maps_.erase(next);
  }
  if (next != free_maps_.begin()) {
    auto prev = std::prev(next);
    if (prev->first + prev->second == start) {
      start = prev->first;
      length += prev->second;
      free_maps_.erase(prev);
    }
  }
  free_maps_[start] = length;
  return 0;
}

int64_t LinuxProcess::device_read(GuestDevice* d, uint32_t buf, uint32_t count) {
  uint64_t wake_at = 0;
  const uint64_t now = now_ns_() + sleep_ns_;
  const int64_t n = d->read(mem_.host(buf), count, now, &wake_at);
  if (wake_at > now) sleep_ns_ += wake_at - now;  // the data exists only from wake_at on
  return n;
}

int64_t LinuxProcess::sys_read(int32_t fd, uint32_t buf, uint32_t count) {
  if (GuestDevice* d = device(fd)) return device_read(d, buf, count);
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  const ssize_t n = read(h, mem_.host(buf), count);
  return n < 0 ? neg_errno() : n;
}

int64_t LinuxProcess::sys_write(int32_t fd, uint32_t buf, uint32_t count) {
  if (GuestDevice* d = device(fd)) return d->write(mem_.host(buf), count, now_ns_() + sleep_ns_);
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  const ssize_t n = write(h, mem_.host(buf), count);
  return n < 0 ? neg_errno() : n;
}

int64_t LinuxProcess::sys_iov(int32_t fd, uint32_t iov, uint32_t count, bool is_write) {
  if (count > 1024) return -EINVAL;
  if (GuestDevice* d = device(fd)) {
    int64_t total = 0;
    for (uint32_t i = 0; i < count; ++i) {
      const uint32_t base = mem_.read32(iov + 8 * i), len = mem_.read32(iov + 8 * i + 4);
      if (len == 0) continue;
      const int64_t n = is_write ? d->write(mem_.host(base), len, now_ns_() + sleep_ns_)
                                 : device_read(d, base, len);
      if (n < 0) return total ? total : n;
      total += n;
      if (static_cast<uint32_t>(n) < len) break;
    }
    return total;
  }
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  std::vector<iovec> host(count);
  for (uint32_t i = 0; i < count; ++i) {
    host[i].iov_base = mem_.host(mem_.read32(iov + 8 * i));
    host[i].iov_len = mem_.read32(iov + 8 * i + 4);
  }
  const ssize_t n = is_write ? writev(h, host.data(), static_cast<int>(count))
                             : readv(h, host.data(), static_cast<int>(count));
  return n < 0 ? neg_errno() : n;
}

int64_t LinuxProcess::sys_llseek(int32_t fd, uint32_t hi, uint32_t lo, uint32_t result,
                                 uint32_t whence) {
  const int h = host_fd(fd);
  if (h < 0) return -EBADF;
  const off_t r = lseek(h, static_cast<off_t>((uint64_t{hi} << 32) | lo), static_cast<int>(whence));
  if (r < 0) return neg_errno();
  mem_.write64(result, static_cast<uint64_t>(r));
  return 0;
}

// struct statx is the same on every architecture apart from byte order: copy it field by field.
int64_t LinuxProcess::sys_statx(int32_t dirfd, uint32_t path, uint32_t flags, uint32_t mask,
                                uint32_t buf) {
  const HostPath hp = resolve(static_cast<int32_t>(dirfd), path);
  if (hp.dir == -1) return -EBADF;
  struct statx st;
  if (statx(hp.dir, hp.path.c_str(), static_cast<int>(flags), mask, &st) < 0) {
    return neg_errno();
  }
  mem_.fill(buf, 0, 256);
  mem_.write32(buf + 0, st.stx_mask);
  mem_.write32(buf + 4, st.stx_blksize);
  mem_.write64(buf + 8, st.stx_attributes);
  mem_.write32(buf + 16, st.stx_nlink);
  mem_.write32(buf + 20, st.stx_uid);
  mem_.write32(buf + 24, st.stx_gid);
  mem_.write16(buf + 28, st.stx_mode);
  mem_.write64(buf + 32, st.stx_ino);
  mem_.write64(buf + 40, st.stx_size);
  mem_.write64(buf + 48, st.stx_blocks);
  mem_.write64(buf + 56, st.stx_attributes_mask);
  const struct statx_timestamp* ts[4] = {&st.stx_atime, &st.stx_btime, &st.stx_ctime,
                                         &st.stx_mtime};
  for (int i = 0; i < 4; ++i) {
    mem_.write64(buf + 64 + 16 * i, static_cast<uint64_t>(ts[i]->tv_sec));
    mem_.write32(buf + 72 + 16 * i, ts[i]->tv_nsec);
  }
  mem_.write32(buf + 128, st.stx_rdev_major);
  mem_.write32(buf + 132, st.stx_rdev_minor);
  mem_.write32(buf + 136, st.stx_dev_major);
  mem_.write32(buf + 140, st.stx_dev_minor);
  return 0;
}

uint64_t LinuxProcess::realtime_ns() const {
  return kRealtimeEpochNs + now_ns_() + sleep_ns_;
}

// Every clock is the emulated clock: CLOCK_REALTIME from a fixed epoch, the others from zero.
int64_t LinuxProcess::sys_clock_gettime(uint32_t clock, uint32_t ts, bool time64) {
  constexpr uint32_t kClockRealtime = 0;
  const uint64_t ns = clock == kClockRealtime ? realtime_ns() : now_ns_() + sleep_ns_;
  if (!ts) return 0;
  if (time64) {
    mem_.write64(ts, ns / 1000000000ull);
    mem_.write32(ts + 8, 0);  // padding word of the 64-bit timespec's nanoseconds
    mem_.write32(ts + 12, static_cast<uint32_t>(ns % 1000000000ull));
  } else {
    mem_.write32(ts, static_cast<uint32_t>(ns / 1000000000ull));
    mem_.write32(ts + 4, static_cast<uint32_t>(ns % 1000000000ull));
  }
  return 0;
}

int64_t LinuxProcess::sys_gettimeofday(uint32_t tv) {
  const uint64_t ns = realtime_ns();
  if (tv) {
    mem_.write32(tv, static_cast<uint32_t>(ns / 1000000000ull));
    mem_.write32(tv + 4, static_cast<uint32_t>((ns % 1000000000ull) / 1000));
  }
  return 0;
}

// Sleeping advances the emulated clock without executing instructions.
int64_t LinuxProcess::sys_nanosleep(uint32_t req, bool time64) {
  if (!req) return -EFAULT;
  const uint64_t sec = time64 ? mem_.read64(req) : mem_.read32(req);
  const uint32_t nsec = time64 ? mem_.read32(req + 12) : mem_.read32(req + 4);
  sleep_ns_ += sec * 1000000000ull + nsec;
  return 0;
}

int64_t LinuxProcess::sys_uname(uint32_t buf) {
  const char* fields[6] = {"Linux", "rad750", "6.1.0", "#1 roverpil", "ppc", "(none)"};
  mem_.fill(buf, 0, 6 * 65);
  for (int i = 0; i < 6; ++i) mem_.copy_in(buf + 65 * i, fields[i], std::strlen(fields[i]));
  return 0;
}

int64_t LinuxProcess::sys_readlink(uint32_t path, uint32_t buf, uint32_t size) {
  if (guest_string(path) != "/proc/self/exe") return -ENOENT;
  char resolved[4096];
  const std::string exe = !guest_path_.empty()                    ? guest_path_
                          : realpath(exe_path_.c_str(), resolved) ? std::string(resolved)
                                                                  : exe_path_;
  const uint32_t n = std::min<uint32_t>(size, static_cast<uint32_t>(exe.size()));
  mem_.copy_in(buf, exe.data(), n);
  return n;
}

int64_t LinuxProcess::sys_getrlimit(uint32_t resource, uint32_t rlim) {
  constexpr uint32_t kRlimitStack = 3, kInfinity = 0xFFFFFFFFu;
  const uint32_t v = resource == kRlimitStack ? kStackLimit : kInfinity;
  mem_.write32(rlim, v);
  mem_.write32(rlim + 4, resource == kRlimitStack ? kInfinity : v);
  return 0;
}

int64_t LinuxProcess::sys_prlimit64(uint32_t, uint32_t resource, uint32_t, uint32_t old_limit) {
  constexpr uint32_t kRlimitStack = 3;
  constexpr uint64_t kInfinity = ~uint64_t{0};
  if (old_limit) {
    mem_.write64(old_limit, resource == kRlimitStack ? kStackLimit : kInfinity);
    mem_.write64(old_limit + 8, kInfinity);
  }
  return 0;
}

// Deterministic bytes: a run must repeat exactly (the ground is the time master).
int64_t LinuxProcess::sys_getrandom(uint32_t buf, uint32_t len) {
  for (uint32_t i = 0; i < len; ++i) {
    random_state_ = random_state_ * 6364136223846793005ull + 1442695040888963407ull;
    mem_.write8(buf + i, static_cast<uint8_t>(random_state_ >> 56));
  }
  return len;
}

}  // namespace rp::emu
