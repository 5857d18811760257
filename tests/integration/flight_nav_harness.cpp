// Drives a flight-nav process through its fd port for a few closed-loop cycles: frames from an
// ideal sensor on a generated terrain, the rover moved exactly along each commanded maneuver.
// Prints one line per cycle, so two flight builds (host, PowerPC under qemu) can be compared.
//   flight_nav_harness TERRAIN_SPEC CYCLES WORKDIR -- FLIGHT_COMMAND...
//   flight_nav_harness --replay FRAMES_FILE PARAMS_RECORD WORKDIR -- FLIGHT_COMMAND...
// With RP_CORRUPT_CYCLE=K in the environment, one payload byte of cycle K's frame is flipped: the
// flight must reject it (exit 2 with its reason), which the harness reports as exit 4.
// The replay form feeds recorded frames (roverpil run --record-frames) instead, open loop.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "flight/app/cycle_record.hpp"
#include "ground/sensors/truth_scan.hpp"
#include "ground/terrain/terrain.hpp"
#include "interfaces/codec/messages.hpp"

namespace {

bool write_all(int fd, const std::vector<std::uint8_t>& b) {
  std::size_t done = 0;
  while (done < b.size()) {
    const ssize_t w = write(fd, b.data() + done, b.size() - done);
    if (w <= 0) return false;
    done += static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t r = read(fd, p, n);
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

template <class M>
bool read_message(int fd, M& out) {
  std::uint8_t h[rp::msg::kHeaderSize];
  rp::msg::FrameHeader fh;
  std::string err;
  if (!read_all(fd, h, sizeof h) || !rp::msg::parse_header(h, fh, err)) return false;
  std::vector<std::uint8_t> body(fh.payload_length + 4);
  return read_all(fd, body.data(), body.size()) &&
         rp::msg::decode(body.data(), body.size(), out, err);
}

// Exact pose after a maneuver (turn in place, or an arc of constant curvature).
void apply(const rp::msg::DriveCommand& c, double* x, double* y, double* h) {
  if (c.kind == 1) {
    *h += c.turn_rad;
  } else if (c.kind == 2) {
    if (c.curvature == 0.0) {
      *x += c.length_m * std::cos(*h);
      *y += c.length_m * std::sin(*h);
    } else {
      const double h1 = *h + c.curvature * c.length_m;
      *x += (std::sin(h1) - std::sin(*h)) / c.curvature;
      *y -= (std::cos(h1) - std::cos(*h)) / c.curvature;
      *h = h1;
    }
  }
}

}  // namespace

// Reads the next framed SensorFrame from a recording; false at its end.
bool next_recorded(std::FILE* f, rp::msg::SensorFrame& out) {
  std::uint8_t h[rp::msg::kHeaderSize];
  if (std::fread(h, 1, sizeof h, f) != sizeof h) return false;
  rp::msg::FrameHeader fh;
  std::string err;
  if (!rp::msg::parse_header(h, fh, err)) return false;
  std::vector<std::uint8_t> body(fh.payload_length + 4);
  return std::fread(body.data(), 1, body.size(), f) == body.size() &&
         rp::msg::decode(body.data(), body.size(), out, err);
}

int main(int argc, char** argv) {
  const bool replay = argc >= 2 && std::strcmp(argv[1], "--replay") == 0;
  if (replay) {
    ++argv;
    --argc;
  }
  if (argc < 6 || std::strcmp(argv[4], "--") != 0) {
    std::fprintf(stderr, "usage: flight_nav_harness SPEC CYCLES WORKDIR -- FLIGHT_COMMAND...\n");
    return 2;
  }
  std::FILE* recorded = replay ? std::fopen(argv[1], "rb") : nullptr;
  if (replay && !recorded) return 2;
  const auto terrain = replay ? rp::ground::HeightGrid{}
                              : rp::ground::make_terrain(argv[1], rp::ground::TerrainExtent{});
  const int cycles = replay ? 1 << 30 : std::atoi(argv[2]);
  const std::string params = replay ? std::string(argv[2]) : std::string(argv[3]) + "/params.rpcy";
  if (!replay) {
    rp::flight::CycleRecord rec;
    const auto bytes = rp::flight::encode_record(rec);
    std::ofstream(params, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  int to_flight[2], from_flight[2];
  if (pipe(to_flight) || pipe(from_flight)) return 3;
  const pid_t child = fork();
  if (child == 0) {
    dup2(to_flight[0], 3);
    dup2(from_flight[1], 4);
    for (int fd : {to_flight[0], to_flight[1], from_flight[0], from_flight[1]})
      if (fd > 4) close(fd);
    std::vector<char*> args(argv + 5, argv + argc);
    args.push_back(const_cast<char*>(params.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(to_flight[0]);
  close(from_flight[1]);
  const int out = to_flight[1], in = from_flight[0];
  double x = 0, y = 0, h = 0;
  for (int k = 1; k <= cycles; ++k) {
    rp::msg::SensorFrame f;
    if (replay) {
      if (!next_recorded(recorded, f)) break;
    } else {
      f.cycle = static_cast<std::uint32_t>(k);
      f.t_capture_s = f.t_ready_s = 30.0 * k;
      f.x_m = x;
      f.y_m = y;
      f.heading_rad = h;
      f.goal.x_m = 30.0;
      f.goal.y_m = 5.0;
      for (const auto& p : rp::ground::truth_scan(terrain, x, y, h))
        f.points.push_back({p.x, p.y, p.z});
    }
    rp::msg::DriveCommand c;
    rp::msg::CycleReport r;
    auto bytes = rp::msg::encode(f);
    const char* corrupt = std::getenv("RP_CORRUPT_CYCLE");
    if (corrupt && std::atoi(corrupt) == k) bytes[rp::msg::kHeaderSize + 40] ^= 0x10;
    if (!write_all(out, bytes) || !read_message(in, c) || !read_message(in, r)) {
      close(out);
      int status = 0;
      waitpid(child, &status, 0);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
        std::fprintf(stderr, "flight_nav_harness: the flight rejected cycle %d's frame\n", k);
        return 4;
      }
      std::fprintf(stderr, "flight_nav_harness: the flight stopped answering at cycle %d\n", k);
      return 3;
    }
    std::printf("cycle %u outcome %u kind %u turn %a curvature %a length %a ace %d ranked %d\n",
                c.cycle, c.outcome, c.kind, c.turn_rad, c.curvature, c.length_m, r.ace_evaluations,
                r.paths_ranked);
    if (c.outcome != 0 && !replay) break;
    apply(c, &x, &y, &h);
  }
  write_all(out, rp::msg::encode_shutdown());
  close(out);
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "flight_nav_harness: the flight exited with status %d\n", status);
    return 3;
  }
  return 0;
}
