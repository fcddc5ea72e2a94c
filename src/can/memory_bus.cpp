#include "can/memory_bus.h"

#include <algorithm>

namespace verge::can {

class MemoryBusHub::Port final : public CanBus {
 public:
  Port(MemoryBusHub* hub, int index) : hub_(hub), name_(hub->name_ + "/" + std::to_string(index)) {
    hub_->ports_.push_back(this);
  }
  ~Port() override {
    if (*alive_) {
      auto& p = hub_->ports_;
      p.erase(std::remove(p.begin(), p.end(), this), p.end());
    }
    *port_alive_ = false;
  }
  const std::string& name() const override { return name_; }
  bool Send(const CanFrame& frame) override {
    if (!AdmitForSend(frame)) return false;
    if (!*alive_) {
      ++stats_.tx_refused;
      return false;
    }
    ++stats_.tx_frames;
    hub_->Transmit(this, frame);
    return true;
  }
  bool Restart() override { return true; }  // an ideal bus never goes bus-off by itself

  MemoryBusHub* hub_;
  std::string name_;
  std::shared_ptr<bool> alive_;
  std::shared_ptr<bool> port_alive_ = std::make_shared<bool>(true);
};

MemoryBusHub::MemoryBusHub(EventLoop& loop, uint32_t bitrate_bps, std::string name)
    : loop_(loop), bitrate_bps_(bitrate_bps), name_(std::move(name)), alive_(std::make_shared<bool>(true)) {}

MemoryBusHub::~MemoryBusHub() { *alive_ = false; }

std::unique_ptr<CanBus> MemoryBusHub::Connect() {
  auto port = std::make_unique<Port>(this, next_port_++);
  port->alive_ = alive_;
  return port;
}

int MemoryBusHub::FrameBits(const CanFrame& f) {
  // SOF + arbitration + control + data + CRC + delimiters + EOF + IFS,
  // plus one stuff bit per four bits of the stuffed region (worst case).
  const int data_bits = f.rtr ? 0 : 8 * f.dlc;
  const int stuffed = (f.extended ? 54 : 34) + data_bits;
  return stuffed + (stuffed - 1) / 4 + 13;
}

void MemoryBusHub::Transmit(Port* from, const CanFrame& frame) {
  double deliver_at = loop_.Now();
  if (bitrate_bps_ > 0) {
    const double start = std::max(loop_.Now(), bus_free_at_s_);
    deliver_at = start + FrameBits(frame) / static_cast<double>(bitrate_bps_);
    bus_free_at_s_ = deliver_at;
  }
  // Snapshot the receivers now; each delivery checks its port still exists.
  for (Port* p : ports_) {
    if (p == from) continue;
    std::weak_ptr<bool> alive = p->port_alive_;
    loop_.CallAt(deliver_at, [p, alive, frame, loop = &loop_] {
      auto a = alive.lock();
      if (!a || !*a) return;
      CanFrame rx = frame;
      rx.timestamp_s = loop->Now();
      p->DeliverReceived(rx);
    });
  }
}

}  // namespace verge::can
