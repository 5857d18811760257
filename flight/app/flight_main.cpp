// flight-nav: the flight software's main program, for the host and the PowerPC 750.
//   flight-nav RECORD_PARAMS_FILE [MODEL_FILE]
// Frames arrive on fd 3 and commands + reports leave on fd 4, as framed messages
// (interfaces/codec/messages.hpp). Under `roverpil emu` the PIL bridge connects those descriptors
// to DDS and keeps the emulated clock; CLOCK_MONOTONIC is then emulated time. The planner's
// parameters come from a cycle record (docs/record-format.md) whose input section is ignored; the
// learned heuristic's weights, when given, from a model file (docs/learned.md), read at boot and
// refused (exit 2) if it does not match this flight.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "flight/app/cycle_record.hpp"
#include "flight/app/flight_loop.hpp"
#include "flight/app/posix_io.hpp"

namespace {

constexpr int kFrameFd = 3;
constexpr int kCommandFd = 4;

// Reads exactly n bytes; false at end of file (eof set) or on an error.
bool read_all(int fd, std::uint8_t* p, std::size_t n, bool* eof) {
  *eof = false;
  while (n > 0) {
    const ssize_t r = read(fd, p, n);
    if (r == 0) {
      *eof = true;
      return false;
    }
    if (r < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

bool write_all(int fd, const std::vector<std::uint8_t>& b) {
  std::size_t done = 0;
  while (done < b.size()) {
    const ssize_t w = write(fd, b.data() + done, b.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    done += static_cast<std::size_t>(w);
  }
  return true;
}

class FdPort final : public rp::flight::FlightPort {
 public:
  bool receive(rp::msg::SensorFrame& frame, std::string& error) override {
    std::uint8_t header[rp::msg::kHeaderSize];
    bool eof = false;
    if (!read_all(kFrameFd, header, sizeof header, &eof)) {
      if (!eof) error = std::string("frame input: ") + std::strerror(errno);
      return false;  // end of input is a shutdown
    }
    rp::msg::FrameHeader h;
    if (!rp::msg::parse_header(header, h, error)) return false;
    body_.resize(h.payload_length + 4);
    if (!read_all(kFrameFd, body_.data(), body_.size(), &eof)) {
      error = "frame input: truncated frame";
      return false;
    }
    if (h.type == rp::msg::Type::kShutdown) return false;
    if (h.type != rp::msg::Type::kSensorFrame) {
      error =
          "frame input: expected a SensorFrame, got message type " + std::to_string(int(h.type));
      return false;
    }
    if (!rp::msg::decode(body_.data(), body_.size(), frame, error)) return false;
    if (have_last_ && frame.cycle <= last_cycle_) {
      error = "frame input: cycle " + std::to_string(frame.cycle) + " after cycle " +
              std::to_string(last_cycle_);
      return false;
    }
    have_last_ = true;
    last_cycle_ = frame.cycle;
    return true;
  }
  bool send(const rp::msg::DriveCommand& c, const rp::msg::CycleReport& r,
            std::string& error) override {
    if (write_all(kCommandFd, rp::msg::encode(c)) && write_all(kCommandFd, rp::msg::encode(r)))
      return true;
    error = std::string("command output: ") + std::strerror(errno);
    return false;
  }
  rp::flight::Clock& clock() override { return clock_; }
  double issue_time(const rp::msg::SensorFrame&, const rp::flight::CycleResult&) override {
    return clock_.now_s();
  }

 private:
  rp::flight::MonotonicClock clock_;
  std::vector<std::uint8_t> body_;
  bool have_last_ = false;
  std::uint32_t last_cycle_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr,
                 "usage: flight-nav PARAMS_RECORD [MODEL]   (frames on fd 3, commands on fd 4)\n");
    return 2;
  }
  std::vector<std::uint8_t> bytes;
  rp::flight::CycleRecord record;
  std::string error;
  if (!rp::flight::read_file(argv[1], bytes)) {
    std::fprintf(stderr, "flight-nav: cannot read '%s'\n", argv[1]);
    return 2;
  }
  if (!rp::flight::decode_record(bytes.data(), bytes.size(), record, error)) {
    std::fprintf(stderr, "flight-nav: %s: %s\n", argv[1], error.c_str());
    return 2;
  }
  rp::flight::Planner planner(record.params);
  if (!rp::flight::load_model_file(planner, argc == 3 ? argv[2] : "", error)) {
    std::fprintf(stderr, "flight-nav: %s\n", error.c_str());
    return 2;
  }
  FdPort port;
  const int rc = rp::flight::run_flight_loop(planner, port, error);
  if (rc != 0) std::fprintf(stderr, "flight-nav: %s\n", error.c_str());
  return rc;
}
