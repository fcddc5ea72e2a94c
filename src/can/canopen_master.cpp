#include "can/canopen_master.h"

#include "common/log.h"

namespace verge::can {

using namespace co;

CanOpenMaster::CanOpenMaster(EventLoop& loop, CanBus& bus, MasterConfig config)
    : loop_(loop), bus_(bus), config_(config) {
  bus_.OnFrame([this](const CanFrame& f) { Dispatch(f); });
  bus_.OnStateChange([this](BusState s) { HandleBusState(s); });
  StartHeartbeat();
  StartSync();
}

CanOpenMaster::~CanOpenMaster() {
  *alive_ = false;
  bus_.OnFrame(nullptr);
  bus_.OnStateChange(nullptr);
  for (auto id : {hb_timer_, sync_timer_, restart_timer_}) {
    if (id) loop_.Cancel(id);
  }
  for (auto& [_, w] : nodes_) {
    if (w.timer) loop_.Cancel(w.timer);
  }
}

bool CanOpenMaster::SendNmt(NmtCommand cmd, uint8_t node_id) {
  log::Get("canopen")->debug("NMT {} -> node {}", ToString(cmd), node_id);
  return bus_.Send(CanFrame::Make(kNmt, {static_cast<uint8_t>(cmd), node_id}));
}

void CanOpenMaster::ScheduleHeartbeat() {
  std::weak_ptr<bool> alive = alive_;
  hb_timer_ = loop_.CallAfter(config_.heartbeat_period_s, [this, alive] {
    if (alive.expired()) return;
    bus_.Send(CanFrame::Make(kHeartbeat + config_.node_id, {static_cast<uint8_t>(NmtState::kOperational)}));
    ScheduleHeartbeat();
  });
}

void CanOpenMaster::StartHeartbeat() {
  if (hb_timer_ || config_.heartbeat_period_s <= 0) return;
  bus_.Send(CanFrame::Make(kHeartbeat + config_.node_id, {static_cast<uint8_t>(NmtState::kOperational)}));
  ScheduleHeartbeat();
}

void CanOpenMaster::StopHeartbeat() {
  if (hb_timer_) loop_.Cancel(hb_timer_);
  hb_timer_ = 0;
}

void CanOpenMaster::ScheduleSync() {
  std::weak_ptr<bool> alive = alive_;
  sync_timer_ = loop_.CallAfter(config_.sync_period_s, [this, alive] {
    if (alive.expired()) return;
    if (bus_.Send(CanFrame::Make(kSync, {}))) ++counters_.sync_sent;
    ScheduleSync();
  });
}

void CanOpenMaster::StartSync() {
  if (sync_timer_ || config_.sync_period_s <= 0) return;
  ScheduleSync();
}

void CanOpenMaster::StopSync() {
  if (sync_timer_) loop_.Cancel(sync_timer_);
  sync_timer_ = 0;
}

void CanOpenMaster::Subscribe(uint32_t cob_id, FrameHandler h) { subs_[cob_id] = std::move(h); }
void CanOpenMaster::Unsubscribe(uint32_t cob_id) { subs_.erase(cob_id); }

void CanOpenMaster::WatchNode(uint8_t node_id, double timeout_s, std::function<void(NmtState)> on_state,
                              std::function<void()> on_lost) {
  Watched& w = nodes_[node_id];
  w.timeout_s = timeout_s;
  w.on_state = std::move(on_state);
  w.on_lost = std::move(on_lost);
  w.lost = false;
  ArmConsumer(node_id);  // the window starts now: a node that never answers is lost too
}

void CanOpenMaster::ArmConsumer(uint8_t node) {
  Watched& w = nodes_[node];
  if (w.timer) loop_.Cancel(w.timer);
  w.timer = 0;
  if (w.timeout_s <= 0) return;
  std::weak_ptr<bool> alive = alive_;
  w.timer = loop_.CallAfter(w.timeout_s, [this, alive, node] {
    if (alive.expired()) return;
    Watched& ww = nodes_[node];
    ww.timer = 0;
    ww.lost = true;
    log::Get("canopen")->warn("node {}: heartbeat lost (none for {} s)", node, ww.timeout_s);
    if (ww.on_lost) ww.on_lost();
  });
}

std::optional<NmtState> CanOpenMaster::node_state(uint8_t node_id) const {
  auto it = nodes_.find(node_id);
  return it == nodes_.end() ? std::nullopt : it->second.state;
}

void CanOpenMaster::OnEmcy(uint8_t node_id, std::function<void(const EmcyMessage&)> h) {
  nodes_[node_id].on_emcy = std::move(h);
}

SdoClient& CanOpenMaster::sdo(uint8_t node_id) {
  auto& c = sdo_[node_id];
  if (!c) {
    c = std::make_unique<SdoClient>(loop_, [this](const CanFrame& f) { return bus_.Send(f); }, node_id,
                                    config_.sdo_timeout_s);
  }
  return *c;
}

void CanOpenMaster::OnHeartbeat(uint8_t node, const CanFrame& f) {
  auto lg = log::Get("canopen");
  auto it = nodes_.find(node);
  if (f.dlc != 1) {
    ++counters_.malformed;
    lg->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug, "heartbeat of node {} with DLC {} (expected 1) ignored", node, f.dlc);
    return;
  }
  const uint8_t s = f.data[0] & 0x7F;
  if (s != 0x00 && s != 0x04 && s != 0x05 && s != 0x7F) {
    ++counters_.malformed;
    lg->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug, "heartbeat of node {} with unknown state 0x{:02X} ignored", node, s);
    return;
  }
  ++counters_.heartbeats;
  if (it == nodes_.end()) {
    // A node nobody configured: remember its state for tools (verge can).
    nodes_[node].state = static_cast<NmtState>(s);
    return;
  }
  Watched& w = it->second;
  w.state = static_cast<NmtState>(s);
  if (w.lost) {
    lg->info("node {}: heartbeat back ({})", node, ToString(*w.state));
    w.lost = false;
  }
  ArmConsumer(node);
  if (w.on_state) w.on_state(*w.state);
}

