// Pieces every component process shares: the mapping between a process'
// (possibly time-scaled) loop clock and the Unix time that crosses process
// boundaries, and SIGINT/SIGTERM (and SIGUSR1) delivered to the event loop
// through a signalfd, so that shutdown runs on the loop thread, never in a
// signal handler.
#pragma once

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "can/axis_config.h"
#include "common/clock.h"
#include "common/event_loop.h"
#include "common/yaml_util.h"

namespace verge::component {

// Loop clock <-> Unix seconds. With time_scale s the loop clock runs s times
// faster than the wall clock: t_loop = (unix - unix0) * s. Every process of a
// scaled run uses the same s, so durations agree in clock seconds.
class ClockMap {
 public:
  explicit ClockMap(const EventLoop& loop)
      : scale_(loop.is_virtual() ? 1.0 : loop.clock().time_scale()),
        unix0_(UnixTimeNow() - loop.Now() / (loop.is_virtual() ? 1.0 : loop.clock().time_scale())) {}
  double ToUnix(double loop_s) const { return unix0_ + loop_s / scale_; }
  double ToLoop(double unix_s) const { return (unix_s - unix0_) * scale_; }
  double scale() const { return scale_; }

 private:
  double scale_;
  double unix0_;
};

// Blocks SIGINT, SIGTERM and SIGUSR1 in the calling thread and every thread
// it starts later (call first thing in main, before Fast DDS starts its
// threads); they are then read from a signalfd on the loop.
inline void BlockProcessSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) throw std::runtime_error("pthread_sigmask failed");
}

// Heartbeat consumer times are tolerances for a host's scheduling jitter,
// which is wall time: in a run `time_scale` times faster, they are scaled up
// by the same factor (capped at 65 s) so that a busy host does not look like
// a dead controller. Both ends of the bus apply it.
inline can::AxisConfig ScaleHeartbeats(can::AxisConfig axis, double time_scale) {
  if (time_scale > 1.0) {
    auto scale = [&](uint16_t ms) { return static_cast<uint16_t>(std::min(65000.0, ms * time_scale)); };
    axis.drive_consumer_ms = scale(axis.drive_consumer_ms);
    axis.controller_consumer_ms = scale(axis.controller_consumer_ms);
  }
  return axis;
}

// `vergence_dynamics` of a head process' configuration (sim_head and the
// vergence component read it alike): "simulator" (default; the drive
// emulator's vergence axis follows the simulated head) or "file" (the axis
// file's own dynamics). Returns true for "simulator".
inline bool YamlVergenceSimulatorDynamics(const YAML::Node& root, const std::string& path) {
  const std::string dyn = YamlGet<std::string>(root, "vergence_dynamics", path, std::string("simulator"));
  if (dyn != "simulator" && dyn != "file") throw InputError(path, "vergence_dynamics must be 'simulator' or 'file'");
  return dyn == "simulator";
}

class SignalWatch {
 public:
  // `on_signal(signo)` runs on the loop thread.
  SignalWatch(EventLoop& loop, std::function<void(int)> on_signal) : loop_(loop), on_signal_(std::move(on_signal)) {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGUSR1);
    fd_ = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("signalfd failed");
    loop_.WatchFd(fd_, [this] {
      signalfd_siginfo info;
      for (int i = 0; i < 16 && ::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info); ++i) {
        on_signal_(static_cast<int>(info.ssi_signo));
      }
    });
  }
  ~SignalWatch() {
    loop_.UnwatchFd(fd_);
    ::close(fd_);
  }
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

 private:
  EventLoop& loop_;
  std::function<void(int)> on_signal_;
  int fd_ = -1;
};

}  // namespace verge::component
