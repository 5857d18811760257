// The message codec's decoders (interfaces/codec): a frame header, then the payload of every
// message type. Property: whatever decodes re-encodes to a frame that decodes again.
#include <cstdint>
#include <string>

#include "interfaces/codec/messages.hpp"

namespace {

template <class M>
void round_trip(const std::uint8_t* body, std::size_t size) {
  M m;
  std::string error;
  if (!rp::msg::decode(body, size, m, error)) {
    if (error.empty()) __builtin_trap();  // a refusal must say why
    return;
  }
  const auto again = rp::msg::encode(m);
  M back;
  if (!rp::msg::decode(again.data() + rp::msg::kHeaderSize, again.size() - rp::msg::kHeaderSize,
                       back, error))
    __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < rp::msg::kHeaderSize) return 0;
  rp::msg::FrameHeader h;
  std::string error;
  const std::uint8_t* body = data + rp::msg::kHeaderSize;
  const std::size_t n = size - rp::msg::kHeaderSize;
  // The header's type picks the decoder, as the flight and the PIL bridge do; every decoder also
  // sees every body, so a header check cannot hide a decoder's bug.
  if (rp::msg::parse_header(data, h, error) && h.payload_length + 4 != n) return 0;
  round_trip<rp::msg::SensorFrame>(body, n);
  round_trip<rp::msg::DriveCommand>(body, n);
  round_trip<rp::msg::CycleReport>(body, n);
  return 0;
}
