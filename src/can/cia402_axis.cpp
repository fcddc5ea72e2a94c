#include "can/cia402_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "can/pdo.h"
#include "common/log.h"

namespace verge::can {

using namespace co;
using cia402::State;

namespace {
std::string NodeName(const AxisConfig& c) {
  char b[64];
  std::snprintf(b, sizeof b, "node %u (0x%02X, %s)", c.node_id, c.node_id, c.name.c_str());
  return b;
}
std::vector<uint8_t> U8(uint8_t v) { return {v}; }
std::vector<uint8_t> U16(uint16_t v) { return {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8)}; }
std::vector<uint8_t> U32(uint32_t v) {
  std::vector<uint8_t> d(4);
  PutU32(d.data(), v);
  return d;
}
}  // namespace

Cia402Axis::Cia402Axis(CanOpenMaster& master, AxisConfig config) : master_(master), config_(std::move(config)) {
  const uint8_t id = config_.node_id;
  WatchHeartbeat(0);  // state only until the boot has set the drive's 0x1017
  master_.OnEmcy(id, [this](const EmcyMessage& m) {
    ++counters_.emcy;
    if (m.error_code == kEmcyNoError) return;  // error reset
    if ((m.error_code & 0xFF00) == 0x8200) {
      // Protocol errors (e.g. 0x8210, a PDO of the wrong length): the drive
      // dropped one message and carries on; a warning, not a fault.
      log::Get("axis")->warn("{}: EMCY 0x{:04X} (protocol error) reported", NodeName(config_), m.error_code);
      return;
    }
    char b[32];
    std::snprintf(b, sizeof b, "EMCY 0x%04X", m.error_code);
    SetFault(m.error_code, NodeName(config_) + ": " + b);
  });
  master_.Subscribe(kTpdo1 + id, [this](const CanFrame& f) { OnTpdo1(f); });
  master_.Subscribe(kTpdo2 + id, [this](const CanFrame& f) { OnTpdo2(f); });
  master_.OnBusState([this](BusState s) {
    if (s == BusState::kBusOff) {
      bus_off_ = true;
      SetFault(0, NodeName(config_) + ": bus " + master_.bus().name() + " is off");
    } else if (bus_off_) {
      bus_off_ = false;
      if (fault_ && fault_->error_code == 0) fault_.reset();
    }
  });
  master_.sdo(id).set_timeout(config_.sdo_timeout_s);
}

Cia402Axis::~Cia402Axis() {
  master_.Unsubscribe(kTpdo1 + config_.node_id);
  master_.Unsubscribe(kTpdo2 + config_.node_id);
  master_.WatchNode(config_.node_id, 0, nullptr, nullptr);
  master_.OnEmcy(config_.node_id, nullptr);
}

void Cia402Axis::WatchHeartbeat(double timeout_s) {
  master_.WatchNode(
      config_.node_id, timeout_s,
      [this](NmtState s) {
        if (s == NmtState::kBootUp) {
          bootup_seen_ = true;
          status_seen_ = false;
        }
      },
      [this] {
        heartbeat_lost_ = true;
        SetFault(kEmcyHeartbeat, NodeName(config_) + ": heartbeat lost (none within " +
                                     std::to_string(config_.controller_consumer_ms) + " ms)");
      });
}

void Cia402Axis::SetFault(uint16_t code, std::string message) {
  if (!fault_ || fault_->error_code == 0) {
    log::Get("axis")->warn("{}", message);
    fault_ = AxisFault{code, std::move(message)};
  }
}

bool Cia402Axis::WaitFor(const std::function<bool()>& cond, double timeout_s) {
  EventLoop& loop = master_.loop();
  return loop.RunUntil(cond, loop.Now() + std::max(0.0, timeout_s));
}

AxisResult Cia402Axis::Boot() {
  booted_ = false;
  bootup_seen_ = false;
  heartbeat_lost_ = false;
  status_seen_ = false;
  fault_.reset();
  if (bus_off_) return AxisResult::kBusError;
  WatchHeartbeat(0);
  master_.SendNmt(NmtCommand::kResetNode, config_.node_id);
  if (!WaitFor([this] { return bootup_seen_; }, config_.boot_timeout_s)) {
    char b[32];
    std::snprintf(b, sizeof b, "%g s", config_.boot_timeout_s);
    fault_ = AxisFault{0, NodeName(config_) + ": no boot-up message within " + b};
    log::Get("axis")->error("{}", fault_->message);
    return AxisResult::kTimeout;
  }
  if (const AxisResult r = Configure(); r != AxisResult::kOk) return r;
  WatchHeartbeat(config_.controller_consumer_ms / 1000.0);
  master_.SendNmt(NmtCommand::kStart, config_.node_id);
  if (!WaitFor([this] { return status_seen_; }, config_.boot_timeout_s)) {
    fault_ = AxisFault{0, NodeName(config_) + ": no TPDO1 after NMT start"};
    return AxisResult::kTimeout;
  }
  target_counts_ = position_counts_;
  booted_ = true;
  log::Get("axis")->info("{}: booted at {} deg", NodeName(config_), actual_position_deg());
  return AxisResult::kOk;
}

