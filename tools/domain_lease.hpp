#pragma once
// A DDS domain id held for the length of one run, so that concurrent runs on one machine (a
// suite's jobs, parallel ctest, a user's own runs) never share a domain: each id is an exclusive
// flock on a file in the temporary directory, released when the process exits.
//
// Ids are 1..kMaxDomain. DDSI maps domain d to UDP ports from 7400 + 250·d (+ up to 111 for 50
// participants); above d = 100 those ports enter Linux's ephemeral range (32768-60999), where the
// kernel hands the same numbers to other sockets and a participant can fail to bind.
#include <string>

namespace rp::tools {

constexpr int kMaxDomain = 100;

class DomainLease {
 public:
  // requested < 0: the first free id, starting from one derived from the process id. Otherwise
  // that id, which must be in 1..kMaxDomain and not held by another run. Throws UsageError.
  explicit DomainLease(long long requested);
  ~DomainLease();
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  int id() const { return id_; }
  // The locked descriptor: a child that inherits it keeps the domain taken while it lives.
  int fd() const { return fd_; }

 private:
  bool try_lock(int id);
  int id_ = -1;
  int fd_ = -1;
};

}  // namespace rp::tools
