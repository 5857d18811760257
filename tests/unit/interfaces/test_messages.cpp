// The ground–flight messages: exact round trips and rejected corruption (portable: runs on the
// host and, under qemu-ppc, on the PowerPC 750).
#include <gtest/gtest.h>

#include "interfaces/codec/messages.hpp"

namespace rp::msg {

namespace {
template <class M>
bool roundtrip(const std::vector<std::uint8_t>& f, M& out, std::string& err) {
  FrameHeader h;
  if (!parse_header(f.data(), h, err)) return false;
  EXPECT_EQ(h.payload_length + kHeaderSize + 4, f.size());
  return decode(f.data() + kHeaderSize, f.size() - kHeaderSize, out, err);
}
}  // namespace

TEST(Messages, SensorFrameRoundTripsBitExactly) {
  SensorFrame m;
  m.cycle = 7;
  m.t_capture_s = 123.25;
  m.t_ready_s = 133.25;
  m.x_m = -1.5;
  m.heading_rad = 0.1;
  m.goal_x_m = 80;
  m.points = {{1.0f, -2.0f, 0.03125f}, {5.5f, 0.0f, -1e-30f}};
  const auto f = encode(m);
  EXPECT_EQ(std::string(f.begin(), f.begin() + 4), "RPMS");
  SensorFrame back;
  std::string err;
  ASSERT_TRUE(roundtrip(f, back, err)) << err;
  EXPECT_EQ(back.cycle, 7u);
  EXPECT_EQ(back.t_ready_s, 133.25);
  EXPECT_EQ(back.heading_rad, 0.1);
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_EQ(back.points[1].z, -1e-30f);
  EXPECT_EQ(encode(back), f);
}

TEST(Messages, BigEndianOnTheWire) {
  DriveCommand d;
  d.cycle = 0x01020304;
  const auto f = encode(d);
  EXPECT_EQ(f[kHeaderSize + 0], 1);
  EXPECT_EQ(f[kHeaderSize + 3], 4);
  EXPECT_EQ(f[4], 0);  // version 1, high byte first
  EXPECT_EQ(f[5], 1);
}

TEST(Messages, CommandAndReportRoundTrip) {
  DriveCommand d{3, 0, 2, 0.0, 0.1164, 1.0, 456.75};
  DriveCommand d2;
  std::string err;
  ASSERT_TRUE(roundtrip(encode(d), d2, err)) << err;
  EXPECT_EQ(d2.curvature, 0.1164);
  EXPECT_EQ(d2.t_issue_s, 456.75);
  CycleReport r;
  r.cycle = 3;
  r.phase_s[3] = 2.5;
  r.ace_evaluations = 275;
  CycleReport r2;
  ASSERT_TRUE(roundtrip(encode(r), r2, err)) << err;
  EXPECT_EQ(r2.phase_s[3], 2.5);
  EXPECT_EQ(r2.ace_evaluations, 275);
}

TEST(Messages, CorruptedFramesAreRejectedWithAReason) {
  SensorFrame m;
  m.points = {{1, 2, 3}};
  std::string err;
  SensorFrame out;
  auto flipped = encode(m);
  flipped[kHeaderSize + 20] ^= 0x40;
  EXPECT_FALSE(roundtrip(flipped, out, err));
  EXPECT_NE(err.find("CRC"), std::string::npos) << err;
  auto magic = encode(m);
  magic[1] = 'X';
  FrameHeader h;
  EXPECT_FALSE(parse_header(magic.data(), h, err));
  EXPECT_NE(err.find("magic"), std::string::npos);
  auto version = encode(m);
  version[5] = 9;
  EXPECT_FALSE(parse_header(version.data(), h, err));
  EXPECT_NE(err.find("version"), std::string::npos);
  auto type = encode(m);
  type[6] = 99;
  EXPECT_FALSE(parse_header(type.data(), h, err));
  auto f = encode(m);
  EXPECT_FALSE(decode(f.data() + kHeaderSize, f.size() - kHeaderSize - 9, out, err));
}

TEST(Messages, Crc32KnownValue) {
  const char* s = "123456789";  // the standard check value of CRC-32/IEEE
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);
}

}  // namespace rp::msg
