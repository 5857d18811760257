// roverpil replay RUN_DIR [--frames FILE] [--heuristic none|gradient|learned] [--model FILE]
//                 [--out CSV]
// Replays a run's recorded SensorFrames (roverpil run --record-frames) open loop through the
// flight's own loop and planner (the run's flight_params.rpcy), with the heuristic of choice:
// the same frames, so heuristics are compared cycle for cycle (docs/learned.md, "Measurements").
// Writes one CSV row per cycle and prints the mean ACE evaluations. Exit 0, 2 bad input.
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "tools/cli.hpp"
#include "tools/command.hpp"
#include "tools/dataset.hpp"

namespace {

int cmd_replay(int argc, char** argv) {
  std::string run_dir, frames, heuristic = "none", model, out;
  rp::tools::Cli cli("replay",
                     "Replays a run's recorded frames open loop through the flight with a chosen "
                     "heuristic; one CSV row per cycle (ACE evaluations, paths, outcome).");
  cli.app().add_option("run", run_dir, "the run's output folder")->required()->type_name("DIR");
  cli.app()
      .add_option("--frames", frames, "the recording (default RUN/frames.rpfr)")
      ->type_name("FILE");
  cli.choice("--heuristic", heuristic, {"none", "gradient", "learned"}, "ranking heuristic");
  cli.app()
      .add_option("--model", model, "model file (learned; default: the shipped one)")
      ->type_name("FILE");
  cli.app().add_option("--out", out, "CSV to write (default: stdout)")->type_name("FILE");
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  if (frames.empty()) frames = run_dir + "/frames.rpfr";
  if (heuristic == "learned" && model.empty()) model = rp::tools::shipped_model();
  const int h = heuristic == "gradient" ? 1 : heuristic == "learned" ? 2 : 0;
  std::string csv = "cycle,ace_evaluations,paths_evaluated,paths_feasible,outcome\n";
  long long total = 0, over = 0, n = 0;
  try {
    rp::tools::replay_frames(
        run_dir + "/flight_params.rpcy", frames, h, model,
        [&](std::uint32_t, const rp::flight::Planner&, const rp::flight::Pose2&,
            const rp::msg::DriveCommand& c, const rp::msg::CycleReport& r) {
          csv += std::to_string(r.cycle) + ',' + std::to_string(r.ace_evaluations) + ',' +
                 std::to_string(r.paths_evaluated) + ',' + std::to_string(r.paths_feasible) + ',' +
                 std::to_string(int(c.outcome)) + '\n';
          total += r.ace_evaluations;
          over += r.ace_evaluations > 275;
          ++n;
        });
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "roverpil replay: %s\n", e.what());
    return rp::tools::kBadInput;
  }
  if (out.empty()) {
    std::fputs(csv.c_str(), stdout);
  } else {
    std::ofstream(out) << csv;
  }
  std::fprintf(stderr, "replay %s (%s): %lld cycles, %.1f ACE evaluations a cycle, %lld over 275\n",
               run_dir.c_str(), heuristic.c_str(), n, n ? double(total) / n : 0.0, over);
  return rp::tools::kOk;
}

}  // namespace

RP_REGISTER_COMMAND("replay", "replay a run's recorded frames open loop with a chosen heuristic",
                    cmd_replay);