AxisResult Cia402Axis::Configure() {
  SdoClient& sdo = master_.sdo(config_.node_id);
  std::string error;
  bool timed_out = false;
  auto w = [&](uint16_t index, uint8_t sub, std::vector<uint8_t> data) {
    if (!error.empty()) return false;
    const SdoResult r = sdo.Write(index, sub, std::move(data));
    if (!r.ok()) {
      error = r.error;
      timed_out = r.abort_code == kAbortTimeout;
    }
    return r.ok();
  };
  // A power-on boot-up still in flight when the reset went out looks like the
  // answer to it; the first request may then meet the node mid-reset, so the
  // device type read is tried up to three times.
  SdoResult type = sdo.Read(0x1000, 0);
  for (int attempt = 1; attempt < 3 && type.abort_code == kAbortTimeout && !type.aborted_by_peer; ++attempt) {
    type = sdo.Read(0x1000, 0);
  }
  if (!type.ok()) {
    fault_ = AxisFault{0, NodeName(config_) + ": reading device type: " + type.error};
    return type.abort_code == kAbortTimeout ? AxisResult::kTimeout : AxisResult::kBusError;
  }
  if ((type.AsU32() & 0xFFFF) != 402) {
    char b[64];
    std::snprintf(b, sizeof b, ": device type 0x%08X is not a CiA 402 drive", type.AsU32());
    fault_ = AxisFault{0, NodeName(config_) + b};
    return AxisResult::kFault;
  }
  const uint8_t id = config_.node_id;
  w(0x1017, 0, U16(config_.drive_heartbeat_ms));
  w(0x1016, 1, U32(static_cast<uint32_t>(master_.config().node_id) << 16 | config_.drive_consumer_ms));
  w(0x1029, 1, U8(config_.comm_error_behaviour));
  w(cia402::kAbortConnectionOption, 0, U16(static_cast<uint16_t>(config_.abort_connection_option)));
  w(cia402::kQuickStopOption, 0, U16(static_cast<uint16_t>(config_.quick_stop_option)));
  w(cia402::kSoftwareLimits, 1, U32(static_cast<uint32_t>(config_.ToCounts(config_.min_deg))));
  w(cia402::kSoftwareLimits, 2, U32(static_cast<uint32_t>(config_.ToCounts(config_.max_deg))));
  w(cia402::kProfileVelocity, 0, U32(config_.ToCountRate(config_.profile_velocity_deg_s)));
  w(cia402::kProfileAcceleration, 0, U32(config_.ToCountRate(config_.profile_acceleration_deg_s2)));
  w(cia402::kProfileDeceleration, 0, U32(config_.ToCountRate(config_.profile_deceleration_deg_s2)));
  w(cia402::kQuickStopDeceleration, 0, U32(config_.ToCountRate(config_.quick_stop_deceleration_deg_s2)));
  // PDOs, by CiA 301's procedure: invalidate, clear the mapping, map, count, validate.
  auto pdo = [&](bool tx, int n, const PdoConfig& cfg) {
    const uint16_t comm = static_cast<uint16_t>((tx ? 0x1800 : 0x1400) + n);
    const uint16_t map = static_cast<uint16_t>((tx ? 0x1A00 : 0x1600) + n);
    w(comm, 1, U32(cfg.cob_id | kPdoInvalid));
    w(map, 0, U8(0));
    for (size_t i = 0; i < cfg.mapping.size(); ++i) w(map, static_cast<uint8_t>(i + 1), U32(cfg.mapping[i].Encode()));
    w(map, 0, U8(static_cast<uint8_t>(cfg.mapping.size())));
    w(comm, 2, U8(cfg.transmission_type));
    if (tx) {
      w(comm, 3, U16(cfg.inhibit_100us));
      w(comm, 5, U16(cfg.event_timer_ms));
    }
    w(comm, 1, U32(cfg.cob_id));
  };
  pdo(false, 0, DefaultRpdo1(id));
  pdo(true, 0, DefaultTpdo1(id, config_.tpdo_event_timer_ms));
  pdo(true, 1, DefaultTpdo2(id, config_.tpdo2_sync_every));
  if (config_.start == "home-here") {
    w(cia402::kHomeOffset, 0, U32(static_cast<uint32_t>(config_.ToCounts(config_.home_deg))));
    w(cia402::kHomingMethod, 0, U8(static_cast<uint8_t>(cia402::kHomingCurrentPosition)));
  }
  w(cia402::kModesOfOperation, 0, U8(static_cast<uint8_t>(cia402::kModeProfilePosition)));
  if (!error.empty()) {
    fault_ = AxisFault{0, NodeName(config_) + ": configuration failed: " + error};
    log::Get("axis")->error("{}", fault_->message);
    return timed_out ? AxisResult::kTimeout : AxisResult::kFault;
  }
  return AxisResult::kOk;
}

