#include "flight/learned/learned.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "flight/ace/ace.hpp"
#include "flight/math/fmath.hpp"
#include "flight/planner/planner.hpp"
#include "interfaces/codec/codec.hpp"
#include "interfaces/codec/messages.hpp"

namespace rp::flight {

namespace {

// Serialises visited fields (name, then the value's bits) for the hash.
struct HashWriter {
  codec::Writer& w;
  void name(const char* n) {
    const std::size_t len = std::strlen(n);
    w.u8(static_cast<std::uint8_t>(len));
    w.raw(n, len);
  }
  void operator()(const char* n, double& v, const char*, double, double) {
    name(n);
    w.f64(v);
  }
  void operator()(const char* n, int& v, const char*, double, double) {
    name(n);
    w.i32(v);
  }
  void operator()(const char* n, bool& v) {
    name(n);
    w.u8(v ? 1 : 0);
  }
  void list(const char* n, double* values, int& count, int, const char*, double, double) {
    name(n);
    w.i32(count);
    for (int i = 0; i < count; ++i) w.f64(values[i]);
  }
};

// 1 / (1 + e^-x) from IEEE +, -, * and / only, so both targets give the same bits (libm's expf
// differs between glibc's x86_64 FMA variant and the PowerPC's). Relative error < 1e-15. The
// Taylor terms multiply by the reciprocals of 1..13 and 2^k is put in by its bits: a division
// costs the 750 about 31 cycles, and 51 200 sigmoids a cycle took 0.14 s that way. For every
// float in [-41, 41] the result is bit for bit the one of dividing by i and doubling k times
// (checked exhaustively, 2.2e9 inputs).
constexpr double kReciprocal[14] = {0.0,      1.0,      1.0 / 2,  1.0 / 3, 1.0 / 4,
                                    1.0 / 5,  1.0 / 6,  1.0 / 7,  1.0 / 8, 1.0 / 9,
                                    1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13};

float sigmoid(float logit) {
  double x = -double(logit);
  if (x > 40.0) return 0.f;
  if (x < -40.0) return 1.f;
  const double t = x * 1.4426950408889634 + 0.5;
  const int k = floor_to_int(t);                                              // |t| < 59
  const double r = (x - k * 0.693145751953125) - k * 1.4286068203094172e-06;  // ln 2, split
  double p = 1.0, term = 1.0;
  for (int i = 1; i <= 13; ++i) {
    term = term * r * kReciprocal[i];
    p += term;
  }
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + k) << 52;  // 2^k, exact
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return static_cast<float>(1.0 / (1.0 + p * scale));
}

}  // namespace

std::uint32_t ace_params_hash(const PlannerParams& params) {
  PlannerParams p = params;
  codec::Writer w;
  HashWriter h{w};
  h.name("map");
  h("cell_m", p.map.cell_m, "", 0, 0);
  h("size_cells", p.map.size_cells, "", 0, 0);
  h.name("terrain");
  h("cell_m", p.terrain.cell_m, "", 0, 0);
  h("fit_radius_m", p.terrain.fit_radius_m, "", 0, 0);
  h("min_known_fraction", p.terrain.min_known_fraction, "", 0, 0);
  h.name("ace");
  p.ace.visit(h);
  h.name("rover");
  p.rover.visit(h);
  return msg::crc32(w.bytes().data(), w.bytes().size());
}