void CanOpenMaster::Dispatch(const CanFrame& f) {
  auto lg = log::Get("canopen");
  if (f.extended || f.rtr) {
    ++counters_.unknown_cob_id;
    lg->debug("ignoring {} frame {}", f.rtr ? "remote" : "extended", ToCandumpCompact(f));
    return;
  }
  if (auto it = subs_.find(f.id); it != subs_.end()) {
    it->second(f);
    return;
  }
  const uint32_t fn = f.id & 0x780;
  const uint8_t node = f.id & 0x7F;
  if (fn == kHeartbeat && node != 0) {
    OnHeartbeat(node, f);
    return;
  }
  if (fn == kSdoTx && node != 0) {
    if (auto it = sdo_.find(node); it != sdo_.end()) {
      it->second->HandleFrame(f);
      return;
    }
  }
  if (fn == kEmcyBase && node != 0) {
    auto it = nodes_.find(node);
    if (f.dlc != 8) {
      ++counters_.malformed;
      lg->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug, "EMCY of node {} with DLC {} (expected 8) ignored", node, f.dlc);
      return;
    }
    ++counters_.emcy;
    EmcyMessage m;
    m.node_id = node;
    m.error_code = GetU16(f.data.data());
    m.error_register = f.data[2];
    std::copy(f.data.begin() + 3, f.data.end(), m.vendor.begin());
    lg->log(it != nodes_.end() ? spdlog::level::warn : spdlog::level::debug, "EMCY node {}: error code 0x{:04X}, register 0x{:02X}", node, m.error_code, m.error_register);
    if (it != nodes_.end() && it->second.on_emcy) it->second.on_emcy(m);
    return;
  }
  if (f.id == kSync || f.id == kNmt) return;  // another master's traffic
  ++counters_.unknown_cob_id;
  lg->debug("frame with unknown COB-ID 0x{:03X} ignored", f.id);
}

void CanOpenMaster::HandleBusState(BusState s) {
  if (s == BusState::kBusOff && config_.restart_delay_s > 0 && !restart_timer_) {
    std::weak_ptr<bool> alive = alive_;
    restart_timer_ = loop_.CallAfter(config_.restart_delay_s, [this, alive] {
      if (alive.expired()) return;
      restart_timer_ = 0;
      log::Get("canopen")->warn("{}: restarting after bus-off", bus_.name());
      bus_.Restart();
    });
  }
  for (auto& l : bus_listeners_) l(s);
}

}  // namespace verge::can
