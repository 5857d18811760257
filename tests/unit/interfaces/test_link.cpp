// The Cyclone DDS link over loopback: a frame and a command cross between two processes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "interfaces/dds/link.hpp"

namespace rp::link {

namespace {
// Distinct per test run so parallel ctest jobs never share a domain.
std::uint32_t test_domain(int offset) {
  return 100 + (static_cast<std::uint32_t>(getpid()) + offset) % 100;
}
}  // namespace

TEST(Link, ConfigIsLoopbackOnlyWithoutMulticast) {
  const std::string c = loopback_config();
  EXPECT_NE(c.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(c.find("name=\"lo\""), std::string::npos);
  EXPECT_NE(c.find("<Peer Address=\"127.0.0.1\"/>"), std::string::npos);
  EXPECT_NE(c.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
}

TEST(Link, FrameAndCommandCrossBetweenProcesses) {
  const std::uint32_t domain = test_domain(0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The "flight": wait for a frame, answer with a command for the same cycle.
    int rc = 1;
    try {
      Participant p(domain);
      Reader frames(p, Topic::kSensorFrame);
      Writer commands(p, Topic::kDriveCommand);
      msg::SensorFrame f;
      if (frames.take(f, 20.0) && f.points.size() == 1000 && f.points[999].z == 0.5f) {
        msg::DriveCommand c;
        c.cycle = f.cycle;
        c.kind = 2;
        c.length_m = 1.0;
        c.t_issue_s = f.t_ready_s + 3.0;
        if (commands.wait_for_readers(1, 20.0)) {
          commands.write(c);
          rc = 0;
          dds_sleepfor(DDS_MSECS(500));  // let reliable delivery finish before the process exits
        }
      }
    } catch (const std::exception&) {
      rc = 2;
    }
    _exit(rc);
  }
  Participant p(domain);
  Writer frames(p, Topic::kSensorFrame);
  Reader commands(p, Topic::kDriveCommand);
  ASSERT_TRUE(frames.wait_for_readers(1, 20.0)) << "the other process never appeared";
  msg::SensorFrame f;
  f.cycle = 41;
  f.t_ready_s = 10.0;
  for (int i = 0; i < 1000; ++i) f.points.push_back({float(i), 0.0f, 0.5f});
  frames.write(f);
  msg::DriveCommand c;
  ASSERT_TRUE(commands.take(c, 20.0));
  EXPECT_EQ(c.cycle, 41u);
  EXPECT_EQ(c.kind, 2);
  EXPECT_EQ(c.t_issue_s, 13.0);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST(Link, ReaderTimesOutWhenNobodyWrites) {
  Participant p(test_domain(50));
  Reader r(p, Topic::kDriveCommand);
  msg::DriveCommand c;
  EXPECT_FALSE(r.take(c, 0.2));
}

// A stale flight left on a domain (its ground was killed) publishes a command the next run on
// that domain must never take: runs name their own partitions, and endpoints in different
// partitions do not match even in the same domain.
TEST(Link, OtherRunsPartitionIsNotHeard) {
  const std::uint32_t domain = test_domain(60);
  Participant stale(domain, run_partition()), ours(domain, run_partition());
  ASSERT_NE(stale.partition(), ours.partition());
  Reader ours_reader(ours, Topic::kDriveCommand);
  Writer stale_writer(stale, Topic::kDriveCommand);
  Participant same_as_stale(domain, stale.partition());
  Reader stale_reader(same_as_stale, Topic::kDriveCommand);
  ASSERT_TRUE(stale_writer.wait_for_readers(1, 20.0));  // stale_reader matched: discovery is done
  msg::DriveCommand c;
  c.cycle = 1;
  stale_writer.write(c);
  msg::DriveCommand got;
  ASSERT_TRUE(stale_reader.take(got, 20.0));  // delivered within its own partition
  EXPECT_EQ(got.cycle, 1u);
  EXPECT_EQ(stale_writer.matched_readers(), 1);  // ours_reader, created first, never matched
  EXPECT_FALSE(ours_reader.take(got, 0.5));      // so nothing crosses
}

TEST(Link, BadDomainIdIsAnError) {
  EXPECT_THROW(Participant(999), LinkError);
}

}  // namespace rp::link