bool Cia402Axis::SendRpdo() {
  CanFrame f;
  f.id = kRpdo1 + config_.node_id;
  f.dlc = 6;
  PutU16(f.data.data(), controlword_);
  PutU32(f.data.data() + 2, static_cast<uint32_t>(target_counts_));
  return master_.Send(f);
}

bool Cia402Axis::CountTpdo(const CanFrame& f, const char* name, uint8_t dlc) {
  if (f.dlc < dlc) {
    ++counters_.malformed_pdo;
    log::Get("axis")->log(co::WarnWorthy(counters_.malformed_pdo) ? spdlog::level::warn : spdlog::level::debug,
                          "{}: {} with DLC {} (expected {}) ignored", NodeName(config_), name, f.dlc, dlc);
    return false;
  }
  ++counters_.tpdo;
  return true;
}

void Cia402Axis::OnTpdo1(const CanFrame& f) {
  if (!CountTpdo(f, "TPDO1", 6)) return;
  statusword_ = GetU16(f.data.data());
  position_counts_ = static_cast<int32_t>(GetU32(f.data.data() + 2));
  status_seen_ = true;
  if ((statusword_ & cia402::kSwFault) && !fault_) {
    SetFault(0, NodeName(config_) + ": drive in " + cia402::ToString(drive_state()));
  }
  if (awaiting_ack_ && (statusword_ & cia402::kSwSetPointAck)) {
    awaiting_ack_ = false;
    setpoint_ack_s_ = master_.loop().Now();
    controlword_ &= static_cast<uint16_t>(~cia402::kCwNewSetPoint);
    SendRpdo();
  }
  // A drive that left OPERATION ENABLED during the move (fault reaction,
  // quick stop, disabled) reports standstill with bit 10 too: the move ended
  // without reaching its target, and is not reported as reached.
  if (move_active_ && drive_state() != State::kOperationEnabled) {
    move_active_ = false;
    return;
  }
  // While halted the drive reports standstill with bit 10; the move is not done.
  if (!awaiting_ack_ && move_active_ && !(controlword_ & cia402::kCwHalt) && (statusword_ & cia402::kSwTargetReached)) {
    move_active_ = false;
    target_reached_ = true;
    if (on_reached_) {
      auto cb = on_reached_;
      cb();
    }
  }
}

void Cia402Axis::OnTpdo2(const CanFrame& f) {
  if (!CountTpdo(f, "TPDO2", 8)) return;
  position_counts_ = static_cast<int32_t>(GetU32(f.data.data()));
  velocity_counts_ = static_cast<int32_t>(GetU32(f.data.data() + 4));
}

AxisResult Cia402Axis::CheckUsable() const {
  if (bus_off_) return AxisResult::kBusError;
  if (heartbeat_lost_) return AxisResult::kBusError;
  if (!booted_) return AxisResult::kNotEnabled;
  return AxisResult::kOk;
}

AxisResult Cia402Axis::Command(uint16_t cw, State want, double timeout_s) {
  controlword_ = cw;
  if (!SendRpdo()) return AxisResult::kBusError;
  const bool resetting = want == State::kSwitchOnDisabled && (cw & cia402::kCwFaultReset);
  const bool ok = WaitFor(
      [&] {
        return drive_state() == want || bus_off_ || heartbeat_lost_ || (!resetting && drive_state() == State::kFault);
      },
      timeout_s);
  if (bus_off_ || heartbeat_lost_) return AxisResult::kBusError;
  if (drive_state() == want) return AxisResult::kOk;
  if (drive_state() == State::kFault) return AxisResult::kFault;
  return ok ? AxisResult::kOk : AxisResult::kTimeout;
}

