// A CiA 402 drive as a CANopen slave node: NMT slave, SDO server, RPDO1,
// TPDO1/TPDO2, SYNC consumer, heartbeat producer (0x1017) and consumer
// (0x1016), EMCY producer, the power state machine and profile position
// mode, with the motion of verge::DriveModel (src/sim/drive_model.h) on the
// event loop's clock. One emulator per axis; each needs its own bus port.
// Library verge_emulator: the real axis client (verge_can) does not link it.
//
// Controller loss (CiA 301 / 402): when the controller's heartbeat is not
// seen within 0x1016's consumer time (the consumer arms on the first
// heartbeat or on NMT start), the drive sends EMCY 0x8130, applies 0x6007
// (0 none, 1 fault, 2 disable voltage, 3 quick stop — the default) and then
// 0x1029:1 (0 pre-operational, 1 no change, 2 stopped). Leaving NMT
// OPERATIONAL while the drive is enabled applies 0x6007 too. Every path out
// of OPERATION ENABLED decelerates the motor to standstill: a dead
// controller never leaves it running.
//
// Software position limits (0x607D) are enforced here as well: a set-point
// outside them is clamped to the limit and statusword bit 11 is set.
#pragma once

#include <memory>

#include "can/axis_config.h"
#include "emulator/emulated_drive.h"
#include "can/can_bus.h"
#include "can/canopen.h"
#include "can/cia402.h"
#include "can/object_dictionary.h"
#include "can/pdo.h"
#include "can/sdo.h"
#include "common/event_loop.h"
#include "sim/drive_model.h"

namespace verge::can {

struct EmulatorCounters {
  uint64_t malformed = 0, rpdo = 0, tpdo = 0, sync = 0, nmt = 0, controller_losses = 0, emcy = 0, setpoints = 0;
};

class DriveEmulator {
 public:
  // Powers on at once: the boot-up message follows after `boot_delay_s`.
  DriveEmulator(EventLoop& loop, CanBus& bus, const EmulatedAxis& axis, uint64_t seed = 1, double boot_delay_s = 0.02);
  ~DriveEmulator();
  DriveEmulator(const DriveEmulator&) = delete;
  DriveEmulator& operator=(const DriveEmulator&) = delete;

  // Power cycle (tests: a node that does not boot stays powered off).
  void PowerOff();
  void PowerOn();
  // A drive fault (e.g. 0x2310 over-current): fault reaction, FAULT, EMCY.
  void InjectFault(uint16_t error_code);

  cia402::State state() const { return state_; }
  co::NmtState nmt_state() const { return nmt_; }
  uint16_t statusword() const { return statusword_; }
  double position_deg() const;
  double velocity_deg_s() const;
  bool powered() const { return powered_; }
  const DriveModel& model() const { return model_; }
  // The simulator's rig sets the transmission gain per trial (DriveModel::SetTransmissionGain).
  DriveModel& model() { return model_; }
  ObjectDictionary& od() { return od_; }
  const EmulatorCounters& counters() const { return counters_; }
  const SdoCounters& sdo_counters() const { return sdo_.counters(); }
  uint8_t node_id() const { return node_; }

 private:
  void BuildDictionary();
  void OnFrame(const CanFrame& f);
  void OnNmt(const CanFrame& f);
  void EnterNmt(co::NmtState s);
  void Boot(bool reset_application);
  void SendHeartbeat();
  void ScheduleHeartbeat();
  void ArmConsumer();
  void OnControllerLost();
  void ApplyAbortConnectionOption();
  void ProcessControlword();
  void OnSetPoint(uint16_t cw);
  void StartQuickStop();
  void StopMotion(double decel_deg_s2);
  void EnterFault(uint16_t code);
  void SendEmcy(uint16_t code);
  void Update();  // recompute the statusword, send event PDOs, schedule the next change
  void SendTpdo(int n);
  void ScheduleEventTimer(int n);
  double DegPerCount() const { return 1.0 / axis_.counts_per_degree; }
  double Decel(uint16_t index) const;
  bool Send(const CanFrame& f);

  EventLoop& loop_;
  CanBus& bus_;
  AxisConfig axis_;
  EmulatedDrive drive_;
  uint8_t node_;
  double boot_delay_s_;
  ObjectDictionary od_;
  SdoServer sdo_;
  DriveModel model_;
  bool powered_ = false;
  co::NmtState nmt_ = co::NmtState::kBootUp;
  cia402::State state_ = cia402::State::kNotReadyToSwitchOn;
  uint16_t statusword_ = 0;
  uint16_t prev_cw_ = 0;
  bool setpoint_ack_ = false, limit_active_ = false, halted_ = false, homing_attained_ = false;
  bool in_pdo_ = false;
  double commanded_deg_ = 0.0;
  int sync_count_[2] = {0, 0};
  double last_tpdo1_s_ = -1e9;
  EventLoop::TimerId boot_timer_ = 0, hb_timer_ = 0, consumer_timer_ = 0, update_timer_ = 0,
                     event_timer_[2] = {0, 0}, inhibit_timer_ = 0;
  EmulatorCounters counters_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace verge::can
