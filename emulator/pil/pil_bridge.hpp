#pragma once
// The flight I/O device of a processor-in-the-loop run: the emulated flight's fd 3 (frames in)
// and fd 4 (commands and reports out) carried over DDS, and the emulated clock tied to the
// ground's time (ARCHITECTURE.md, "Processes and the link").
//  - A read on fd 3 with nothing buffered takes the next SensorFrame from DDS (waiting in host
//    time), encodes it in the framed codec and holds the guest's clock at max(clock, t_ready):
//    the flight cannot see a disparity before it exists. A Shutdown becomes a Shutdown frame; a
//    ground gone silent past the watchdog becomes end of file, so the flight exits.
//  - Bytes written to fd 4 are parsed frame by frame; each DriveCommand and CycleReport is
//    published as is (the flight stamped t_issue from the emulated clock).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emulator/os/linux.hpp"
#include "interfaces/dds/link.hpp"

namespace rp::emu {

class PilBridge {
 public:
  // `partition`: the run's DDS partition (the ground names it), so that only its ground is heard.
  PilBridge(std::uint32_t domain, const std::string& partition, double watchdog_s);
  GuestDevice* frames() { return &frames_; }
  GuestDevice* commands() { return &commands_; }
  const std::string& error() const { return error_; }

 private:
  class FrameIn final : public GuestDevice {
   public:
    explicit FrameIn(PilBridge& b) : b_(b) {}
    int64_t read(uint8_t* dst, uint32_t n, uint64_t now_ns, uint64_t* wake_at_ns) override;
    int64_t write(const uint8_t*, uint32_t, uint64_t) override { return -9; /* EBADF */ }

   private:
    PilBridge& b_;
    std::vector<std::uint8_t> pending_;
    std::size_t at_ = 0;
  };
  class CommandOut final : public GuestDevice {
   public:
    explicit CommandOut(PilBridge& b) : b_(b) {}
    int64_t read(uint8_t*, uint32_t, uint64_t, uint64_t*) override { return -9; }
    int64_t write(const uint8_t* src, uint32_t n, uint64_t now_ns) override;

   private:
    PilBridge& b_;
    std::vector<std::uint8_t> buffer_;
  };

  link::Participant participant_;
  link::Reader frame_reader_, shutdown_reader_;
  link::Writer command_writer_, report_writer_;
  double watchdog_s_;
  FrameIn frames_;
  CommandOut commands_;
  std::string error_;
};

}  // namespace rp::emu
