// DDS link benchmark (Google Benchmark), built with the tests and run by hand:
//   build/<dir>/tests/unit/interfaces/link_bench
// One SensorFrame goes from this process to a child, which takes it and answers with a
// DriveCommand, as the ground and the native flight do once a cycle. Time: the round trip (wall).
// Counters: the CPU a frame costs this process (all its threads: serialising, sending) and the
// child (its receive thread and taking the sample), the child's own CPU clock carried back in
// the command. Results: docs/performance.md, "A faster ground, fourth step". Nothing asserted.
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <ctime>

#include "interfaces/dds/link.hpp"

namespace {

namespace rl = rp::link;

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The child: answers every frame with a command whose t_issue_s is its CPU time so far.
[[noreturn]] void answer_frames(std::uint32_t domain, const std::string& partition) {
  try {
    rl::Participant p(domain, partition);
    rl::Reader frames(p, rl::Topic::kSensorFrame), shutdown(p, rl::Topic::kShutdown);
    rl::Writer commands(p, rl::Topic::kDriveCommand);
    rp::msg::SensorFrame f;
    for (;;) {
      if (frames.take(f, 0.2)) {
        rp::msg::DriveCommand c{};
        c.cycle = f.cycle;
        c.t_issue_s = process_cpu_s();
        commands.write(c);
      } else if (shutdown.take_shutdown(0.0) || getppid() == 1) {
        _exit(0);
      }
    }
  } catch (const rl::LinkError&) {
    _exit(3);
  }
}

// Arg: points in the frame (a NavCam frame has ≈ 100k).
void BM_SensorFrameRoundTrip(benchmark::State& state) {
  const auto domain = static_cast<std::uint32_t>(100 + getpid() % 100);
  const std::string partition = rl::run_partition();
  const pid_t child = fork();
  if (child < 0) {
    state.SkipWithError("fork failed");
    return;
  }
  if (child == 0) answer_frames(domain, partition);
  {
    rl::Participant p(domain, partition);
    rl::Writer frames(p, rl::Topic::kSensorFrame), shutdown(p, rl::Topic::kShutdown);
    rl::Reader commands(p, rl::Topic::kDriveCommand);
    if (!frames.wait_for_readers(1, 20.0)) {
      state.SkipWithError("the answering process never joined");
      kill(child, SIGKILL);
      waitpid(child, nullptr, 0);
      return;
    }
    rp::msg::SensorFrame f;
    f.points.resize(static_cast<std::size_t>(state.range(0)));
    for (std::size_t i = 0; i < f.points.size(); ++i)
      f.points[i] = {0.001f * static_cast<float>(i % 8000), 0.002f * static_cast<float>(i % 3000),
                     -0.3f};
    rp::msg::DriveCommand c;
    double child_first = -1, child_last = 0, self_first = 0;
    std::int64_t answered = 0;
    for (auto _ : state) {
      f.cycle = static_cast<std::uint32_t>(answered + 1);
      frames.write(f);
      if (!commands.take(c, 20.0) || c.cycle != f.cycle) {
        state.SkipWithError("no answer within 20 s");
        break;
      }
      if (answered++ == 0) child_first = c.t_issue_s, self_first = process_cpu_s();
      child_last = c.t_issue_s;
    }
    // Per frame after the first (which also pays for matching and first-use allocations).
    const double frames_after_first = static_cast<double>(std::max<std::int64_t>(1, answered - 1));
    state.counters["sender_cpu_ms"] = 1e3 * (process_cpu_s() - self_first) / frames_after_first;
    state.counters["receiver_cpu_ms"] = 1e3 * (child_last - child_first) / frames_after_first;
    shutdown.write_shutdown();
  }
  waitpid(child, nullptr, 0);
}
BENCHMARK(BM_SensorFrameRoundTrip)
    ->Arg(1000)
    ->Arg(100000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
