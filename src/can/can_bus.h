// The one CAN bus interface of the project. Transports (bus_factory.h picks
// one from a spec string):
//   socketcan:<ifname>        Linux raw CAN socket (socketcan_bus.h)
//   udp:127.0.0.1:<local>[:<remote>]  CAN over UDP, cannelloni layout (udp_bus.h)
//   an in-memory bus on the event loop's clock (memory_bus.h; in-process only)
// and FaultInjectingBus (fault_bus.h) wraps any of them for tests.
//
// Lifecycle: construct on an EventLoop -> OnFrame()/OnError()/OnStateChange()
// -> Send() any number of times -> destroy. Every callback runs on the loop
// thread. A transport never delivers a node's own frames back to it.
//
// Bus state follows ISO 11898-1 fault confinement (error-active, -warning,
// -passive, bus-off) as the controller reports it in error frames; while the
// bus is off Send() refuses frames. Restart() asks the controller to leave
// bus-off (SocketCAN: the kernel's restart, or restart-ms on the interface).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "can/can_error.h"
#include "can/can_frame.h"

namespace verge::can {

// Accepts a received frame when (frame.id & mask) == (id & mask) and the
// frame's kind (standard/extended) matches `extended`. No filters: accept all.
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
  bool extended = false;
  bool Matches(const CanFrame& f) const { return f.extended == extended && (f.id & mask) == (id & mask); }
};

struct BusStats {
  uint64_t tx_frames = 0;
  uint64_t tx_refused = 0;     // Send() returned false (bus-off, queue full, invalid frame)
  uint64_t rx_frames = 0;      // delivered to OnFrame
  uint64_t rx_filtered = 0;    // dropped by receive filters
  uint64_t rx_malformed = 0;   // undecodable on the wire (UDP packets, bad DLC)
  uint64_t error_frames = 0;
  uint64_t bus_off_events = 0;
  uint64_t restarts = 0;
};

class CanBus {
 public:
  using FrameHandler = std::function<void(const CanFrame&)>;
  using ErrorHandler = std::function<void(const ErrorFrameInfo&, const CanFrame&)>;
  using StateHandler = std::function<void(BusState)>;

  virtual ~CanBus() = default;

  // "vcan0", "udp:20000", "mem0/1": for logs and candump lines.
  virtual const std::string& name() const = 0;
  // Queues one frame for transmission. False (and counted) when the frame is
  // invalid, the bus is off, or the transport's queue is full.
  virtual bool Send(const CanFrame& frame) = 0;
  // Asks the controller to restart after bus-off. Returns false when the
  // transport cannot (e.g. no permission); the state changes when the
  // controller reports the restart.
  virtual bool Restart() = 0;
  // Receive filters (applied in the kernel for SocketCAN, in software elsewhere).
  virtual void SetFilters(std::vector<CanFilter> filters) { filters_ = std::move(filters); }

  void OnFrame(FrameHandler h) { on_frame_ = std::move(h); }
  void OnError(ErrorHandler h) { on_error_ = std::move(h); }
  void OnStateChange(StateHandler h) { on_state_ = std::move(h); }

  BusState state() const { return state_; }
  const BusStats& stats() const { return stats_; }

  // For transports and wrappers: hands a received frame (data or error) to
  // the filters, the counters, the state tracking and the callbacks.
  void DeliverReceived(const CanFrame& frame);

 protected:
  bool PassesFilters(const CanFrame& f) const;
  void SetState(BusState s);
  // Checks a frame before sending: valid, bus not off. Counts refusals.
  bool AdmitForSend(const CanFrame& f);

  std::vector<CanFilter> filters_;
  BusStats stats_;

 private:
  FrameHandler on_frame_;
  ErrorHandler on_error_;
  StateHandler on_state_;
  BusState state_ = BusState::kErrorActive;
};

}  // namespace verge::can
