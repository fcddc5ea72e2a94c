// SocketCAN raw transport (any canN / vcanN) on an EventLoop: a non-blocking
// CAN_RAW socket with every error class enabled (CAN_RAW_ERR_FILTER), so
// that the controller's error frames reach DecodeErrorFrame() and the bus
// state (bus-off included). Receive filters go to the kernel (CAN_RAW_FILTER).
// Restart() asks the kernel to restart the controller (IFLA_CAN_RESTART;
// needs CAP_NET_ADMIN); with restart-ms set on the interface the kernel
// restarts by itself and the CAN_ERR_RESTARTED frame brings the state back.
#pragma once

#include <string>

#include "can/can_bus.h"
#include "can/can_frame.h"
#include "common/event_loop.h"

struct can_frame;

namespace verge::can {

class SocketCanBus final : public CanBus {
 public:
  // Throws InputError naming the interface when it does not exist, and
  // std::runtime_error when the kernel has no CAN (socket(PF_CAN) fails).
  SocketCanBus(EventLoop& loop, const std::string& ifname);
  ~SocketCanBus() override;

  const std::string& name() const override { return ifname_; }
  bool Send(const CanFrame& frame) override;
  bool Restart() override;
  void SetFilters(std::vector<CanFilter> filters) override;
  int fd() const { return fd_; }

  // The conversions between the kernel's struct can_frame and CanFrame.
  static CanFrame FromKernel(const struct can_frame& cf);
  static void ToKernel(const CanFrame& f, struct can_frame* cf);

 private:
  void OnReadable();
  bool WarnWorthyTx(int err);

  EventLoop& loop_;
  std::string ifname_;
  int fd_ = -1;
};

}  // namespace verge::can