AxisResult Cia402Axis::FaultReset(double timeout_s) {
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  controlword_ = 0;  // bit 7 must rise
  SendRpdo();
  const AxisResult r = Command(cia402::kCmdFaultReset, State::kSwitchOnDisabled, timeout_s);
  if (r == AxisResult::kOk) fault_.reset();
  return r;
}

AxisResult Cia402Axis::Recover(double timeout_s) {
  if (FaultReset(std::min(0.5, timeout_s)) == AxisResult::kOk && Enable(timeout_s) == AxisResult::kOk) {
    return AxisResult::kOk;
  }
  // A lost heartbeat (the link was cut, or the host stalled) is cleared only
  // by booting the node again; the drive has quick-stopped meanwhile.
  AxisResult r = Boot();
  if (r == AxisResult::kOk) r = Enable(timeout_s);
  log::Get("axis")->warn("{}: fault not cleared by a fault reset, booted again: {}", NodeName(config_), ToString(r));
  return r;
}

AxisState Cia402Axis::state() const {
  switch (drive_state()) {
    case State::kOperationEnabled:
      return target_reached() ? AxisState::kIdle : AxisState::kMoving;
    case State::kFault:
    case State::kFaultReactionActive:
      return AxisState::kFault;
    default:
      return AxisState::kDisabled;
  }
}

AxisResult Cia402Axis::Enable(double timeout_s) {
  EventLoop& loop = master_.loop();
  const double end = loop.Now() + timeout_s;
  if (!booted_) {
    if (const AxisResult r = Boot(); r != AxisResult::kOk) return r;
  }
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  auto left = [&] { return std::max(0.0, end - loop.Now()); };
  if (drive_state() == State::kFault || drive_state() == State::kFaultReactionActive) {
    WaitFor([this] { return drive_state() != State::kFaultReactionActive; }, left());
    if (const AxisResult r = FaultReset(left()); r != AxisResult::kOk) return r;
  }
  if (drive_state() == State::kOperationEnabled) return AxisResult::kOk;
  target_counts_ = position_counts_;
  if (drive_state() == State::kQuickStopActive) {
    if (const AxisResult r = Command(cia402::kCmdDisableVoltage, State::kSwitchOnDisabled, left()); r != AxisResult::kOk) return r;
  }
  if (drive_state() != State::kReadyToSwitchOn && drive_state() != State::kSwitchedOn) {
    if (const AxisResult r = Command(cia402::kCmdShutdown, State::kReadyToSwitchOn, left()); r != AxisResult::kOk) return r;
  }
  if (drive_state() != State::kSwitchedOn) {
    if (const AxisResult r = Command(cia402::kCmdSwitchOn, State::kSwitchedOn, left()); r != AxisResult::kOk) return r;
  }
  if (const AxisResult r = Command(cia402::kCmdEnableOperation, State::kOperationEnabled, left()); r != AxisResult::kOk) return r;
  target_counts_ = position_counts_;
  target_reached_ = true;
  move_active_ = false;
  if (config_.start == "home-here") {
    // Homing method 37: the present position becomes home_deg.
    SdoClient& sdo = master_.sdo(config_.node_id);
    if (!sdo.Write(cia402::kModesOfOperation, 0, U8(cia402::kModeHoming)).ok()) return AxisResult::kTimeout;
    controlword_ = cia402::kCmdEnableOperation | cia402::kCwNewSetPoint;
    SendRpdo();
    const bool homed = WaitFor([this] { return (statusword_ & cia402::kSwHomingAttained) != 0; }, left());
    controlword_ = cia402::kCmdEnableOperation;
    SendRpdo();
    if (!sdo.Write(cia402::kModesOfOperation, 0, U8(cia402::kModeProfilePosition)).ok() || !homed) {
      return AxisResult::kTimeout;
    }
    WaitFor([this] { return (statusword_ & cia402::kSwSetPointAck) == 0; }, left());
    const SdoResult pos = sdo.Read(cia402::kPositionActual, 0);
    if (pos.ok()) position_counts_ = pos.AsI32();
    target_counts_ = position_counts_;
  }
  return AxisResult::kOk;
}

AxisResult Cia402Axis::Disable(double timeout_s) {
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  move_active_ = awaiting_ack_ = false;
  return Command(cia402::kCmdShutdown, State::kReadyToSwitchOn, timeout_s);
}

