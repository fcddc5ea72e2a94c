#include "can/fault_bus.h"

namespace verge::can {

FaultInjectingBus::FaultInjectingBus(EventLoop& loop, std::unique_ptr<CanBus> inner, uint64_t seed)
    : loop_(loop), inner_(std::move(inner)), name_("fault(" + inner_->name() + ")"), rng_(seed) {
  inner_->OnFrame([this](const CanFrame& f) {
    if (rx_drop_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < rx_drop_) {
      ++dropped_;
      return;
    }
    DeliverReceived(f);
  });
  inner_->OnError([this](const ErrorFrameInfo&, const CanFrame& f) { DeliverReceived(f); });
}

FaultInjectingBus::~FaultInjectingBus() {
  *alive_ = false;
  if (restart_timer_) loop_.Cancel(restart_timer_);
  inner_->OnFrame(nullptr);
  inner_->OnError(nullptr);
}

bool FaultInjectingBus::Send(const CanFrame& frame) {
  if (!AdmitForSend(frame)) return false;
  if (tx_drop_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < tx_drop_) {
    ++dropped_;
    ++stats_.tx_frames;  // the controller sent it; the bus lost it
    return true;
  }
  if (!inner_->Send(frame)) {
    ++stats_.tx_refused;
    return false;
  }
  ++stats_.tx_frames;
  return true;
}

bool FaultInjectingBus::Restart() {
  if (state() != BusState::kBusOff || restart_timer_) return true;
  std::weak_ptr<bool> alive = alive_;
  restart_timer_ = loop_.CallAfter(restart_delay_s_, [this, alive] {
    if (alive.expired()) return;
    restart_timer_ = 0;
    DeliverReceived(MakeRestartedErrorFrame());
  });
  return true;
}

void FaultInjectingBus::InjectState(BusState s, uint8_t tec, uint8_t rec) {
  DeliverReceived(MakeStateErrorFrame(s, tec, rec));
}

void FaultInjectingBus::InjectReceived(const CanFrame& f) { DeliverReceived(f); }

}  // namespace verge::can
