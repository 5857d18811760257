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
  m.goal.x_m = 80;
  m.goal.step = 3;
  m.goal.heuristic = 1;
  m.goal.first_feasible = true;
  m.goal.min_evaluations = 40;
  m.goal.keep_out = {{{1, 2}, {3, 2}, {3, 4.5}}, {{-1, -1}, {-2, -1}, {-2, -3}, {-1, -3}}};
  m.goal.keep_in = {{-50, -50}, {50, -50}, {0, 60}};
  m.points = {{1.0f, -2.0f, 0.03125f}, {5.5f, 0.0f, -1e-30f}};
  const auto f = encode(m);
  EXPECT_EQ(std::string(f.begin(), f.begin() + 4), "RPMS");
  SensorFrame back;
  std::string err;
  ASSERT_TRUE(roundtrip(f, back, err)) << err;
  EXPECT_EQ(back.cycle, 7u);
  EXPECT_EQ(back.t_ready_s, 133.25);
  EXPECT_EQ(back.heading_rad, 0.1);
  EXPECT_EQ(back.goal.step, 3u);
  EXPECT_EQ(back.goal.x_m, 80);
  EXPECT_EQ(back.goal.heuristic, 1);
  EXPECT_TRUE(back.goal.first_feasible);
  EXPECT_EQ(back.goal.min_evaluations, 40);
  ASSERT_EQ(back.goal.keep_out.size(), 2u);
  EXPECT_EQ(back.goal.keep_out[1][2].y_m, -3);
  ASSERT_EQ(back.goal.keep_in.size(), 3u);
  EXPECT_EQ(back.goal.keep_in[2].y_m, 60);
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
  EXPECT_EQ(f[4], 0);  // version 3, high byte first
  EXPECT_EQ(f[5], 3);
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
  r.phase_cycles[0] = 0xfedcba98u;  // all 32 bits survive
  r.phase_instructions[3] = 123456789u;
  r.ace_evaluations = 275;
  r.costmap.x0_m = -32;
  r.costmap.cell_m = 1;
  r.costmap.size = 3;
  r.costmap.cells = {0, 1, 2, 3, 253, 254, 255, 7, 8};
  CycleReport r2;
  ASSERT_TRUE(roundtrip(encode(r), r2, err)) << err;
  EXPECT_EQ(r2.phase_s[3], 2.5);
  EXPECT_EQ(r2.phase_cycles[0], 0xfedcba98u);
  EXPECT_EQ(r2.phase_instructions[3], 123456789u);
  EXPECT_EQ(r2.phase_cycles[3], 0u);
  EXPECT_EQ(r2.ace_evaluations, 275);
  EXPECT_EQ(r2.costmap.x0_m, -32);
  EXPECT_EQ(r2.costmap.size, 3);
  EXPECT_EQ(r2.costmap.cells, r.costmap.cells);
  r.costmap.size = 4;  // 16 cells announced, 9 sent
  EXPECT_FALSE(roundtrip(encode(r), r2, err));
  EXPECT_NE(err.find("costmap cells exceed the frame"), std::string::npos) << err;
}

// Re-frames a SensorFrame whose payload was edited, with a valid CRC, so the layout checks run.
std::vector<std::uint8_t> reframed(std::vector<std::uint8_t> f) {
  const std::size_t n = f.size() - kHeaderSize - 4;
  const std::uint32_t c = crc32(f.data() + kHeaderSize, n);
  for (int i = 0; i < 4; ++i) f[kHeaderSize + n + i] = static_cast<std::uint8_t>(c >> (24 - 8 * i));
  return f;
}

TEST(Messages, ZonesOutsideTheProtocolLimitsAreRejected) {
  std::string err;
  SensorFrame out;
  SensorFrame m;
  m.goal.keep_out.assign(9, {{0, 0}, {1, 0}, {0, 1}});
  EXPECT_FALSE(roundtrip(encode(m), out, err));
  EXPECT_NE(err.find("more than 8 keep-out zones"), std::string::npos) << err;
  m.goal.keep_out = {{{0, 0}, {1, 0}}};
  EXPECT_FALSE(roundtrip(encode(m), out, err));
  EXPECT_NE(err.find("fewer than 3 vertices"), std::string::npos) << err;
  m.goal.keep_out.clear();
  m.goal.keep_in.assign(17, {0, 0});
  EXPECT_FALSE(roundtrip(encode(m), out, err));
  EXPECT_NE(err.find("more than 16 vertices"), std::string::npos) << err;
  m.goal.keep_in.clear();
  auto f = encode(m);
  // cycle u32 + 6 f64 + step u32 + 3 f64: the heuristic byte.
  f[kHeaderSize + 4 + 48 + 4 + 24] = 2;  // learned: the highest heuristic code
  EXPECT_TRUE(roundtrip(reframed(f), out, err)) << err;
  EXPECT_EQ(out.goal.heuristic, 2);
  f[kHeaderSize + 4 + 48 + 4 + 24] = 3;
  EXPECT_FALSE(roundtrip(reframed(f), out, err));
  EXPECT_NE(err.find("goal settings out of range"), std::string::npos) << err;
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
