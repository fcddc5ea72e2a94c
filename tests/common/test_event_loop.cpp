#include <gtest/gtest.h>

#include <thread>

#include "common/event_loop.h"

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
