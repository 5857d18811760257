// roverpil flight --domain N --params FILE [--ace-seconds S] [--overhead-seconds S]
// The native flight: the same main loop as flight-nav, its port backed by DDS instead of file
// descriptors. Host time would make runs irreproducible, so the issue time follows the paper's
// model: t_issue = t_ready + n_ACE × ace_seconds + overhead_seconds (ARCHITECTURE.md).
// Exits when the ground says shutdown, or when the ground process that started it is gone.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "flight/app/cycle_record.hpp"
#include "flight/app/flight_loop.hpp"
#include "interfaces/dds/link.hpp"
#include "tools/args.hpp"
#include "tools/command.hpp"

namespace {

class DdsPort final : public rp::flight::FlightPort {
 public:
  DdsPort(std::uint32_t domain, double ace_s, double overhead_s)
      : participant_(domain),
        frames_(participant_, rp::link::Topic::kSensorFrame),
        shutdown_(participant_, rp::link::Topic::kShutdown),
        commands_(participant_, rp::link::Topic::kDriveCommand),
        reports_(participant_, rp::link::Topic::kCycleReport),
        ace_s_(ace_s),
        overhead_s_(overhead_s),
        parent_(getppid()) {}

  bool receive(rp::msg::SensorFrame& frame, std::string& error) override {
    for (;;) {
      if (frames_.take(frame, 0.2)) {
        if (have_last_ && frame.cycle <= last_) {
          error = "frame for cycle " + std::to_string(frame.cycle) + " after cycle " +
                  std::to_string(last_);
          return false;
        }
        have_last_ = true;
        last_ = frame.cycle;
        return true;
      }
      if (shutdown_.take_shutdown(0.0)) return false;
      if (getppid() != parent_) {
        error = "the ground process is gone";
        return false;
      }
    }
  }
  bool send(const rp::msg::DriveCommand& c, const rp::msg::CycleReport& r, std::string&) override {
    reports_.write(r);  // the report first: the ground reads it once the command arrives
    commands_.write(c);
    return true;
  }
  rp::flight::Clock& clock() override { return clock_; }
  double issue_time(const rp::msg::SensorFrame& f, const rp::flight::CycleResult& r) override {
    return f.t_ready_s + r.stats.ace_evaluations * ace_s_ + overhead_s_;
  }

 private:
  rp::link::Participant participant_;
  rp::link::Reader frames_, shutdown_;
  rp::link::Writer commands_, reports_;
  rp::flight::NullClock clock_;  // no phase times natively: they would be host time
  double ace_s_, overhead_s_;
  pid_t parent_;
  bool have_last_ = false;
  std::uint32_t last_ = 0;
};

int cmd_flight(int argc, char** argv) {
  try {
    rp::tools::Args a(argc, argv, {"domain", "params", "ace-seconds", "overhead-seconds"}, {});
    if (!a.has("domain") || !a.has("params"))
      throw rp::tools::UsageError{"--domain N and --params FILE are required"};
    const std::string path = a.get("params", "");
    std::ifstream f(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                          std::istreambuf_iterator<char>());
    if (!f.good() && !f.eof()) throw rp::tools::UsageError{"cannot read '" + path + "'"};
    rp::flight::CycleRecord record;
    std::string error;
    if (!rp::flight::decode_record(bytes.data(), bytes.size(), record, error))
      throw rp::tools::UsageError{path + ": " + error};
    rp::flight::Planner planner(record.params);
    DdsPort port(static_cast<std::uint32_t>(a.number("domain", 0)), a.number("ace-seconds", 0.015),
                 a.number("overhead-seconds", 0.5));
    const int rc = rp::flight::run_flight_loop(planner, port, error);
    if (rc != 0) std::fprintf(stderr, "roverpil flight: %s\n", error.c_str());
    return rc;
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil flight: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const rp::link::LinkError& e) {
    std::fprintf(stderr, "roverpil flight: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
}

}  // namespace

RP_REGISTER_COMMAND("flight", "the native flight process over DDS (started by roverpil run)",
                    cmd_flight);
