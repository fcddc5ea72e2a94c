// The CANopen master (NMT master, SYNC producer, heartbeat producer and
// consumer, EMCY consumer, SDO clients) of one bus. It owns the bus'
// receive callback and dispatches frames by COB-ID to what subscribed; the
// CiA 402 axis clients of the bus share it.
//
// Frames nobody subscribed to are counted as unknown; frames of a known
// service with the wrong length are counted as malformed and logged; none of
// them is fatal. After bus-off the master asks the transport to restart
// after `restart_delay_s` (0: never) and reports the bus state to listeners.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "can/can_bus.h"
#include "can/canopen.h"
#include "can/sdo.h"
#include "common/event_loop.h"

namespace verge::can {

struct MasterConfig {
  uint8_t node_id = 1;               // the controller's own node id (its heartbeat COB-ID 0x700+id)
  double heartbeat_period_s = 0.05;  // 0x1017 of the controller
  double sync_period_s = 0.01;       // 0x1006; 0 = no SYNC
  double restart_delay_s = 0.1;      // bus-off recovery; 0 = manual
  double sdo_timeout_s = 0.5;
};

struct MasterCounters {
  uint64_t unknown_cob_id = 0, malformed = 0, emcy = 0, heartbeats = 0, sync_sent = 0;
};

struct EmcyMessage {
  uint8_t node_id = 0;
  uint16_t error_code = 0;
  uint8_t error_register = 0;
  std::array<uint8_t, 5> vendor{};
};

class CanOpenMaster {
 public:
  using FrameHandler = std::function<void(const CanFrame&)>;

  CanOpenMaster(EventLoop& loop, CanBus& bus, MasterConfig config = {});
  ~CanOpenMaster();
  CanOpenMaster(const CanOpenMaster&) = delete;
  CanOpenMaster& operator=(const CanOpenMaster&) = delete;

  EventLoop& loop() { return loop_; }
  CanBus& bus() { return bus_; }
  const MasterConfig& config() const { return config_; }
  bool Send(const CanFrame& f) { return bus_.Send(f); }

  // NMT: node 0 addresses all nodes.
  bool SendNmt(co::NmtCommand cmd, uint8_t node_id);
  // The controller's heartbeat and SYNC; both start with the master. Stopping
  // the heartbeat simulates a dead controller (tests).
  void StartHeartbeat();
  void StopHeartbeat();
  void StartSync();
  void StopSync();

  // Raw subscription of one COB-ID (PDOs); one handler per COB-ID.
  void Subscribe(uint32_t cob_id, FrameHandler h);
  void Unsubscribe(uint32_t cob_id);

  // Heartbeat consumer for `node_id` (time 0: only track state). `on_state`
  // gets every heartbeat's state (boot-up included), `on_lost` fires once
  // when none arrived for `timeout_s` (counted from this call, then from
  // each heartbeat).
  void WatchNode(uint8_t node_id, double timeout_s, std::function<void(co::NmtState)> on_state,
                 std::function<void()> on_lost);
  std::optional<co::NmtState> node_state(uint8_t node_id) const;
  void OnEmcy(uint8_t node_id, std::function<void(const EmcyMessage&)> h);
  void OnBusState(std::function<void(BusState)> h) { bus_listeners_.push_back(std::move(h)); }

  SdoClient& sdo(uint8_t node_id);
  const MasterCounters& counters() const { return counters_; }

 private:
  struct Watched {
    double timeout_s = 0;
    std::optional<co::NmtState> state;
    bool lost = false;
    EventLoop::TimerId timer = 0;
    std::function<void(co::NmtState)> on_state;
    std::function<void()> on_lost;
    std::function<void(const EmcyMessage&)> on_emcy;
  };
  void Dispatch(const CanFrame& f);
  void OnHeartbeat(uint8_t node, const CanFrame& f);
  void ArmConsumer(uint8_t node);
  void ScheduleHeartbeat();
  void ScheduleSync();
  void HandleBusState(BusState s);

  EventLoop& loop_;
  CanBus& bus_;
  MasterConfig config_;
  std::map<uint32_t, FrameHandler> subs_;
  std::map<uint8_t, Watched> nodes_;
  std::map<uint8_t, std::unique_ptr<SdoClient>> sdo_;
  std::vector<std::function<void(BusState)>> bus_listeners_;
  EventLoop::TimerId hb_timer_ = 0, sync_timer_ = 0, restart_timer_ = 0;
  MasterCounters counters_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace verge::can
