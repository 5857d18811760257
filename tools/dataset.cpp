// See dataset.hpp.
#include "tools/dataset.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "flight/app/cycle_record.hpp"
#include "flight/app/flight_loop.hpp"
#include "flight/app/posix_io.hpp"
#include "flight/math/fmath.hpp"
#include "interfaces/codec/codec.hpp"
#include "interfaces/codec/messages.hpp"
#include "tools/campaign_trials.hpp"

namespace rp::tools {

void label_cycle(const flight::Planner& planner, DatasetSample& out) {
  const flight::Heightmap& map = planner.heightmap();
  const int n = map.size(), g = n / 2;
  const double cell = map.cell_m();
  out.map_min_x = map.min_x();
  out.map_min_y = map.min_y();
  out.heights.assign(map.data(), map.data() + static_cast<std::size_t>(n) * n);
  out.verdicts.assign(static_cast<std::size_t>(flight::kLearnedHeadings) * g * g, 0);
  for (int jy = 0; jy < g; ++jy)
    for (int jx = 0; jx < g; ++jx) {
      const double x = map.min_x() + (2 * jx + 1) * cell, y = map.min_y() + (2 * jy + 1) * cell;
      const flight::TerrainPlane plane = planner.costmap().plane_at(x, y);
      for (int k = 0; k < flight::kLearnedHeadings; ++k) {
        const flight::Pose2 pose{x, y, k * 0.25 * fm::kPi};
        const auto r = planner.ace().evaluate(map, plane, pose);
        out.verdicts[static_cast<std::size_t>(k) * g * g + jy * g + jx] =
            static_cast<std::uint8_t>(r.verdict);
      }
    }
}

namespace {

void put_string(codec::Writer& w, const std::string& s) {
  w.u8(static_cast<std::uint8_t>(std::min<std::size_t>(s.size(), 255)));
  w.raw(s.data(), std::min<std::size_t>(s.size(), 255));
}

}  // namespace

std::vector<std::uint8_t> encode_terrain(const DatasetTerrain& t) {
  codec::Writer w;
  w.raw(kDatasetMagic, 4);
  w.u16(kDatasetVersion);
  w.u32(t.ace_hash);
  put_string(w, t.name);
  put_string(w, t.cls);
  put_string(w, t.terrain);
  w.u64(t.seed);
  w.f64(t.cfa);
  w.f64(t.slope_deg);
  w.u8(t.validation ? 1 : 0);
  w.u16(static_cast<std::uint16_t>(t.map_cells));
  w.f64(t.cell_m);
  w.u16(static_cast<std::uint16_t>(t.grid));
  w.u8(flight::kLearnedHeadings);
  w.u32(t.run_cycles);
  w.u16(static_cast<std::uint16_t>(t.samples.size()));
  for (const DatasetSample& s : t.samples) {
    w.u32(s.cycle);
    w.f64(s.plan_from.x);
    w.f64(s.plan_from.y);
    w.f64(s.plan_from.heading);
    w.f64(s.map_min_x);
    w.f64(s.map_min_y);
    for (float z : s.heights) w.f32(z);
    w.raw(s.verdicts.data(), s.verdicts.size());
  }
  std::vector<std::uint8_t> bytes = w.bytes();
  const std::uint32_t crc = msg::crc32(bytes.data(), bytes.size());
  for (int i = 3; i >= 0; --i) bytes.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  return bytes;
}

std::vector<std::uint32_t> sample_cycles(std::uint32_t count, int n, std::uint64_t seed) {
  std::vector<std::uint32_t> all(count);
  for (std::uint32_t i = 0; i < count; ++i) all[i] = i;
  Draw draw{seed ^ 0x6c6561726e656421ull};  // "learned!": apart from the terrain's own draws
  const std::uint32_t take = std::min<std::uint32_t>(count, static_cast<std::uint32_t>(n));
  for (std::uint32_t i = 0; i < take; ++i)  // partial Fisher-Yates
    std::swap(all[i], all[i + draw.next() % (count - i)]);
  all.resize(take);
  std::sort(all.begin(), all.end());
  return all;
}

namespace {

// The run's ACE evaluations per cycle, from its cycles.csv.
std::map<std::uint32_t, int> ace_counts(const std::string& csv_path) {
  std::ifstream f(csv_path);
  if (!f) throw std::runtime_error(csv_path + ": cannot be read");
  std::string line;
  std::getline(f, line);
  std::vector<std::string> cols;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) cols.push_back(c);
  const auto at = [&](const char* name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    if (it == cols.end()) throw std::runtime_error(csv_path + ": no column '" + name + "'");
    return static_cast<std::size_t>(it - cols.begin());
  };
  const std::size_t cycle_col = at("cycle"), ace_col = at("ace_evaluations");
  std::map<std::uint32_t, int> out;
  while (std::getline(f, line)) {
    std::vector<std::string> v;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) v.push_back(c);
    if (v.size() > std::max(cycle_col, ace_col))
      out[static_cast<std::uint32_t>(std::stoul(v[cycle_col]))] = std::stoi(v[ace_col]);
  }
  return out;
}

