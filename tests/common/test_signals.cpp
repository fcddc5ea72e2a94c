// common/signals.h: a process-directed signal reaches the consumer whichever
// thread the kernel delivers it to, also a thread that existed before the
// handler was installed and blocks nothing.
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "common/event_loop.h"
#include "common/signals.h"
#include "support/wait.h"

namespace verge {
namespace {

using testing::WaitUntil;

// A thread that takes every signal (as OpenBLAS's workers), while this
// thread blocks SIGTERM as the old start-up did: the kernel can only give the
// signal to the open thread, and the process must survive and hear it.
TEST(Signals, SigtermTakenByAnotherThreadReachesTheSignalThread) {
  std::atomic<bool> open_thread_done{false};
  std::thread open_thread([&] {
    sigset_t none;
    sigemptyset(&none);
    pthread_sigmask(SIG_SETMASK, &none, nullptr);
    while (!open_thread_done) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  });
  signals::Install();
  signals::ResetForTest();
  sigset_t term, old;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &term, &old);

  std::atomic<int> heard{0};
  {
    SignalThread watcher([&](int signo) { heard = signo; });
    ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);
    EXPECT_TRUE(WaitUntil([&] { return heard.load() != 0; }, 5.0));
  }
  EXPECT_EQ(heard.load(), SIGTERM);
  EXPECT_TRUE(signals::StopRequested());
  EXPECT_EQ(signals::StopSignal(), SIGTERM);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  open_thread_done = true;
  open_thread.join();
  signals::ResetForTest();
}

// A signal that arrives before the watch exists waits in the pipe; the loop
// hears it once the watch is there, on the loop's thread. SIGUSR1 is passed
// on as itself and is not a stop request.
TEST(Signals, SignalsBeforeTheWatchAreDeliveredOnTheLoopThread) {
  signals::Install();
  signals::ResetForTest();
  ASSERT_EQ(::kill(::getpid(), SIGUSR1), 0);
  ASSERT_EQ(::kill(::getpid(), SIGINT), 0);
  auto loop = EventLoop::MakeReal();
  std::vector<int> heard;
  std::thread::id heard_on;
  SignalWatch watch(*loop, [&](int signo) {
    heard.push_back(signo);
    heard_on = std::this_thread::get_id();
  });
  loop->RunUntil([&] { return heard.size() == 2; }, loop->Now() + 5.0);
  ASSERT_EQ(heard.size(), 2u);
  std::sort(heard.begin(), heard.end());  // two signals: the kernel's order, not ours
  EXPECT_EQ(heard[0], SIGINT);
  EXPECT_EQ(heard[1], SIGUSR1);
  EXPECT_EQ(heard_on, std::this_thread::get_id());
  EXPECT_EQ(signals::StopSignal(), SIGINT);
  signals::ResetForTest();
}

}  // namespace
}  // namespace verge
