#pragma once
// Byte-order-explicit codec shared by every message and recording.
// All multi-byte values are big-endian (network order, the PowerPC's own); doubles travel as their
// IEEE-754 bit patterns, so a value written on one target reads back bit-identical on the other.
// No exceptions: the Reader latches the first error and every later read returns zeros.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace rp::codec {

class Writer {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, 4);
    u32(b);
  }
  void f64(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, 8);
    u64(b);
  }
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), c, c + n);
  }
  // Overwrites a u32 written earlier (e.g. a length known only at the end).
  void patch_u32(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
  }
  std::size_t size() const { return bytes_.size(); }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void put(std::uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : p_(data), size_(size) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32() {
    std::uint32_t b = u32();
    float v;
    std::memcpy(&v, &b, 4);
    return v;
  }
  double f64() {
    std::uint64_t b = u64();
    double v;
    std::memcpy(&v, &b, 8);
    return v;
  }
  bool ok() const { return error_ == nullptr; }
  const char* error() const { return error_; }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  // Records a decoding error (first one wins) at the current offset.
  void fail(const char* what) {
    if (!error_) {
      error_ = what;
      error_offset_ = pos_;
    }
  }
  std::size_t error_offset() const { return error_offset_; }

 private:
  std::uint64_t get(int n) {
    if (error_ || size_ - pos_ < static_cast<std::size_t>(n)) {
      fail("truncated input");
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | p_[pos_ + i];
    pos_ += n;
    return v;
  }
  const std::uint8_t* p_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const char* error_ = nullptr;
  std::size_t error_offset_ = 0;
};

}  // namespace rp::codec
