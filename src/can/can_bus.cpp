#include "can/can_bus.h"

#include "common/log.h"

namespace verge::can {

bool CanBus::PassesFilters(const CanFrame& f) const {
  if (filters_.empty()) return true;
  for (const auto& flt : filters_) {
    if (flt.Matches(f)) return true;
  }
  return false;
}

void CanBus::SetState(BusState s) {
  if (s == state_) return;
  const BusState old = state_;
  state_ = s;
  if (s == BusState::kBusOff) ++stats_.bus_off_events;
  if (old == BusState::kBusOff) ++stats_.restarts;
  auto lg = log::Get("can");
  if (s == BusState::kErrorActive) {
    lg->info("{}: bus state {} -> {}", name(), ToString(old), ToString(s));
  } else {
    lg->warn("{}: bus state {} -> {}", name(), ToString(old), ToString(s));
  }
  if (on_state_) on_state_(s);
}

bool CanBus::AdmitForSend(const CanFrame& f) {
  const std::string problem = f.error ? "error frames cannot be sent" : ValidateFrame(f);
  if (!problem.empty()) {
    ++stats_.tx_refused;
    log::Get("can")->warn("{}: refusing to send frame {}: {}", name(), ToCandumpCompact(f), problem);
    return false;
  }
  if (state_ == BusState::kBusOff) {
    ++stats_.tx_refused;
    return false;
  }
  return true;
}

void CanBus::DeliverReceived(const CanFrame& frame) {
  if (frame.error) {
    ++stats_.error_frames;
    const ErrorFrameInfo info = DecodeErrorFrame(frame);
    log::Get("can")->debug("{}: error frame: {}", name(), info.description);
    if (info.state) SetState(*info.state);
    if (on_error_) on_error_(info, frame);
    return;
  }
  if (!ValidateFrame(frame).empty()) {
    ++stats_.rx_malformed;
    return;
  }
  if (!PassesFilters(frame)) {
    ++stats_.rx_filtered;
    return;
  }
  ++stats_.rx_frames;
  if (on_frame_) on_frame_(frame);
}

}  // namespace verge::can
