// Progress lines when stderr is not a terminal (as under ctest): a frame that takes
// longer than the heartbeat is not silence (issue 22 item 12: 100 s of silence before).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "app/run/progress.hpp"

using fracture::app::Progress;

namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(Progress, ALongFramePrintsHeartbeatLinesWhenStderrIsNotATerminal) {
  testing::internal::CaptureStderr();
  {
    // A 50 ms heartbeat and a 1 s "frame": 20 beats on a quiet machine; at least one
    // under any load the thread can be scheduled in within a second.
    Progress p(10, 1.0, false, 0.05);
    p.update(3, 0.3, 100);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    p.finish();
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_GE(count(err, "frame 4/10 in progress"), 1) << err;
  EXPECT_NE(err.find("since frame 3"), std::string::npos) << err;
}

TEST(Progress, QuietPrintsNothingAndFinishStopsTheHeartbeat) {
  testing::internal::CaptureStderr();
  {
    Progress p(10, 1.0, true, 0.01);
    p.update(1, 0.1, 10);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  testing::internal::CaptureStderr();
  {
    Progress p(10, 1.0, false, 0.01);
    p.finish();
    p.finish();  // idempotent
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // Nothing after finish(): at most a beat that raced the stop, never one per 10 ms.
  EXPECT_LE(count(testing::internal::GetCapturedStderr(), "in progress"), 1);
}
