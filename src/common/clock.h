// Clocks. Everything in the project reads time in seconds from a Clock:
// a VirtualClock for training, evaluation and experiments (time jumps to the
// next event, so thousands of trials run in seconds), a RealClock for
// deployments (optionally scaled: time_scale = 10 runs ten times faster than
// the wall clock, for long multi-process tests and soaks).
#pragma once

#include <chrono>

namespace verge {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds since this clock's epoch (its construction).
  virtual double Now() const = 0;
  virtual bool is_virtual() const = 0;
  // How many clock seconds pass per wall-clock second (1 for a plain real clock).
  virtual double time_scale() const = 0;
};

class VirtualClock final : public Clock {
 public:
  double Now() const override { return now_s_; }
  bool is_virtual() const override { return true; }
  double time_scale() const override { return 0.0; }
  // Moves time forward; never backwards (an earlier `t_s` is ignored).
  void AdvanceTo(double t_s) {
    if (t_s > now_s_) now_s_ = t_s;
  }

 private:
  double now_s_ = 0.0;
};

class RealClock final : public Clock {
 public:
  // Precondition: time_scale > 0 (checked; throws std::invalid_argument).
  explicit RealClock(double time_scale = 1.0);
  double Now() const override;
  bool is_virtual() const override { return false; }
  double time_scale() const override { return time_scale_; }
  // Wall-clock duration that corresponds to `clock_s` seconds of this clock.
  std::chrono::nanoseconds ToWall(double clock_s) const;

 private:
  double time_scale_;
  std::chrono::steady_clock::time_point start_;
};

// Seconds since the Unix epoch (system clock): the timestamps that cross
// process and host boundaries (DDS samples, logs).
double UnixTimeNow();

}  // namespace verge
