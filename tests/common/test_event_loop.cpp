#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "common/event_loop.h"
#include "common/stall_watch.h"

namespace verge {
namespace {

TEST(EventLoopVirtual, TimersRunInTimeOrderAndTimeJumps) {
  auto loop = EventLoop::MakeVirtual();
  std::vector<int> order;
  loop->CallAt(2.0, [&] { order.push_back(2); });
  loop->CallAt(1.0, [&] { order.push_back(1); });
  loop->CallAt(3.0, [&] { order.push_back(3); });
  loop->Run();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(loop->Now(), 3.0);
}

TEST(EventLoopVirtual, RunUntilStopsAtPredicateOrDeadline) {
  auto loop = EventLoop::MakeVirtual();
  bool fired = false;
  loop->CallAt(5.0, [&] { fired = true; });
  EXPECT_FALSE(loop->RunUntil([&] { return fired; }, 4.0));
  EXPECT_DOUBLE_EQ(loop->Now(), 4.0);
  EXPECT_TRUE(loop->RunUntil([&] { return fired; }, 10.0));
  EXPECT_DOUBLE_EQ(loop->Now(), 5.0);
}

TEST(EventLoopVirtual, CancelledTimerDoesNotRun) {
  auto loop = EventLoop::MakeVirtual();
  bool fired = false;
  auto id = loop->CallAfter(1.0, [&] { fired = true; });
  loop->Cancel(id);
  loop->RunFor(2.0);
  EXPECT_FALSE(fired);
  EXPECT_EQ(loop->pending_timers(), 0u);
}

TEST(EventLoopVirtual, TimerMayScheduleAnother) {
  auto loop = EventLoop::MakeVirtual();
  int count = 0;
  std::function<void()> tick = [&] {
    if (++count < 10) loop->CallAfter(0.1, tick);
  };
  loop->CallAfter(0.1, tick);
  loop->Run();
  EXPECT_EQ(count, 10);
  EXPECT_NEAR(loop->Now(), 1.0, 1e-9);
}

TEST(EventLoopReal, PostFromAnotherThreadWakesTheLoop) {
  auto loop = EventLoop::MakeReal();
  bool got = false;
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    loop->Post([&] { got = true; });
  });
  EXPECT_TRUE(loop->RunUntil([&] { return got; }, loop->Now() + 5.0));
  t.join();
}

TEST(EventLoopReal, ScaledClockRunsFaster) {
  auto loop = EventLoop::MakeReal(20.0);
  bool fired = false;
  loop->CallAfter(1.0, [&] { fired = true; });  // 1 s of clock = 50 ms wall
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(loop->RunUntil([&] { return fired; }, loop->Now() + 10.0));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(wall, 0.5);
}

}  // namespace
}  // namespace verge

// common/stall_watch.h: a loop that runs normally reports no stall; one whose
// thread is held for 1.5 s (as SIGSTOP would) reports one, with the gap.
namespace verge {
namespace {

TEST(StallWatch, ReportsAGapLongerThanItsThresholdAndNothingElse) {
  auto loop = EventLoop::MakeReal(4.0);  // a faster clock: the watch ticks in wall time all the same
  std::vector<double> gaps;
  StallWatch watch(*loop, 4.0, 0.05, 1.0, [&](double gap) { gaps.push_back(gap); });
  loop->RunUntil([] { return false; }, loop->Now() + 0.8 * 4.0);  // 0.8 s wall of normal running
  EXPECT_TRUE(gaps.empty());
  loop->Post([] { std::this_thread::sleep_for(std::chrono::milliseconds(1500)); });  // the thread held
  loop->RunUntil([&] { return !gaps.empty(); }, loop->Now() + 3.0 * 4.0);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_GE(gaps[0], 1.5);
  EXPECT_LT(gaps[0], 2.5);
  EXPECT_EQ(watch.stalls(), 1);
}

}  // namespace
}  // namespace verge
