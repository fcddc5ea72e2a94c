// Chooses a transport from a spec string (configuration, --bus flags):
//   socketcan:<ifname>                 e.g. socketcan:vcan0, socketcan:can0
//   udp:<host>:<local>:<remote>        e.g. udp:127.0.0.1:20000:20001
//   udp:<host>:<port>                  = udp:<host>:<port>:<port+1>
//   udp:<host>:<local>:<remote>,monitor=<port>   and a copy of every frame sent to <port>
//   udp-monitor:<host>:<port>          listen-only on a monitor port (udp_bus.h)
// (the in-memory bus has no spec: it lives in one process, see memory_bus.h).
// Throws InputError naming the spec when it is malformed.
#pragma once

#include <memory>
#include <string>

#include "can/can_bus.h"
#include "common/event_loop.h"

namespace verge::can {

std::unique_ptr<CanBus> MakeBus(EventLoop& loop, const std::string& spec);

// Forwards every frame received on one bus to the other, both ways (a
// gateway: e.g. emulated drives on an in-memory bus reached over UDP).
class BusBridge {
 public:
  BusBridge(CanBus& a, CanBus& b);
  ~BusBridge();
  uint64_t forwarded() const { return forwarded_; }

 private:
  CanBus& a_;
  CanBus& b_;
  uint64_t forwarded_ = 0;
};

}  // namespace verge::can
