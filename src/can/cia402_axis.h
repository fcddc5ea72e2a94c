// The CiA 402 axis client: verge::HeadAxis on a drive reached through a
// CanOpenMaster. Angles in degrees at the API, counts on the wire
// (AxisConfig::counts_per_degree).
//
// Boot(): NMT reset node, wait for the boot-up message (failure names the
// node id), check 0x1000 is a CiA 402 drive, write the axis configuration by
// SDO (heartbeat times, 0x1029/0x6007/0x605A, limits, profile, PDO mapping
// with the default of pdo.h, mode 1), home or accept the absolute encoder,
// then NMT start. Enable(): fault reset if needed, shutdown, switch on,
// enable operation, driven by RPDO1 and confirmed by TPDO1. MoveTo(): the
// set-point handshake (bit 4 new set-point -> bit 12 acknowledge -> bit 4
// cleared), after the client has checked the software limits itself.
//
// Blocking calls drive the event loop with RunUntil() and a timeout; they
// must not be called from inside a loop callback.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "can/axis_config.h"
#include "can/canopen_master.h"
#include "can/cia402.h"
#include "head/head_axis.h"

namespace verge::can {

struct AxisCounters {
  uint64_t tpdo = 0, malformed_pdo = 0, emcy = 0, setpoints = 0;
};

class Cia402Axis final : public HeadAxis {
 public:
  Cia402Axis(CanOpenMaster& master, AxisConfig config);
  ~Cia402Axis() override;

  // Configures and starts the node; kTimeout (with fault() naming the node
  // id) when it does not boot within config.boot_timeout_s.
  AxisResult Boot() override;
  bool booted() const { return booted_; }

  const std::string& name() const override { return config_.name; }
  AxisResult Enable(double timeout_s) override;
  AxisResult Recover(double timeout_s) override;
  AxisResult Disable(double timeout_s) override;
  AxisResult MoveTo(double angle_deg, bool relative, double timeout_s) override;
  AxisResult WaitTargetReached(double timeout_s) override;
  void OnTargetReached(std::function<void()> callback) override { on_reached_ = std::move(callback); }
  bool target_reached() const override { return target_reached_; }
  double actual_position_deg() const override { return config_.ToDegrees(position_counts_); }
  std::optional<AxisFault> fault() const override { return fault_; }
  AxisState state() const override;

  // Beyond HeadAxis: halt (bit 8), quick stop (controlword 0x02), fault reset.
  AxisResult Halt(bool on, double timeout_s);
  AxisResult QuickStop(double timeout_s);
  AxisResult FaultReset(double timeout_s);

  cia402::State drive_state() const { return cia402::DecodeState(statusword_); }
  uint16_t statusword() const { return statusword_; }
  double target_deg() const { return config_.ToDegrees(target_counts_); }
  double velocity_deg_s() const { return config_.ToDegrees(velocity_counts_); }
  const AxisConfig& config() const { return config_; }
  const AxisCounters& counters() const { return counters_; }
  SdoClient& sdo() { return master_.sdo(config_.node_id); }
  // Clock time of the last set-point sent and of its acknowledge (benchmarks).
  double last_setpoint_sent_s() const override { return setpoint_sent_s_; }
  double last_setpoint_ack_s() const { return setpoint_ack_s_; }

 private:
  AxisResult Configure();
  bool SendRpdo();
  bool WaitFor(const std::function<bool()>& cond, double timeout_s);
  AxisResult Command(uint16_t cw, cia402::State want, double timeout_s);
  AxisResult CheckUsable() const;
  void OnTpdo1(const CanFrame& f);
  void OnTpdo2(const CanFrame& f);
  // Counts TPDO `name` as received when it has `dlc` bytes at least; as
  // malformed (logged, returns false) when shorter.
  bool CountTpdo(const CanFrame& f, const char* name, uint8_t dlc);
  void SetFault(uint16_t code, std::string message);
  void WatchHeartbeat(double timeout_s);

  CanOpenMaster& master_;
  AxisConfig config_;
  bool booted_ = false, bootup_seen_ = false, heartbeat_lost_ = false, bus_off_ = false;
  bool status_seen_ = false, awaiting_ack_ = false, move_active_ = false;
  uint16_t statusword_ = 0;
  uint16_t controlword_ = 0;
  int32_t target_counts_ = 0, position_counts_ = 0, velocity_counts_ = 0;
  bool target_reached_ = true;
  std::function<void()> on_reached_;
  std::optional<AxisFault> fault_;
  double setpoint_sent_s_ = 0, setpoint_ack_s_ = 0;
  AxisCounters counters_;
};

}  // namespace verge::can
