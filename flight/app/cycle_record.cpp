#include "flight/app/cycle_record.hpp"

#include <cstdio>
#include <cstring>

#include "interfaces/codec/codec.hpp"

namespace rp::flight {

namespace {

enum FieldType : std::uint8_t { kF64 = 0, kI32 = 1, kBool = 2, kF64List = 3 };

void put_name(codec::Writer& w, const char* name) {
  const auto n = static_cast<std::uint8_t>(std::strlen(name));
  w.u8(n);
  w.raw(name, n);
}

// Each field travels as (name, type, value), in the order the struct's visit() lists them.
class ParamWriter {
 public:
  explicit ParamWriter(codec::Writer& w) : w_(w) {}
  void operator()(const char* name, double& v, const char*, double, double) {
    put_name(w_, name);
    w_.u8(kF64);
    w_.f64(v);
  }
  void operator()(const char* name, int& v, const char*, double, double) {
    put_name(w_, name);
    w_.u8(kI32);
    w_.i32(v);
  }
  void operator()(const char* name, bool& v) {
    put_name(w_, name);
    w_.u8(kBool);
    w_.u8(v ? 1 : 0);
  }
  void list(const char* name, double* values, int& n, int, const char*, double, double) {
    put_name(w_, name);
    w_.u8(kF64List);
    w_.i32(n);
    for (int i = 0; i < n; ++i) w_.f64(values[i]);
  }

 private:
  codec::Writer& w_;
};

// Strict: every field must appear, in order, with its name and type.
class ParamReader {
 public:
  ParamReader(codec::Reader& r, const char* subsystem, std::string& error)
      : r_(r), subsystem_(subsystem), error_(error) {}
  void operator()(const char* name, double& v, const char*, double, double) {
    if (expect(name, kF64)) v = r_.f64();
  }
  void operator()(const char* name, int& v, const char*, double, double) {
    if (expect(name, kI32)) v = r_.i32();
  }
  void operator()(const char* name, bool& v) {
    if (expect(name, kBool)) v = r_.u8() != 0;
  }
  void list(const char* name, double* values, int& n, int max_n, const char*, double, double) {
    if (!expect(name, kF64List)) return;
    const int count = r_.i32();
    if (count < 0 || count > max_n) return fail(name, "list length out of range");
    n = count;
    for (int i = 0; i < n; ++i) values[i] = r_.f64();
  }