bool parse_model(const std::uint8_t* data, std::size_t size, const PlannerParams& params,
                 LearnedModel& out, std::string& error) {
  const double cell_m = params.map.cell_m;
  const int map_cells = params.map.size_cells;
  if (size < 10 || std::memcmp(data, kModelMagic, 4) != 0) {
    error = "not a roverpil model file (bad magic)";
    return false;
  }
  codec::Reader crc_reader(data + size - 4, 4);
  const std::uint32_t stored_crc = crc_reader.u32();
  if (msg::crc32(data, size - 4) != stored_crc) {
    error = "model file CRC mismatch (damaged or truncated)";
    return false;
  }
  codec::Reader r(data + 4, size - 8);
  const std::uint16_t version = r.u16();
  if (version != kModelVersion) {
    error = "model file version " + std::to_string(version) + " (this flight reads " +
            std::to_string(kModelVersion) + ")";
    return false;
  }
  std::string arch;
  for (int i = 0, n = r.u8(); i < n; ++i) arch.push_back(static_cast<char>(r.u8()));
  if (arch != kModelArchitecture) {
    error = "model architecture '" + arch + "' (this flight runs '" + kModelArchitecture + "')";
    return false;
  }
  LearnedModel m;
  m.shape.grid = r.u16();
  for (int& w : m.shape.widths) w = r.u16();
  m.shape.height_scale_m = r.f32();
  m.cell_m = r.f64();
  m.map_cells = r.u16();
  m.ace_hash = r.u32();
  m.ace_revision = r.u16();
  const std::uint32_t count = r.u32();
  if (!r.ok()) {
    error = "model file header truncated";
    return false;
  }
  char what[200];
  // A larger map is allowed: the network runs on its central window of the trained size, so it
  // always sees the input it was trained on (a map of the deep tree's 9 m horizon is 24 m). The
  // margin is a multiple of 4 cells, so that the window's 2 x 2 label cells are the whole map's.
  if (m.cell_m != cell_m || m.shape.grid * 2 != m.map_cells || map_cells < m.map_cells ||
      (map_cells - m.map_cells) % 4 != 0) {
    std::snprintf(what, sizeof what,
                  "model trained on a %d-cell heightmap of %g m cells (grid %d); this flight maps "
                  "%d cells of %g m (the same cells, and as many or a multiple of 4 more)",
                  m.map_cells, m.cell_m, m.shape.grid, map_cells, cell_m);
    error = what;
    return false;
  }
  PlannerParams labelled = params;  // the labels' map: the model's size, whose window it sees
  labelled.map.size_cells = m.map_cells;
  const std::uint32_t expected_ace_hash = ace_params_hash(labelled);
  if (m.ace_hash != expected_ace_hash) {
    std::snprintf(what, sizeof what,
                  "model trained for ACE parameters %08x; this flight's ACE is %08x (retrain: "
                  "roverpil dataset, roverpil train)",
                  m.ace_hash, expected_ace_hash);
    error = what;
    return false;
  }
  if (m.ace_revision != kAceRevision) {
    std::snprintf(what, sizeof what,
                  "model trained on verdicts of ACE revision %u; this flight's ACE is revision %u "
                  "(retrain: roverpil dataset, roverpil train)",
                  unsigned{m.ace_revision}, unsigned{kAceRevision});
    error = what;
    return false;
  }
  // Every level's side and every width a multiple of 4: the tiled convolution steps 4 pixels and
  // 4 output channels at a time.
  bool shape_ok = m.shape.grid % 16 == 0 && m.shape.height_scale_m > 0;
  for (int w : m.shape.widths) shape_ok = shape_ok && w >= 4 && w <= 256 && w % 4 == 0;
  ConvSpec specs[kUnetConvs];
  unet_conv_specs(m.shape, specs);
  if (!shape_ok || count != 2 * kUnetConvs) {
    error = "model shape or tensor count does not describe a " + std::string(kModelArchitecture);
    return false;
  }
  std::size_t total = 0;
  for (const ConvSpec& s : specs) total += std::size_t(s.cout) * s.cin * s.k * s.k + s.cout;
  m.storage.resize(total);
  std::size_t at = 0;
  for (int i = 0; i < kUnetConvs; ++i) {
    for (int part = 0; part < 2; ++part) {  // weight, then bias
      const std::string want = std::string(specs[i].name) + (part == 0 ? ".weight" : ".bias");
      std::string name;
      for (int c = 0, n = r.u8(); c < n; ++c) name.push_back(static_cast<char>(r.u8()));
      const std::uint32_t n = r.u32();
      const std::size_t expect =
          part == 0 ? std::size_t(specs[i].cout) * specs[i].cin * specs[i].k * specs[i].k
                    : std::size_t(specs[i].cout);
      if (!r.ok() || name != want || n != expect) {
        error = "model tensor " + std::to_string(2 * i + part) + ": expected '" + want + "' of " +
                std::to_string(expect) + " floats, found '" + name + "' of " + std::to_string(n);
        return false;
      }
      (part == 0 ? m.tensors[i].weight : m.tensors[i].bias) = m.storage.data() + at;
      for (std::size_t k = 0; k < n; ++k) m.storage[at++] = r.f32();
    }
    m.tensors[i].cin = specs[i].cin;
    m.tensors[i].cout = specs[i].cout;
    m.tensors[i].k = specs[i].k;
  }
  if (!r.ok() || r.remaining() != 0) {
    error = r.ok() ? std::to_string(r.remaining()) + " unexpected bytes after the tensors"
                   : "model tensors truncated";
    return false;
  }
  out = std::move(m);
  return true;
}

LearnedLayer::LearnedLayer(const LearnedParams& params, const MapParams& map)
    : params_(params), cell_(map.cell_m), map_cells_(map.size_cells), grid_(map.size_cells / 2) {}

void LearnedLayer::load(LearnedModel&& model) {
  model_ = std::move(model);  // the tensors point into storage, which moves with its heap block
  grid_ = model_.shape.grid;
  window_first_ = (map_cells_ - model_.map_cells) / 2;  // parse_model checked it is whole
  unet_.init(model_.shape, model_.tensors);
  const std::size_t plane = static_cast<std::size_t>(grid_) * grid_;
  input_.assign(plane * kLearnedInputChannels, 0.f);
  logits_.assign(plane * kLearnedHeadings, 0.f);
  prob_.assign(plane * kLearnedHeadings, 0.f);
  known_.assign(plane, 0);
}

MapPlane fit_map_plane(const Heightmap& map) {
  return fit_map_plane(map, 0, map.size());
}

