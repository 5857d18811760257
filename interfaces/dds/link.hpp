#pragma once
// A small C++ wrapper over the Cyclone DDS C API for the ground–flight link.
// Every participant is created in its own domain with the loopback-only, multicast-off
// configuration of FACTS.md §8 (explicit dds_create_domain: CYCLONEDDS_URI is not consulted).
// Reliable, keep-all QoS; every return code is checked and turned into a LinkError with context.
#include <dds/dds.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "interfaces/codec/messages.hpp"

namespace rp::link {

class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Partitions of a run are "roverpil/<pid>-<n>"; tools that only watch use the wildcard.
inline const std::string kDefaultPartition = "roverpil";
inline const std::string kWatchPartition = "roverpil*";
// A partition name no other live run on this machine holds (from the process id and a counter).
std::string run_partition();

// The Cyclone DDS XML used for every domain: loopback interface, no multicast, unicast discovery
// to 127.0.0.1 with automatic participant indices.
std::string loopback_config();

// A participant in `domain_id` whose readers and writers all live in DDS partition `partition`.
// A run names its own partition and hands it to the flight it starts, so that a stale flight left
// on the same domain (one whose ground was killed) never matches the next run's endpoints.
class Participant {
 public:
  explicit Participant(std::uint32_t domain_id, const std::string& partition = kDefaultPartition);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  dds_entity_t handle() const { return participant_; }
  dds_entity_t publisher() const { return publisher_; }
  dds_entity_t subscriber() const { return subscriber_; }
  const std::string& partition() const { return partition_; }
  std::uint32_t domain_id() const { return domain_id_; }

 private:
  std::uint32_t domain_id_;
  std::string partition_;
  dds_entity_t domain_ = 0, participant_ = 0, publisher_ = 0, subscriber_ = 0;
};

// One topic's writer or reader, on the codec's message types.
enum class Topic { kSensorFrame, kDriveCommand, kCycleReport, kShutdown };

class Writer {
 public:
  Writer(Participant& p, Topic topic);
  // Blocks until `count` readers matched or the host-time deadline passes (false then).
  bool wait_for_readers(int count, double timeout_s);
  int matched_readers();  // readers matched now
  void write(const msg::SensorFrame& m);
  void write(const msg::DriveCommand& m);
  void write(const msg::CycleReport& m);
  void write_shutdown();

 private:
  void write_sample(const void* sample, const char* what);
  Topic topic_;
  dds_entity_t topic_entity_ = 0, writer_ = 0;
};

class Reader {
 public:
  Reader(Participant& p, Topic topic);
  ~Reader();
  // Waits up to timeout_s (host time) for the next sample; false on timeout.
  bool take(msg::SensorFrame& out, double timeout_s);
  bool take(msg::DriveCommand& out, double timeout_s);
  bool take(msg::CycleReport& out, double timeout_s);
  bool take_shutdown(double timeout_s);

 private:
  template <class Sample, class F>
  bool take_one(double timeout_s, F&& convert);
  Topic topic_;
  dds_entity_t topic_entity_ = 0, reader_ = 0, waitset_ = 0, condition_ = 0;
};

}  // namespace rp::link
