// A single-threaded event loop over a Clock: timers, posted tasks and file
// descriptors. The same code (CAN transports, CANopen nodes, drive emulators,
// the executor) runs on a virtual clock in-process and in real time across
// processes; only the loop's clock differs.
//
// Virtual mode: RunUntil() jumps the clock to the next timer, runs it, and
// repeats; no time passes between events. Real mode: it waits in ppoll() for
// the next timer, a readable descriptor, or a task posted from another thread.
//
// Threading: every method but Post() and Stop() must be called on the thread
// that runs the loop. Post() and Stop() may be called from any thread.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "common/clock.h"

namespace verge {

class EventLoop {
 public:
  using TimerId = uint64_t;
  using Task = std::function<void()>;
  static constexpr double kForever = std::numeric_limits<double>::infinity();

  // A loop on a fresh VirtualClock starting at t = 0.
  static std::unique_ptr<EventLoop> MakeVirtual();
  // A loop on a RealClock running `time_scale` times faster than the wall clock.
  static std::unique_ptr<EventLoop> MakeReal(double time_scale = 1.0);

  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  double Now() const { return clock_->Now(); }
  const Clock& clock() const { return *clock_; }
  bool is_virtual() const { return clock_->is_virtual(); }

  // Runs `task` at clock time `t_s` (or at once, in order, if `t_s` has passed).
  TimerId CallAt(double t_s, Task task);
  TimerId CallAfter(double dt_s, Task task) { return CallAt(Now() + dt_s, std::move(task)); }
  // Cancels a pending timer; cancelling a fired or unknown id does nothing.
  void Cancel(TimerId id);

  // Thread-safe: runs `task` on the loop thread as soon as possible.
  void Post(Task task);

  // Calls `on_readable` whenever `fd` is readable. One callback per fd.
  void WatchFd(int fd, Task on_readable);
  void UnwatchFd(int fd);

  // Runs events until `done()` is true (returns true) or the clock reaches
  // `deadline_s` (returns done()). In virtual mode with no events left before
  // the deadline, the clock jumps to the deadline (a finite one) and it returns.
  bool RunUntil(const std::function<bool()>& done, double deadline_s = kForever);
  // Runs events for `dt_s` seconds of clock time.
  void RunFor(double dt_s);
  // Runs until Stop() (real mode) or until no events are left (virtual mode).
  void Run();
  // Thread-safe: makes Run()/RunUntil() return soon.
  void Stop();
  bool stopped() const { return stop_requested_; }

  size_t pending_timers() const { return timers_.size(); }

 private:
  explicit EventLoop(std::unique_ptr<Clock> clock);
  void RunPosted();
  // Runs the timers due at or before now; returns how many ran.
  int RunDueTimers();
  // Real mode: waits for fds / wakeups until `until_s` (clock time).
  void WaitIo(double until_s);
  double NextTimerTime() const;

  std::unique_ptr<Clock> clock_;
  std::map<std::pair<double, TimerId>, Task> timers_;
  std::unordered_map<TimerId, double> timer_time_;
  TimerId next_id_ = 1;
  std::unordered_map<int, std::shared_ptr<Task>> fds_;
  std::mutex posted_mutex_;
  std::vector<Task> posted_;
  int wake_fd_ = -1;
  bool stop_requested_ = false;
};

}  // namespace verge