 private:
  bool expect(const char* name, std::uint8_t type) {
    if (!error_.empty()) return false;
    char got[256] = {0};
    const std::uint8_t len = r_.u8();
    for (int i = 0; i < len; ++i) got[i] = static_cast<char>(r_.u8());
    if (!r_.ok()) return false;
    if (std::strcmp(got, name) != 0) {
      fail(name, (std::string("found field '") + got + "'").c_str());
      return false;
    }
    if (r_.u8() != type) {
      fail(name, "wrong field type");
      return false;
    }
    return true;
  }
  void fail(const char* name, const char* what) {
    if (error_.empty())
      error_ = std::string("parameter ") + subsystem_ + "." + name + ": " + what + " at byte " +
               std::to_string(r_.offset());
  }
  codec::Reader& r_;
  const char* subsystem_;
  std::string& error_;
};

void put_pose(codec::Writer& w, const Pose2& p) {
  w.f64(p.x);
  w.f64(p.y);
  w.f64(p.heading);
}

void put_polygon(codec::Writer& w, const Polygon& poly) {
  w.u32(static_cast<std::uint32_t>(poly.n));
  for (int i = 0; i < poly.n; ++i) {
    w.f64(poly.x[i]);
    w.f64(poly.y[i]);
  }
}

bool get_polygon(codec::Reader& r, Polygon& poly, const char* what, std::string& error) {
  const std::uint32_t n = r.u32();
  if (n > static_cast<std::uint32_t>(kMaxPolygonVertices)) {
    error = std::string(what) + " polygon with too many vertices (" + std::to_string(n) + ")";
    return false;
  }
  poly.n = static_cast<int>(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    poly.x[i] = r.f64();
    poly.y[i] = r.f64();
  }
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_record(const CycleRecord& rec) {
  codec::Writer w;
  w.raw(kRecordMagic, 4);
  w.u16(kRecordVersion);
  PlannerParams params = rec.params;
  params.each([&](const char* name, auto& sub) {
    put_name(w, name);
    ParamWriter pw(w);
    sub.visit(pw);
  });
  put_name(w, "input");
  put_pose(w, rec.pose);
  w.f64(rec.goal.x);
  w.f64(rec.goal.y);
  w.f64(rec.goal.tolerance_m);
  w.f64(rec.current_curvature);
  w.u32(static_cast<std::uint32_t>(rec.keep_out.n));
  for (int z = 0; z < rec.keep_out.n; ++z) put_polygon(w, rec.keep_out.zone[z]);
  put_polygon(w, rec.keep_out.keep_in);
  w.u32(static_cast<std::uint32_t>(rec.points.size()));
  for (const Point3f& p : rec.points) {
    w.f32(p.x);
    w.f32(p.y);
    w.f32(p.z);
  }
  return w.bytes();
}

bool decode_record(const std::uint8_t* data, std::size_t size, CycleRecord& rec,
                   std::string& error) {
  codec::Reader r(data, size);
  char magic[4];
  for (char& c : magic) c = static_cast<char>(r.u8());
  if (!r.ok() || std::memcmp(magic, kRecordMagic, 4) != 0) {
    error = "not a roverpil cycle record (bad magic)";
    return false;
  }
  const std::uint16_t version = r.u16();
  if (version != kRecordVersion && version != 2) {
    error = "unsupported record version " + std::to_string(version) + " (this build reads " +
            std::to_string(kRecordVersion) + ")";
    return false;
  }
  rec.params.each([&](const char* name, auto& sub) {
    if (!error.empty()) return;
    if (version == 2 && std::string(name) == "learned") return;  // added in version 3
    const std::uint8_t len = r.u8();
    std::string got;
    for (int i = 0; i < len; ++i) got.push_back(static_cast<char>(r.u8()));
    if (got != name) {
      error = "expected parameter section '" + std::string(name) + "', found '" + got +
              "' at byte " + std::to_string(r.offset());
      return;
    }
    ParamReader pr(r, name, error);
    sub.visit(pr);
  });
  if (!error.empty()) return false;
  std::string section;
  const std::uint8_t len = r.u8();
  for (int i = 0; i < len; ++i) section.push_back(static_cast<char>(r.u8()));
  if (section != "input") {
    error = "expected section 'input' at byte " + std::to_string(r.offset());
    return false;
  }
  rec.pose = {r.f64(), r.f64(), r.f64()};
  rec.goal.x = r.f64();
  rec.goal.y = r.f64();
  rec.goal.tolerance_m = r.f64();
  rec.current_curvature = r.f64();
  const std::uint32_t zones = r.u32();
  if (zones > static_cast<std::uint32_t>(kMaxKeepOut)) {
    error = "too many keep-out zones (" + std::to_string(zones) + ")";
    return false;
  }
  rec.keep_out.n = static_cast<int>(zones);
  for (std::uint32_t z = 0; z < zones; ++z)
    if (!get_polygon(r, rec.keep_out.zone[z], "keep-out", error)) return false;
  if (!get_polygon(r, rec.keep_out.keep_in, "keep-in", error)) return false;
  const std::uint32_t count = r.u32();
  if (!r.ok() || count > r.remaining() / 12) {
    error = "point count " + std::to_string(count) + " exceeds the data left in the record";
    return false;
  }
  rec.points.resize(count);
  for (Point3f& p : rec.points) p = {r.f32(), r.f32(), r.f32()};
  if (!r.ok()) {
    error = std::string(r.error()) + " at byte " + std::to_string(r.error_offset());
    return false;
  }
  if (r.remaining() != 0) {
    error = std::to_string(r.remaining()) + " unexpected bytes after the point cloud";
    return false;
  }
  ParamError perr;
  if (!validate(rec.params, perr)) {
    error = perr.message;
    return false;
  }
  return true;
}

CycleInput make_input(const CycleRecord& rec) {
  CycleInput in;
  in.pose = in.plan_from = rec.pose;
  in.points = rec.points.data();
  in.point_count = static_cast<int>(rec.points.size());
  in.goal = rec.goal;
  in.keep_out = rec.keep_out;
  in.current_curvature = rec.current_curvature;
  return in;
}

}  // namespace rp::flight