MapPlane fit_map_plane(const Heightmap& map, int first, int n) {
  const double c = 0.5 * (n - 1), cell = map.cell_m();
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atz = Eigen::Vector3d::Zero();
  double sum = 0.0;
  int known = 0;
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      if (map.known(first + ix, first + iy)) {
        const double z = map.height(first + ix, first + iy);
        const Eigen::Vector3d row(1.0, (ix - c) * cell, (iy - c) * cell);
        ata += row * row.transpose();
        atz += row * z;
        sum += z;
        ++known;
      }
  MapPlane p;
  if (known == 0) return p;
  p.z_m = sum / known;  // a level plane through the mean, unless the fit below is well posed
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success ||
      !(ldlt.vectorD().cwiseAbs().minCoeff() > 1e-9 * known * cell * cell))
    return p;
  const Eigen::Vector3d abc = ldlt.solve(atz);
  p.z_m = abc[0];
  p.slope_x = abc[1];
  p.slope_y = abc[2];
  return p;
}

void LearnedLayer::prepare_input(const Heightmap& map, float* in) const {
  const int n = model_.map_cells, g = n / 2, first = window_first_;
  const MapPlane p = fit_map_plane(map, first, n);
  const double c = 0.5 * (n - 1), cell = map.cell_m(), scale = model_.shape.height_scale_m;
  const std::size_t plane = static_cast<std::size_t>(g) * g;
  for (int jy = 0; jy < g; ++jy)
    for (int jx = 0; jx < g; ++jx) {
      for (int s = 0; s < 4; ++s) {
        const int ix = 2 * jx + (s & 1), iy = 2 * jy + (s >> 1);
        const float z = map.height(first + ix, first + iy);
        const bool k = !std::isnan(z);
        const double off = p.z_m + p.slope_x * ((ix - c) * cell) + p.slope_y * ((iy - c) * cell);
        in[s * plane + jy * g + jx] = k ? static_cast<float>((z - off) / scale) : 0.f;
        in[(4 + s) * plane + jy * g + jx] = k ? 1.f : 0.f;
      }
      in[8 * plane + jy * g + jx] = static_cast<float>(p.slope_x);
      in[9 * plane + jy * g + jx] = static_cast<float>(p.slope_y);
    }
}

void LearnedLayer::infer(const Heightmap& map) {
  prepare_input(map, input_.data());
  unet_.forward(input_.data(), logits_.data());
  const std::size_t plane = static_cast<std::size_t>(grid_) * grid_;
  for (std::size_t i = 0; i < plane; ++i) {
    const float* in = input_.data() + 4 * plane + i;
    known_[i] = (in[0] + in[plane] + in[2 * plane] + in[3 * plane]) > 0.f;
  }
  for (std::size_t i = 0; i < prob_.size(); ++i) prob_[i] = sigmoid(logits_[i]);
  x0_ = map.min_x() + window_first_ * cell_;
  y0_ = map.min_y() + window_first_ * cell_;
}

float LearnedLayer::probability(double x_m, double y_m, double heading_rad) const {
  const double cell = 2 * cell_;
  const int jx = floor_to_int((x_m - x0_) / cell);
  const int jy = floor_to_int((y_m - y0_) / cell);
  if (jx < 0 || jy < 0 || jx >= grid_ || jy >= grid_) return 0.f;
  const int i = jx + jy * grid_;
  if (!known_[i]) return 0.f;
  double h = heading_rad / (0.25 * fm::kPi);
  h -= 8.0 * floor_to_int(h / 8.0);  // [0, 8)
  int k0 = static_cast<int>(h);
  if (k0 > 7) k0 = 7;
  const double f = h - k0;
  const int k1 = (k0 + 1) & 7;
  const std::size_t plane = static_cast<std::size_t>(grid_) * grid_;
  return static_cast<float>((1.0 - f) * prob_[k0 * plane + i] + f * prob_[k1 * plane + i]);
}

double LearnedLayer::mean_probability(double x0, double y0, double x1, double y1) const {
  const double cell = 2 * cell_;
  const std::size_t plane = static_cast<std::size_t>(grid_) * grid_;
  double sum = 0.0;
  int n = 0;
  // Candidate rows and columns (one cell of slack each side; the centre test decides).
  auto first = [&](double lo, double origin) {
    return greater(0, floor_to_int((lo - origin) / cell - 0.5));
  };
  auto last = [&](double hi, double origin) {
    return lesser(grid_ - 1, floor_to_int((hi - origin) / cell + 0.5));
  };
  for (int jy = first(y0, y0_); jy <= last(y1, y0_); ++jy) {
    const double cy = y0_ + (jy + 0.5) * cell;
    if (cy < y0 || cy >= y1) continue;
    for (int jx = first(x0, x0_); jx <= last(x1, x0_); ++jx) {
      const double cx = x0_ + (jx + 0.5) * cell;
      const int i = jx + jy * grid_;
      if (cx < x0 || cx >= x1 || !known_[i]) continue;
      for (int k = 0; k < kLearnedHeadings; ++k) sum += prob_[k * plane + i];
      n += kLearnedHeadings;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace rp::flight
