#include "interfaces/codec/messages.hpp"

#include <cstring>

namespace rp::msg {

namespace {

constexpr char kMagic[4] = {'R', 'P', 'M', 'S'};

std::vector<std::uint8_t> frame(Type type, const codec::Writer& payload) {
  codec::Writer w;
  w.raw(kMagic, 4);
  w.u16(kVersion);
  w.u8(static_cast<std::uint8_t>(type));
  w.u8(0);
  w.u32(static_cast<std::uint32_t>(payload.size()));
  w.raw(payload.bytes().data(), payload.size());
  w.u32(crc32(payload.bytes().data(), payload.size()));
  return w.bytes();
}

// Checks the CRC trailer, then hands a reader over the payload to `read`, which must consume it
// exactly.
template <class F>
bool decode_body(const std::uint8_t* body, std::size_t size, const char* what, std::string& error,
                 F&& read) {
  if (size < 4) {
    error = std::string(what) + ": frame shorter than its CRC";
    return false;
  }
  const std::size_t n = size - 4;
  codec::Reader crc(body + n, 4);
  if (crc.u32() != crc32(body, n)) {
    error = std::string(what) + ": CRC mismatch (corrupted frame)";
    return false;
  }
  codec::Reader r(body, n);
  read(r);
  if (!r.ok()) {
    error = std::string(what) + ": " + r.error() + " at payload byte " +
            std::to_string(r.error_offset());
    return false;
  }
  if (r.remaining() != 0) {
    error =
        std::string(what) + ": " + std::to_string(r.remaining()) + " unexpected bytes at the end";
    return false;
  }
  return true;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  // CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), bit by bit: frames are small enough.
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

namespace {

void put_zone(codec::Writer& w, const Zone& z) {
  w.u32(static_cast<std::uint32_t>(z.size()));
  for (const Vertex& v : z) {
    w.f64(v.x_m);
    w.f64(v.y_m);
  }
}

void put_goal(codec::Writer& w, const Goal& g) {
  w.u32(g.step);
  for (double v : {g.x_m, g.y_m, g.tolerance_m}) w.f64(v);
  w.u8(g.heuristic);
  w.u8(g.first_feasible ? 1 : 0);
  w.i32(g.min_evaluations);
  w.u32(static_cast<std::uint32_t>(g.keep_out.size()));
  for (const Zone& z : g.keep_out) put_zone(w, z);
  put_zone(w, g.keep_in);
}

// An empty keep-in zone means none; every other zone needs at least a triangle.
void get_zone(codec::Reader& r, Zone& z, bool may_be_empty) {
  const std::uint32_t n = r.u32();
  if (n > kMaxZoneVertices) return r.fail("zone with more than 16 vertices");
  if (n < 3 && !(n == 0 && may_be_empty)) return r.fail("zone with fewer than 3 vertices");
  z.resize(n);
  for (Vertex& v : z) v = {r.f64(), r.f64()};
}

void get_goal(codec::Reader& r, Goal& g) {
  g.step = r.u32();
  for (double* v : {&g.x_m, &g.y_m, &g.tolerance_m}) *v = r.f64();
  g.heuristic = r.u8();
  const std::uint8_t first = r.u8();
  g.first_feasible = first == 1;
  g.min_evaluations = r.i32();
  if (g.heuristic > 2 || first > 1 || g.min_evaluations < 0)
    return r.fail("goal settings out of range");
  const std::uint32_t zones = r.u32();
  if (zones > kMaxZones) return r.fail("more than 8 keep-out zones");
  g.keep_out.resize(zones);
  for (Zone& z : g.keep_out) get_zone(r, z, false);
  get_zone(r, g.keep_in, true);
}

}  // namespace

std::vector<std::uint8_t> encode(const SensorFrame& m) {
  codec::Writer w;
  w.u32(m.cycle);
  for (double v : {m.t_capture_s, m.t_ready_s, m.x_m, m.y_m, m.heading_rad, m.current_curvature})
    w.f64(v);
  put_goal(w, m.goal);
  w.u32(static_cast<std::uint32_t>(m.points.size()));
  for (const Point& p : m.points) {
    w.f32(p.x);
    w.f32(p.y);
    w.f32(p.z);
  }
  return frame(Type::kSensorFrame, w);
}

std::vector<std::uint8_t> encode(const DriveCommand& m) {
  codec::Writer w;
  w.u32(m.cycle);
  w.u8(m.outcome);
  w.u8(m.kind);
  for (double v : {m.turn_rad, m.curvature, m.length_m, m.t_issue_s}) w.f64(v);
  return frame(Type::kDriveCommand, w);
}

std::vector<std::uint8_t> encode(const CycleReport& m) {
  codec::Writer w;
  w.u32(m.cycle);
  w.f64(m.t_start_s);
  w.f64(m.t_issue_s);
  for (double v : m.phase_s) w.f64(v);
  for (std::uint32_t v : m.phase_cycles) w.u32(v);
  for (std::uint32_t v : m.phase_instructions) w.u32(v);
  for (std::int32_t v : {m.ace_evaluations, m.paths_ranked, m.paths_evaluated, m.paths_feasible})
    w.i32(v);
  const CostmapSnapshot& c = m.costmap;
  for (double v : {c.x0_m, c.y0_m, c.cell_m}) w.f64(v);
  w.u16(c.size);
  w.raw(c.cells.data(), c.cells.size());
  return frame(Type::kCycleReport, w);
}

std::vector<std::uint8_t> encode_shutdown() {
  return frame(Type::kShutdown, codec::Writer{});
}

bool parse_header(const std::uint8_t* h, FrameHeader& out, std::string& error) {
  if (std::memcmp(h, kMagic, 4) != 0) {
    error = "frame: bad magic (not a roverpil message)";
    return false;
  }
  codec::Reader r(h + 4, kHeaderSize - 4);
  const std::uint16_t version = r.u16();
  const std::uint8_t type = r.u8();
  r.u8();
  out.payload_length = r.u32();
  if (version != kVersion) {
    error = "frame: version " + std::to_string(version) + ", expected " + std::to_string(kVersion);
    return false;
  }
  if (type < 1 || type > 4) {
    error = "frame: unknown message type " + std::to_string(type);
    return false;
  }
  if (out.payload_length > kMaxPayload) {
    error = "frame: payload length " + std::to_string(out.payload_length) + " exceeds the limit";
    return false;
  }
  out.type = static_cast<Type>(type);
  return true;
}

bool decode(const std::uint8_t* body, std::size_t size, SensorFrame& m, std::string& error) {
  return decode_body(body, size, "SensorFrame", error, [&](codec::Reader& r) {
    m.cycle = r.u32();
    for (double* v :
         {&m.t_capture_s, &m.t_ready_s, &m.x_m, &m.y_m, &m.heading_rad, &m.current_curvature})
      *v = r.f64();
    get_goal(r, m.goal);
    const std::uint32_t n = r.u32();
    if (n > r.remaining() / 12) return r.fail("point count exceeds the frame");
    m.points.resize(n);
    for (Point& p : m.points) p = {r.f32(), r.f32(), r.f32()};
  });
}

bool decode(const std::uint8_t* body, std::size_t size, DriveCommand& m, std::string& error) {
  return decode_body(body, size, "DriveCommand", error, [&](codec::Reader& r) {
    m.cycle = r.u32();
    m.outcome = r.u8();
    m.kind = r.u8();
    for (double* v : {&m.turn_rad, &m.curvature, &m.length_m, &m.t_issue_s}) *v = r.f64();
    if (m.outcome > 2 || m.kind > 2) r.fail("outcome or maneuver kind out of range");
  });
}

bool decode(const std::uint8_t* body, std::size_t size, CycleReport& m, std::string& error) {
  return decode_body(body, size, "CycleReport", error, [&](codec::Reader& r) {
    m.cycle = r.u32();
    m.t_start_s = r.f64();
    m.t_issue_s = r.f64();
    for (double& v : m.phase_s) v = r.f64();
    for (std::uint32_t& v : m.phase_cycles) v = r.u32();
    for (std::uint32_t& v : m.phase_instructions) v = r.u32();
    for (std::int32_t* v :
         {&m.ace_evaluations, &m.paths_ranked, &m.paths_evaluated, &m.paths_feasible})
      *v = r.i32();
    CostmapSnapshot& c = m.costmap;
    for (double* v : {&c.x0_m, &c.y0_m, &c.cell_m}) *v = r.f64();
    c.size = r.u16();
    if (c.size > kMaxCostmapSize) return r.fail("costmap larger than 1024 x 1024 cells");
    const std::size_t n = std::size_t{c.size} * c.size;
    if (n > r.remaining()) return r.fail("costmap cells exceed the frame");
    c.cells.resize(n);
    for (std::uint8_t& cell : c.cells) cell = r.u8();
  });
}

}  // namespace rp::msg