std::vector<msg::SensorFrame> read_frames(const std::string& path) {
  std::vector<std::uint8_t> bytes;
  if (!flight::read_file(path.c_str(), bytes)) throw std::runtime_error(path + ": cannot be read");
  std::vector<msg::SensorFrame> frames;
  std::size_t at = 0;
  while (at < bytes.size()) {
    msg::FrameHeader h;
    std::string error;
    if (bytes.size() - at < msg::kHeaderSize || !msg::parse_header(bytes.data() + at, h, error) ||
        bytes.size() - at - msg::kHeaderSize < h.payload_length + 4ull)
      throw std::runtime_error(path + ": bad frame at byte " + std::to_string(at) + " " + error);
    msg::SensorFrame f;
    if (!msg::decode(bytes.data() + at + msg::kHeaderSize, h.payload_length + 4, f, error))
      throw std::runtime_error(path + ": frame at byte " + std::to_string(at) + ": " + error);
    frames.push_back(std::move(f));
    at += msg::kHeaderSize + h.payload_length + 4;
  }
  return frames;
}

// The flight's own loop over recorded frames. With `ace` given, each cycle's ACE count must be
// the recorded run's; `heuristic` >= 0 overrides the frames' setting (0 none, 1 gradient,
// 2 learned); `on_cycle` sees the planner right after each cycle planned.
class ReplayPort final : public flight::FlightPort {
 public:
  ReplayPort(flight::Planner& planner, std::vector<msg::SensorFrame>& frames,
             const std::map<std::uint32_t, int>* ace, int heuristic, const CycleHook& on_cycle)
      : planner_(planner), frames_(frames), ace_(ace), heuristic_(heuristic), on_cycle_(on_cycle) {}

  bool receive(msg::SensorFrame& frame, std::string&) override {
    if (next_ >= frames_.size()) return false;
    frame = std::move(frames_[next_++]);
    if (heuristic_ >= 0) frame.goal.heuristic = static_cast<std::uint8_t>(heuristic_);
    plan_from_ = {frame.x_m, frame.y_m, frame.heading_rad};
    return true;
  }
  bool send(const msg::DriveCommand& c, const msg::CycleReport& r, std::string& error) override {
    const auto it = ace_ ? ace_->find(r.cycle) : std::map<std::uint32_t, int>::const_iterator{};
    if (ace_ && it != ace_->end() && it->second != r.ace_evaluations) {
      error = "replay of cycle " + std::to_string(r.cycle) + " spent " +
              std::to_string(r.ace_evaluations) + " ACE evaluations; the flight spent " +
              std::to_string(it->second);
      return false;
    }
    if (on_cycle_) on_cycle_(static_cast<std::uint32_t>(next_ - 1), planner_, plan_from_, c, r);
    return true;
  }
  flight::Clock& clock() override { return clock_; }
  double issue_time(const msg::SensorFrame&, const flight::CycleResult&) override { return 0; }

 private:
  flight::Planner& planner_;
  std::vector<msg::SensorFrame>& frames_;
  const std::map<std::uint32_t, int>* ace_;
  int heuristic_;
  const CycleHook& on_cycle_;
  flight::NullClock clock_;
  std::size_t next_ = 0;
  flight::Pose2 plan_from_;
};

flight::CycleRecord read_params(const std::string& params) {
  std::vector<std::uint8_t> bytes;
  if (!flight::read_file(params.c_str(), bytes))
    throw std::runtime_error(params + ": cannot be read");
  flight::CycleRecord rec;
  std::string error;
  if (!flight::decode_record(bytes.data(), bytes.size(), rec, error))
    throw std::runtime_error(params + ": " + error);
  return rec;
}

}  // namespace

void replay_frames(const std::string& params_file, const std::string& frames_file, int heuristic,
                   const std::string& model, const CycleHook& on_cycle) {
  flight::CycleRecord rec = read_params(params_file);
  std::vector<msg::SensorFrame> frames = read_frames(frames_file);
  flight::Planner planner(rec.params);
  std::string error;
  if (!model.empty() && !flight::load_model_file(planner, model, error))
    throw std::runtime_error(error);
  ReplayPort port(planner, frames, nullptr, heuristic, on_cycle);
  if (flight::run_flight_loop(planner, port, error) != 0)
    throw std::runtime_error(frames_file + ": " + error);
}

void replay_and_label(const std::string& run_dir, const std::string& frames_file, int maps,
                      std::uint64_t seed, DatasetTerrain& out) {
  const std::string params = run_dir + "/flight_params.rpcy";
  flight::CycleRecord rec = read_params(params);
  std::string error;
  if (rec.params.learned.enabled || rec.params.gradient.enabled)
    throw std::runtime_error(params + ": the dataset comes from baseline runs (heuristic none)");
  std::vector<msg::SensorFrame> frames = read_frames(frames_file);
  const auto ace = ace_counts(run_dir + "/cycles.csv");
  const auto sampled = sample_cycles(static_cast<std::uint32_t>(frames.size()), maps, seed);
  flight::Planner planner(rec.params);
  out.ace_hash = flight::ace_params_hash(rec.params);
  out.map_cells = rec.params.map.size_cells;
  out.grid = out.map_cells / 2;
  out.cell_m = rec.params.map.cell_m;
  out.run_cycles = static_cast<std::uint32_t>(frames.size());
  const CycleHook label = [&](std::uint32_t index, const flight::Planner& p,
                              const flight::Pose2& plan_from, const msg::DriveCommand&,
                              const msg::CycleReport& r) {
    if (!std::binary_search(sampled.begin(), sampled.end(), index)) return;
    DatasetSample s;
    s.cycle = r.cycle;
    s.plan_from = plan_from;
    label_cycle(p, s);
    out.samples.push_back(std::move(s));
  };
  ReplayPort port(planner, frames, &ace, -1, label);
  if (flight::run_flight_loop(planner, port, error) != 0)
    throw std::runtime_error(run_dir + ": " + error);
}

}  // namespace rp::tools
