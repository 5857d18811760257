// Seeds for the binary harnesses, from the real encoders: one frame of each message type and two
// cycle records (default parameters; the broad tree with a keep-out zone).
#include <cstdio>
#include <string>
#include <vector>

#include "flight/app/cycle_record.hpp"
#include "interfaces/codec/messages.hpp"

namespace {

void save(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) {
    std::fprintf(stderr, "make_seeds: cannot write %s\n", path.c_str());
    std::exit(3);
  }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  rp::msg::SensorFrame frame;
  frame.cycle = 3;
  frame.t_ready_s = 12.5;
  frame.goal.x_m = 20;
  frame.goal.keep_out.push_back({{1, 1}, {2, 1}, {2, 2}});
  frame.goal.keep_in = {{-5, -5}, {30, -5}, {30, 5}, {-5, 5}};
  for (int i = 0; i < 8; ++i) frame.points.push_back({0.5f * i, 0.1f * i, 0.01f * i});
  save(dir + "/codec/sensor_frame", rp::msg::encode(frame));
  rp::msg::DriveCommand command;
  command.cycle = 3;
  command.kind = 2;
  command.curvature = 0.2;
  command.length_m = 1;
  command.t_issue_s = 14;
  save(dir + "/codec/drive_command", rp::msg::encode(command));
  rp::msg::CycleReport report;
  report.cycle = 3;
  report.ace_evaluations = 260;
  report.costmap.size = 4;
  report.costmap.cells.assign(16, 7);
  save(dir + "/codec/cycle_report", rp::msg::encode(report));
  save(dir + "/codec/shutdown", rp::msg::encode_shutdown());

  rp::flight::CycleRecord record;
  record.goal = {20, 0, 1};
  for (int i = 0; i < 8; ++i) record.points.push_back({0.5f * i, 0.1f * i, 0.01f * i});
  save(dir + "/cycle_record/default", rp::flight::encode_record(record));
  record.params.tree = rp::flight::PathTreeParams::broad();
  save(dir + "/cycle_record/broad", rp::flight::encode_record(record));
  return 0;
}
