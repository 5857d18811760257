#include "emulator/pil/pil_bridge.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace rp::emu {

PilBridge::PilBridge(std::uint32_t domain, const std::string& partition, double watchdog_s)
    : participant_(domain, partition),
      frame_reader_(participant_, link::Topic::kSensorFrame),
      shutdown_reader_(participant_, link::Topic::kShutdown),
      command_writer_(participant_, link::Topic::kDriveCommand),
      report_writer_(participant_, link::Topic::kCycleReport),
      watchdog_s_(watchdog_s),
      frames_(*this),
      commands_(*this) {}

int64_t PilBridge::FrameIn::read(uint8_t* dst, uint32_t n, uint64_t, uint64_t* wake_at_ns) {
  *wake_at_ns = 0;
  if (at_ == pending_.size()) {
    pending_.clear();
    at_ = 0;
    msg::SensorFrame frame;
    double waited = 0;
    for (;;) {
      if (b_.frame_reader_.take(frame, 0.2)) {
        pending_ = msg::encode(frame);
        // Emulated time is ground time: the frame's disparity is ready at t_ready.
        *wake_at_ns = static_cast<uint64_t>(std::llround(frame.t_ready_s * 1e9));
        break;
      }
      if (b_.shutdown_reader_.take_shutdown(0.0)) {
        pending_ = msg::encode_shutdown();
        break;
      }
      waited += 0.2;
      if (waited >= b_.watchdog_s_) {
        b_.error_ = "no frame from the ground within the watchdog";
        return 0;  // end of file: the flight exits
      }
    }
  }
  const std::size_t k = std::min<std::size_t>(n, pending_.size() - at_);
  std::memcpy(dst, pending_.data() + at_, k);
  at_ += k;
  return static_cast<int64_t>(k);
}

int64_t PilBridge::CommandOut::write(const uint8_t* src, uint32_t n, uint64_t) {
  buffer_.insert(buffer_.end(), src, src + n);
  for (;;) {
    if (buffer_.size() < msg::kHeaderSize) break;
    msg::FrameHeader h;
    std::string err;
    if (!msg::parse_header(buffer_.data(), h, err)) {
      b_.error_ = "flight output: " + err;
      return -EIO;
    }
    const std::size_t total = msg::kHeaderSize + h.payload_length + 4;
    if (buffer_.size() < total) break;
    const std::uint8_t* body = buffer_.data() + msg::kHeaderSize;
    bool ok = false;
    if (h.type == msg::Type::kDriveCommand) {
      msg::DriveCommand c;
      ok = msg::decode(body, total - msg::kHeaderSize, c, err);
      if (ok) b_.command_writer_.write(c);
    } else if (h.type == msg::Type::kCycleReport) {
      msg::CycleReport r;
      ok = msg::decode(body, total - msg::kHeaderSize, r, err);
      if (ok) b_.report_writer_.write(r);
    } else {
      err = "flight output: unexpected message type " + std::to_string(int(h.type));
    }
    if (!ok) {
      b_.error_ = err;
      return -EIO;
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
  }
  return n;
}

}  // namespace rp::emu
