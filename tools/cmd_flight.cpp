// roverpil flight --domain N --partition NAME --params FILE [--ace-seconds S] [--overhead-seconds
// S] The native flight: the same main loop as flight-nav, its port backed by DDS instead of file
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
#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

class DdsPort final : public rp::flight::FlightPort {
 public:
  DdsPort(std::uint32_t domain, const std::string& partition, double ace_s, double overhead_s)
      : participant_(domain, partition),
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

std::vector<std::uint8_t> read_params(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw rp::tools::UsageError{"--params " + path + ": cannot be opened"};
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                        std::istreambuf_iterator<char>());
  if (f.bad()) throw rp::tools::UsageError{"--params " + path + ": cannot be read"};
  return bytes;
}

int cmd_flight(int argc, char** argv) {
  double domain = 0, ace_s = 0.015, overhead_s = 0.5;
  std::string path, model, partition = rp::link::kDefaultPartition;
  rp::tools::Cli cli("flight",
                     "The native flight over DDS. roverpil run starts it; by hand, give it the "
                     "domain and partition of a ground that is waiting for it.");
  cli.number("--domain", domain, 1, 100, "DDS domain id", true)->required();
  cli.app().add_option("--partition", partition, "DDS partition of the run")->capture_default_str();
  cli.app()
      .add_option("--params", path, "the planner parameters (a cycle record, .rpcy)")
      ->required()
      ->type_name("FILE");
  cli.app()
      .add_option("--model", model, "the learned heuristic's model file (docs/learned.md)")
      ->type_name("FILE");
  cli.number("--ace-seconds", ace_s, 0, 10, "modelled seconds per ACE evaluation [s]");
  cli.number("--overhead-seconds", overhead_s, 0, 600, "modelled non-ACE planning time [s]");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  try {
    const std::vector<std::uint8_t> bytes = read_params(path);  // closed before the run
    rp::flight::CycleRecord record;
    std::string error;
    if (!rp::flight::decode_record(bytes.data(), bytes.size(), record, error))
      throw rp::tools::UsageError{path + ": " + error};
    rp::flight::Planner planner(record.params);
    if (!rp::flight::load_model_file(planner, model, error)) throw rp::tools::UsageError{error};
    DdsPort port(static_cast<std::uint32_t>(domain), partition, ace_s, overhead_s);
    const int rc = rp::flight::run_flight_loop(planner, port, error);
    if (rc != 0) std::fprintf(stderr, "roverpil flight: %s\n", error.c_str());
    return rc;
  } catch (const rp::tools::UsageError& e) {
    std::fprintf(stderr, "roverpil flight: %s\n", e.what.c_str());
    return rp::tools::kBadInput;
  } catch (const std::ios_base::failure& e) {  // a directory given as --params
    std::fprintf(stderr, "roverpil flight: --params %s: %s\n", path.c_str(), e.what());
    return rp::tools::kBadInput;
  } catch (const rp::link::LinkError& e) {
    std::fprintf(stderr, "roverpil flight: %s\n", e.what());
    return rp::tools::kInfrastructure;
  }
}

}  // namespace

RP_REGISTER_COMMAND("flight", "the native flight process over DDS (started by roverpil run)",
                    cmd_flight);
