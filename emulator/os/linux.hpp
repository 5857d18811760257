#pragma once
// The Linux personality: the process's initial stack and auxv (FACTS.md section 7) and the system
// calls static glibc and libstdc++ make. Everything else answers ENOSYS and is counted.
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "emulator/isa/cpu.hpp"
#include "emulator/os/elf_loader.hpp"

namespace rp::emu {

struct ProcessImage {
  std::string program_path;       // the host file loaded
  std::vector<std::string> args;  // argv[1..]
  std::vector<std::string> env;   // NAME=VALUE, in order
  // What the guest sees as its own name: argv[0], AT_EXECFN and readlink("/proc/self/exe").
  // Empty: program_path as given for argv[0] and its absolute host path for /proc/self/exe (as
  // qemu-ppc does). Set it to make a run independent of where the program lies: its length
  // moves the initial stack, and glibc's start-up copies the /proc/self/exe answer.
  std::string guest_path;
  // --file GUEST=HOST: opening exactly GUEST opens HOST, so that a program can be given a fixed
  // path for a file whose host location varies (the flight's parameter file in a run folder).
  std::vector<std::pair<std::string, std::string>> files;
};

// A file descriptor served by the host program instead of a host file: the PIL bridge's frame
// and command streams (emulator/pil). read() may ask the clock to advance to wake_at_ns before
// the guest sees the data (a frame is not available before its disparity is ready).
class GuestDevice {
 public:
  virtual ~GuestDevice() = default;
  // Returns bytes read (0 = end of file) or -errno; sets *wake_at_ns (0 = no constraint).
  virtual int64_t read(uint8_t* dst, uint32_t n, uint64_t now_ns, uint64_t* wake_at_ns) = 0;
  // Returns bytes written or -errno.
  virtual int64_t write(const uint8_t* src, uint32_t n, uint64_t now_ns) = 0;
};

// PowerPC open(2) flags to the host's and back (O_DIRECTORY, O_NOFOLLOW, O_DIRECT, O_LARGEFILE
// differ).
uint32_t host_open_flags(uint32_t ppc_flags);
uint32_t guest_open_flags(uint32_t host_flags);

class LinuxProcess {
 public:
  // now_ns: emulated nanoseconds since the program started (the timing model's clock).
  LinuxProcess(GuestMemory& mem, std::function<uint64_t()> now_ns);

  // Lays out argc/argv/envp/auxv and the strings; sets r1 and the program break.
  void start(Cpu& cpu, const LoadedProgram& prog, const ProcessImage& image);

  // Executes the system call in r0 with arguments r3..r8; result in r3, CR0.SO on error.
  void system_call(Cpu& cpu);

  bool exited() const { return exited_; }
  int exit_status() const { return exit_status_; }
  int fatal_signal() const { return fatal_signal_; }  // non-zero: killed itself with kill/tgkill
  uint64_t unimplemented_syscalls() const { return unimplemented_count_; }
  const std::map<uint32_t, uint64_t>& unimplemented_by_number() const { return unimplemented_; }
  uint64_t sleep_ns() const { return sleep_ns_; }
  // Serves guest fd `fd` with `device` (not owned) instead of a host descriptor.
  void attach_device(int32_t fd, GuestDevice* device) { devices_[fd] = device; }