AxisResult Cia402Axis::MoveTo(double angle_deg, bool relative, double timeout_s) {
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  if (drive_state() == State::kFault || drive_state() == State::kFaultReactionActive) return AxisResult::kFault;
  if (drive_state() != State::kOperationEnabled) return AxisResult::kNotEnabled;
  if (!std::isfinite(angle_deg)) return AxisResult::kLimit;
  const double target = relative ? target_deg() + angle_deg : angle_deg;
  const double eps = 0.5 / config_.counts_per_degree;
  if (target < config_.min_deg - eps || target > config_.max_deg + eps) {
    log::Get("axis")->info("{}: target {} deg outside the limits [{}, {}]", NodeName(config_), target, config_.min_deg,
                           config_.max_deg);
    return AxisResult::kLimit;
  }
  EventLoop& loop = master_.loop();
  const double end = loop.Now() + timeout_s;
  // The previous set-point's acknowledge must be cleared first (handshake).
  if (!WaitFor([this] { return !(statusword_ & cia402::kSwSetPointAck) && !awaiting_ack_; }, timeout_s)) {
    return AxisResult::kTimeout;
  }
  ++counters_.setpoints;
  target_counts_ = config_.ToCounts(target);
  controlword_ = cia402::kCmdEnableOperation | cia402::kCwNewSetPoint | cia402::kCwChangeImmediately;
  awaiting_ack_ = true;
  move_active_ = true;
  target_reached_ = false;
  setpoint_sent_s_ = loop.Now();
  if (!SendRpdo()) {
    awaiting_ack_ = move_active_ = false;
    return AxisResult::kBusError;
  }
  WaitFor([this] { return !awaiting_ack_ || bus_off_ || heartbeat_lost_ || drive_state() == State::kFault; },
          std::max(0.0, end - loop.Now()));
  if (!awaiting_ack_) return AxisResult::kOk;
  awaiting_ack_ = false;
  move_active_ = false;
  controlword_ = cia402::kCmdEnableOperation;
  SendRpdo();
  if (bus_off_ || heartbeat_lost_) return AxisResult::kBusError;
  if (drive_state() == State::kFault) return AxisResult::kFault;
  return AxisResult::kTimeout;
}

AxisResult Cia402Axis::WaitTargetReached(double timeout_s) {
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  WaitFor([this] { return target_reached_ || bus_off_ || heartbeat_lost_ || drive_state() != State::kOperationEnabled; },
          timeout_s);
  if (target_reached_) return AxisResult::kOk;
  if (bus_off_ || heartbeat_lost_) return AxisResult::kBusError;
  if (drive_state() == State::kFault || drive_state() == State::kFaultReactionActive) return AxisResult::kFault;
  if (drive_state() != State::kOperationEnabled) return AxisResult::kNotEnabled;
  return AxisResult::kTimeout;
}

AxisResult Cia402Axis::Halt(bool on, double timeout_s) {
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  if (on) {
    controlword_ |= cia402::kCwHalt;
  } else {
    controlword_ &= static_cast<uint16_t>(~cia402::kCwHalt);
  }
  if (!SendRpdo()) return AxisResult::kBusError;
  if (!on) {
    // Released: the drive resumes the set-point; wait for it to leave standstill.
    if (move_active_ && std::abs(position_counts_ - target_counts_) > 1) {
      WaitFor([this] { return !(statusword_ & cia402::kSwTargetReached); }, std::min(timeout_s, 0.1));
    }
    return AxisResult::kOk;
  }
  const bool ok = WaitFor([this] { return (statusword_ & cia402::kSwTargetReached) != 0; }, timeout_s);
  return ok ? AxisResult::kOk : AxisResult::kTimeout;
}

AxisResult Cia402Axis::QuickStop(double timeout_s) {
  if (const AxisResult r = CheckUsable(); r != AxisResult::kOk) return r;
  move_active_ = awaiting_ack_ = false;
  controlword_ = cia402::kCmdQuickStop;
  if (!SendRpdo()) return AxisResult::kBusError;
  const bool ok = WaitFor(
      [this] {
        const State s = drive_state();
        return (statusword_ & cia402::kSwTargetReached) && (s == State::kQuickStopActive || s == State::kSwitchOnDisabled);
      },
      timeout_s);
  return ok ? AxisResult::kOk : AxisResult::kTimeout;
}

}  // namespace verge::can
