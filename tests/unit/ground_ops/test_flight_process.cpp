// The flight child process's run-queue wait, which the ground's watchdog adds to its limit
// (ground/ops/run.cpp, Watchdog): a flight starved of CPU is slow, not unresponsive.
#include <gtest/gtest.h>
#include <unistd.h>

#include "ground/ops/flight_process.hpp"

namespace {

TEST(FlightProcess, RunQueueWaitGrowsWhenTheFlightSharesItsCpu) {
  // Two busy loops pinned to one CPU: each waits for it about half the time.
  const std::vector<std::string> busy = {"/usr/bin/taskset", "-c", "0",
                                         "/bin/sh",          "-c", "while :; do :; done"};
  rp::ground::FlightProcess flight(busy, -1), rival(busy, -1);
  usleep(100000);
  const double before = flight.runqueue_wait_s();
  usleep(600000);
  const double after = flight.runqueue_wait_s();
  ASSERT_TRUE(flight.alive());
  EXPECT_GT(after - before, 0.05) << "before " << before << " s, after " << after << " s";
}

TEST(FlightProcess, ASleepingFlightDoesNotWait) {
  rp::ground::FlightProcess flight({"/bin/sleep", "5"}, -1);
  usleep(100000);
  const double before = flight.runqueue_wait_s();
  usleep(500000);
  EXPECT_LT(flight.runqueue_wait_s() - before, 0.01);
}

}  // namespace
