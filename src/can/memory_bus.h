// An in-memory CAN bus on an EventLoop: every port connected to a hub sees
// the frames the other ports send, after the frame's transmission time at
// the configured bitrate (frames are serialised: the bus carries one at a
// time). On a virtual clock thousands of CANopen moves run in seconds.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "can/can_bus.h"
#include "common/event_loop.h"

namespace verge::can {

class MemoryBusHub {
 public:
  // bitrate_bps 0: frames arrive at once (same clock time, in order).
  MemoryBusHub(EventLoop& loop, uint32_t bitrate_bps = 1000000, std::string name = "mem0");
  ~MemoryBusHub();
  MemoryBusHub(const MemoryBusHub&) = delete;
  MemoryBusHub& operator=(const MemoryBusHub&) = delete;

  // A new port on the bus; the hub must outlive it.
  std::unique_ptr<CanBus> Connect();
  EventLoop& loop() { return loop_; }
  // Bits on the wire for a frame (with worst-case stuffing), for timing.
  static int FrameBits(const CanFrame& f);

 private:
  class Port;
  friend class Port;
  void Transmit(Port* from, const CanFrame& f);

  EventLoop& loop_;
  uint32_t bitrate_bps_;
  std::string name_;
  double bus_free_at_s_ = 0.0;
  std::vector<Port*> ports_;
  std::shared_ptr<bool> alive_;
  int next_port_ = 0;
};

}  // namespace verge::can