 private:
  int64_t dispatch(Cpu& cpu, uint32_t nr, const uint32_t* a);
  int64_t sys_brk(uint32_t addr);
  int64_t sys_mmap(uint32_t addr, uint32_t len, uint32_t prot, uint32_t flags, int32_t fd,
                   uint64_t offset);
  int64_t sys_munmap(uint32_t addr, uint32_t len);
  int64_t sys_read(int32_t fd, uint32_t buf, uint32_t count);
  int64_t sys_write(int32_t fd, uint32_t buf, uint32_t count);
  int64_t sys_iov(int32_t fd, uint32_t iov, uint32_t count, bool is_write);
  int64_t sys_openat(int32_t dirfd, uint32_t path, uint32_t flags, uint32_t mode);
  int64_t sys_close(int32_t fd);
  // linux_fs.cpp: descriptors, working directory and path calls.
  struct HostPath {
    int dir;  // host directory descriptor (or AT_FDCWD); -1: the guest's dirfd is not open
    std::string path;
  };
  void init_descriptors();
  int host_fd(int32_t guest) const;  // -1 when the guest has no such descriptor
  int32_t add_fd(int host, int32_t lowest);
  void drop_fd(int32_t guest);
  int host_dir(int32_t dirfd) const;
  HostPath resolve(int32_t dirfd, uint32_t path) const;
  bool dispatch_fs(uint32_t nr, const uint32_t* a, int64_t* r);
  int64_t path_call(uint32_t nr, const uint32_t* a);
  int64_t truncate_at(const HostPath& hp, uint64_t length);
  int64_t sys_dup(int32_t fd, int32_t lowest, bool cloexec);
  int64_t sys_dup2(int32_t fd, int32_t to, bool is_dup3, uint32_t flags);
  int64_t sys_fcntl(int32_t fd, uint32_t cmd, uint32_t arg);
  int64_t sys_pipe2(uint32_t fds, uint32_t flags);
  int64_t sys_getdents64(int32_t fd, uint32_t buf, uint32_t count);
  int64_t sys_chdir(int32_t dirfd, uint32_t path);
  int64_t sys_getrusage(int32_t who, uint32_t buf);
  int64_t sys_clock_getres(uint32_t clock, uint32_t ts, bool time64);
  int64_t sys_llseek(int32_t fd, uint32_t hi, uint32_t lo, uint32_t result, uint32_t whence);
  int64_t sys_statx(int32_t dirfd, uint32_t path, uint32_t flags, uint32_t mask, uint32_t buf);
  int64_t sys_clock_gettime(uint32_t clock, uint32_t ts, bool time64);
  int64_t sys_gettimeofday(uint32_t tv);
  int64_t sys_uname(uint32_t buf);
  int64_t sys_getcwd(uint32_t buf, uint32_t size);
  int64_t sys_readlink(uint32_t path, uint32_t buf, uint32_t size);
  int64_t sys_getrlimit(uint32_t resource, uint32_t rlim);
  int64_t sys_prlimit64(uint32_t pid, uint32_t resource, uint32_t new_limit, uint32_t old_limit);
  int64_t sys_getrandom(uint32_t buf, uint32_t len);
  int64_t sys_nanosleep(uint32_t req, bool time64);
  int64_t sys_kill(int32_t sig);
  int64_t sys_exit(int32_t status);
  int64_t unimplemented(uint32_t nr);

  std::string guest_string(uint32_t addr) const;
  uint64_t realtime_ns() const;
  GuestDevice* device(int32_t fd) const {
    const auto it = devices_.find(fd);
    return it == devices_.end() ? nullptr : it->second;
  }
  int64_t device_read(GuestDevice* d, uint32_t buf, uint32_t count);

  GuestMemory& mem_;
  std::function<uint64_t()> now_ns_;
  std::string exe_path_;
  std::string guest_path_;
  uint32_t brk_start_ = 0, brk_ = 0;
  std::map<uint32_t, uint32_t> free_maps_;  // mmap area: start -> length of free ranges
  std::map<int32_t, int> fds_;              // guest descriptor -> host descriptor
  int cwd_fd_ = -100;                       // the guest's working directory (AT_FDCWD: the host's)
  std::vector<std::pair<std::string, std::string>> files_;
  std::map<int32_t, GuestDevice*> devices_;
  uint64_t random_state_ = 0x853C49E6748FEA9Bull;  // deterministic getrandom/AT_RANDOM
  uint64_t sleep_ns_ = 0;
  bool exited_ = false;
  int exit_status_ = 0;
  int fatal_signal_ = 0;
  uint64_t unimplemented_count_ = 0;
  std::map<uint32_t, uint64_t> unimplemented_;
};

}  // namespace rp::emu
