// A CanBus wrapper that injects faults for tests: lost frames (either
// direction), controller states announced by real-format error frames
// (error-warning, error-passive, bus-off — while off it refuses to send,
// like a controller off the bus), restart (CAN_ERR_RESTARTED) and arbitrary
// received frames. The state changes run through the same error-frame
// decoding as SocketCAN, so the layers above see what a real driver reports.
#pragma once

#include <memory>
#include <random>

#include "can/can_bus.h"
#include "common/event_loop.h"

namespace verge::can {

class FaultInjectingBus final : public CanBus {
 public:
  FaultInjectingBus(EventLoop& loop, std::unique_ptr<CanBus> inner, uint64_t seed = 1);
  ~FaultInjectingBus() override;

  const std::string& name() const override { return name_; }
  bool Send(const CanFrame& frame) override;
  // Restart after bus-off: after `restart_delay_s` the wrapper reports
  // CAN_ERR_RESTARTED (like the kernel with restart-ms).
  bool Restart() override;

  void set_tx_drop_probability(double p) { tx_drop_ = p; }
  void set_rx_drop_probability(double p) { rx_drop_ = p; }
  void set_restart_delay_s(double s) { restart_delay_s_ = s; }
  // Announces a controller state with its error frame (delivered at once).
  void InjectState(BusState s, uint8_t tec = 0, uint8_t rec = 0);
  // Delivers `f` as if received from the bus (garbage, error frames).
  void InjectReceived(const CanFrame& f);

  CanBus& inner() { return *inner_; }
  uint64_t dropped() const { return dropped_; }

 private:
  EventLoop& loop_;
  std::unique_ptr<CanBus> inner_;
  std::string name_;
  std::mt19937_64 rng_;
  double tx_drop_ = 0, rx_drop_ = 0, restart_delay_s_ = 0.01;
  uint64_t dropped_ = 0;
  EventLoop::TimerId restart_timer_ = 0;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace verge::can
