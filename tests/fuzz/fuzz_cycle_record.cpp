// The cycle-record decoder with its parameter decoder and validation (flight/app/cycle_record):
// what decodes must validate, re-encode and decode again.
#include <cstdint>
#include <string>

#include "flight/app/cycle_record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rp::flight::CycleRecord record;
  std::string error;
  if (!rp::flight::decode_record(data, size, record, error)) {
    if (error.empty()) __builtin_trap();
    return 0;
  }
  rp::flight::ParamError perr;
  if (!rp::flight::validate(record.params, perr)) __builtin_trap();  // decode promised validation
  const auto bytes = rp::flight::encode_record(record);
  rp::flight::CycleRecord back;
  if (!rp::flight::decode_record(bytes.data(), bytes.size(), back, error)) __builtin_trap();
  return 0;
}
