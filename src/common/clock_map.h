// The mapping between a process' loop clock (possibly time-scaled, possibly
// virtual) and the Unix time that crosses process boundaries (grant start
// times, frame exposure stamps, outcome deadlines). Every process of a
// time-scaled run uses the same scale s, so durations agree in clock seconds:
//
//   t_loop = loop0 + (t_unix - unix0) * s,   t_unix = unix0 + (t_loop - loop0) / s
//
// where (loop0, unix0) is one instant read on both clocks when the map is
// made. A virtual loop (tests) maps with s = 1.
#pragma once

#include "common/clock.h"
#include "common/event_loop.h"

namespace verge {

class ClockMap {
 public:
  explicit ClockMap(const EventLoop& loop)
      : scale_(loop.is_virtual() ? 1.0 : loop.clock().time_scale()), loop0_(loop.Now()), unix0_(UnixTimeNow()) {}
  double ToUnix(double loop_s) const { return unix0_ + (loop_s - loop0_) / scale_; }
  double ToLoop(double unix_s) const { return loop0_ + (unix_s - unix0_) * scale_; }
  double scale() const { return scale_; }

 private:
  double scale_;
  double loop0_;
  double unix0_;
};

}  // namespace verge
