// StallWatch: notices that this process did not run for a while (SIGSTOP, a
// debugger, a stalled host, a VM paused). A timer on the event loop ticks
// every `period_wall_s` of wall time; when two ticks are more than
// `stall_wall_s` of wall time apart, `on_stall(gap_s)` runs on the loop.
//
// Why a task process needs it: DDS peers take a participant that has not
// announced itself for its lease (1.5 s, deploy/qos) for dead and forget what
// it published; when the process runs again the same participant is
// rediscovered, but samples its peers had already received from its writers
// are not delivered again. A task that was stopped for longer than the lease
// must write its profiles (and request) again.
#pragma once

#include <chrono>
#include <functional>

#include "common/event_loop.h"

namespace verge {

// The task processes' threshold: below the shortest participant lease of
// deploy/qos (1.5 s: loopback, secure; field 3 s), above any loop callback.
inline constexpr double kStallWallS = 1.2;

class StallWatch {
 public:
  StallWatch(EventLoop& loop, double time_scale, double period_wall_s, double stall_wall_s,
             std::function<void(double gap_s)> on_stall)
      : loop_(loop),
        time_scale_(time_scale),
        period_wall_s_(period_wall_s),
        stall_wall_s_(stall_wall_s),
        on_stall_(std::move(on_stall)) {
    last_ = Wall();
    Arm();
  }
  ~StallWatch() { loop_.Cancel(timer_); }
  StallWatch(const StallWatch&) = delete;
  StallWatch& operator=(const StallWatch&) = delete;

  int stalls() const { return stalls_; }

 private:
  static double Wall() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  void Arm() {
    timer_ = loop_.CallAfter(period_wall_s_ * time_scale_, [this] {
      const double now = Wall(), gap = now - last_;
      last_ = now;
      Arm();
      if (gap > stall_wall_s_) {
        ++stalls_;
        on_stall_(gap);
      }
    });
  }

  EventLoop& loop_;
  double time_scale_, period_wall_s_, stall_wall_s_;
  std::function<void(double)> on_stall_;
  EventLoop::TimerId timer_ = 0;
  double last_ = 0;
  int stalls_ = 0;
};

}  // namespace verge
