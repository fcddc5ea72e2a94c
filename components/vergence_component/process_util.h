// Pieces every component process shares: the mapping between a process'
// (possibly time-scaled) loop clock and the Unix time that crosses process
// boundaries, and the heartbeat and dynamics settings both head processes
// read. Signals: common/signals.h.
#pragma once

#include <algorithm>
#include <stdexcept>

#include "can/axis_config.h"
#include "common/clock.h"
#include "common/event_loop.h"
#include "common/signals.h"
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

}  // namespace verge::component
