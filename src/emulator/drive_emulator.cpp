#include "emulator/drive_emulator.h"

#include <cmath>

#include "common/log.h"

namespace verge::can {

using namespace co;
using cia402::State;

namespace {
constexpr uint8_t kErrRegGeneric = 0x01, kErrRegCommunication = 0x10;
}

DriveEmulator::DriveEmulator(EventLoop& loop, CanBus& bus, const EmulatedAxis& emulated, uint64_t seed,
                             double boot_delay_s)
    : loop_(loop),
      bus_(bus),
      axis_(emulated.axis),
      drive_(emulated.drive),
      node_(emulated.axis.node_id),
      boot_delay_s_(boot_delay_s),
      sdo_(loop, [this](const CanFrame& f) { return Send(f); }, emulated.axis.node_id, od_),
      model_(emulated.drive.limits, emulated.drive.settling, seed) {
  model_.SetPosition(loop_.Now(), drive_.power_on_deg);
  commanded_deg_ = drive_.power_on_deg;
  BuildDictionary();
  sdo_.OnWritten([this](uint16_t index, uint8_t sub) {
    if (index == cia402::kControlword) ProcessControlword();
    if (index == 0x1017) ScheduleHeartbeat();
    if (index == 0x1016) ArmConsumer();
    if (index == 0x1800 || index == 0x1801) ScheduleEventTimer(index - 0x1800);
    Update();
  });
  bus_.OnFrame([this](const CanFrame& f) { OnFrame(f); });
  PowerOn();
}

DriveEmulator::~DriveEmulator() {
  *alive_ = false;
  bus_.OnFrame(nullptr);
  for (auto id : {boot_timer_, hb_timer_, consumer_timer_, update_timer_, event_timer_[0], event_timer_[1], inhibit_timer_}) {
    if (id) loop_.Cancel(id);
  }
}

bool DriveEmulator::Send(const CanFrame& f) { return powered_ && bus_.Send(f); }

double DriveEmulator::position_deg() const { return model_.Position(loop_.Now()); }
double DriveEmulator::velocity_deg_s() const { return model_.Velocity(loop_.Now()); }

// long: the object dictionary as a table, one entry per CiA 301/402 object.
void DriveEmulator::BuildDictionary() {
  const AxisConfig& a = axis_;
  od_.Add(0x1000, 0, "device type", Access::kConst, 4, cia402::kDeviceTypeServo);
  od_.Add(0x1001, 0, "error register", Access::kRO, 1, 0, true);
  od_.AddString(0x1008, 0, "manufacturer device name", Access::kConst, "verge CiA 402 drive emulator");
  od_.AddString(0x1009, 0, "manufacturer hardware version", Access::kConst, "emulated");
  od_.AddString(0x100A, 0, "manufacturer software version", Access::kConst, "verge 0.1.0");
  od_.Add(0x1014, 0, "COB-ID EMCY", Access::kRO, 4, kEmcyBase + node_);
  od_.Add(0x1016, 0, "consumer heartbeat entries", Access::kConst, 1, 1);
  od_.Add(0x1016, 1, "consumer heartbeat time", Access::kRW, 4, 0).on_write = [](std::span<const uint8_t> d) {
    const uint32_t v = GetU32(d.data());
    const uint32_t node = (v >> 16) & 0xFF;
    return (node > 127 || (v >> 24)) ? static_cast<uint32_t>(kAbortValueRange) : 0u;
  };
  od_.Add(0x1017, 0, "producer heartbeat time", Access::kRW, 2, 0);
  od_.Add(0x1018, 0, "identity entries", Access::kConst, 1, 4);
  od_.Add(0x1018, 1, "vendor id", Access::kConst, 4, 0x00000000);
  od_.Add(0x1018, 2, "product code", Access::kConst, 4, 0x0402);
  od_.Add(0x1018, 3, "revision", Access::kConst, 4, 0x00010000);
  od_.Add(0x1018, 4, "serial number", Access::kConst, 4, node_);
  od_.Add(0x1029, 0, "error behaviour entries", Access::kConst, 1, 1);
  od_.Add(0x1029, 1, "communication error", Access::kRW, 1, 0).on_write = [](std::span<const uint8_t> d) {
    return d[0] > 2 ? static_cast<uint32_t>(kAbortValueRange) : 0u;
  };
  AddPdoObjects(od_, false, 0, DefaultRpdo1(node_));
  AddPdoObjects(od_, true, 0, DefaultTpdo1(node_, 0));
  AddPdoObjects(od_, true, 1, DefaultTpdo2(node_, 1));
  od_.AddString(0x2000, 0, "axis name (manufacturer)", Access::kRW, a.name);

  od_.Add(cia402::kAbortConnectionOption, 0, "abort connection option code", Access::kRW, 2, 1).on_write =
      [](std::span<const uint8_t> d) {
        const int16_t v = static_cast<int16_t>(GetU16(d.data()));
        return (v < 0 || v > 3) ? static_cast<uint32_t>(kAbortValueRange) : 0u;
      };
  od_.Add(cia402::kErrorCode, 0, "error code", Access::kRO, 2, 0, true);
  od_.Add(cia402::kControlword, 0, "controlword", Access::kRW, 2, 0, true);
  od_.Add(cia402::kStatusword, 0, "statusword", Access::kRO, 2, 0, true).on_read = [this] {
    od_.SetValue(cia402::kStatusword, 0, statusword_);
  };
  od_.Add(cia402::kQuickStopOption, 0, "quick stop option code", Access::kRW, 2, 2).on_write =
      [](std::span<const uint8_t> d) {
        const int16_t v = static_cast<int16_t>(GetU16(d.data()));
        return (v == 0 || v == 1 || v == 2 || v == 5 || v == 6) ? 0u : static_cast<uint32_t>(kAbortValueRange);
      };
  od_.Add(cia402::kModesOfOperation, 0, "modes of operation", Access::kRW, 1, 0, true).on_write =
      [](std::span<const uint8_t> d) {
        const int8_t m = static_cast<int8_t>(d[0]);
        return (m == 0 || m == cia402::kModeProfilePosition || m == cia402::kModeHoming)
                   ? 0u
                   : static_cast<uint32_t>(kAbortValueRange);
      };
  od_.Add(cia402::kModesDisplay, 0, "modes of operation display", Access::kRO, 1, 0, true).on_read = [this] {
    od_.SetValue(cia402::kModesDisplay, 0, od_.GetUnsigned(cia402::kModesOfOperation, 0));
  };
  od_.Add(cia402::kPositionActual, 0, "position actual value", Access::kRO, 4, 0, true).on_read = [this] {
    od_.SetValue(cia402::kPositionActual, 0,
                 static_cast<uint32_t>(axis_.ToCounts(model_.Position(loop_.Now()))));
  };
  od_.Add(cia402::kVelocityActual, 0, "velocity actual value", Access::kRO, 4, 0, true).on_read = [this] {
    od_.SetValue(cia402::kVelocityActual, 0,
                 static_cast<uint32_t>(axis_.ToCounts(model_.Velocity(loop_.Now()))));
  };
  od_.Add(cia402::kTargetPosition, 0, "target position", Access::kRW, 4, 0, true);
  od_.Add(cia402::kHomeOffset, 0, "home offset", Access::kRW, 4, 0);
  od_.Add(cia402::kSoftwareLimits, 0, "software position limit entries", Access::kConst, 1, 2);
  od_.Add(cia402::kSoftwareLimits, 1, "min position limit", Access::kRW, 4, 0x80000000U);
  od_.Add(cia402::kSoftwareLimits, 2, "max position limit", Access::kRW, 4, 0x7FFFFFFFU);
  const uint32_t positive_only_abort = kAbortValueLow;
  auto positive = [positive_only_abort](std::span<const uint8_t> d) {
    return GetU32(d.data()) == 0 ? positive_only_abort : 0u;
  };
  od_.Add(cia402::kProfileVelocity, 0, "profile velocity", Access::kRW, 4, a.ToCountRate(10.0), true).on_write = positive;
  od_.Add(cia402::kProfileAcceleration, 0, "profile acceleration", Access::kRW, 4, a.ToCountRate(100.0)).on_write = positive;
  od_.Add(cia402::kProfileDeceleration, 0, "profile deceleration", Access::kRW, 4, a.ToCountRate(100.0)).on_write = positive;
  od_.Add(cia402::kQuickStopDeceleration, 0, "quick stop deceleration", Access::kRW, 4,
          a.ToCountRate(drive_.limits.max_decel)).on_write = positive;
  od_.Add(cia402::kHomingMethod, 0, "homing method", Access::kRW, 1, cia402::kHomingCurrentPosition).on_write =
      [](std::span<const uint8_t> d) {
        const int8_t m = static_cast<int8_t>(d[0]);
        return (m == cia402::kHomingCurrentPosition || m == cia402::kHomingCurrentPositionOld)
                   ? 0u
                   : static_cast<uint32_t>(kAbortValueRange);
      };
  od_.Add(cia402::kSupportedModes, 0, "supported drive modes", Access::kConst, 4, (1u << 0) | (1u << 5));
  // The controlword of an RPDO is processed once the whole PDO is written.
  od_.Find(cia402::kControlword, 0)->on_write = [](std::span<const uint8_t>) { return 0u; };
}

// ------------------------------------------------------------------ NMT

void DriveEmulator::PowerOff() {
  powered_ = false;
  for (auto* id : {&boot_timer_, &hb_timer_, &consumer_timer_, &event_timer_[0], &event_timer_[1]}) {
    if (*id) loop_.Cancel(*id);
    *id = 0;
  }
  StopMotion(drive_.limits.max_decel);
  state_ = State::kNotReadyToSwitchOn;
  nmt_ = NmtState::kBootUp;
}

void DriveEmulator::PowerOn() {
  powered_ = true;
  Boot(true);
}

void DriveEmulator::Boot(bool reset_application) {
  sdo_.Reset();
  od_.RestoreDefaults(0x1000, 0x1FFF);
  if (reset_application) {
    od_.RestoreDefaults(0x2000, 0xFFFF);
    if (state_ == State::kOperationEnabled || state_ == State::kQuickStopActive) StopMotion(Decel(cia402::kQuickStopDeceleration));
    state_ = State::kSwitchOnDisabled;
    setpoint_ack_ = limit_active_ = halted_ = homing_attained_ = false;
    prev_cw_ = 0;
  }
  for (auto* id : {&hb_timer_, &consumer_timer_, &event_timer_[0], &event_timer_[1]}) {
    if (*id) loop_.Cancel(*id);
    *id = 0;
  }
  nmt_ = NmtState::kBootUp;
  if (boot_timer_) loop_.Cancel(boot_timer_);
  std::weak_ptr<bool> alive = alive_;
  boot_timer_ = loop_.CallAfter(boot_delay_s_, [this, alive] {
    if (alive.expired()) return;
    boot_timer_ = 0;
    if (!powered_) return;
    Send(CanFrame::Make(kHeartbeat + node_, {static_cast<uint8_t>(NmtState::kBootUp)}));
    nmt_ = NmtState::kPreOperational;
    ScheduleHeartbeat();
    Update();
  });
}

void DriveEmulator::EnterNmt(NmtState s) {
  if (s == nmt_) return;
  const NmtState old = nmt_;
  nmt_ = s;
  log::Get("drive")->debug("node {}: NMT {} -> {}", node_, ToString(old), ToString(s));
  if (old == NmtState::kOperational) {
    // The PDO connection to the controller is gone: CiA 402 0x6007.
    ApplyAbortConnectionOption();
  }
  if (s == NmtState::kOperational) {
    ArmConsumer();
    ScheduleEventTimer(0);
    ScheduleEventTimer(1);
    SendTpdo(0);
  }
  if (s == NmtState::kStopped) sdo_.Reset();
}

void DriveEmulator::OnNmt(const CanFrame& f) {
  if (f.dlc != 2) {
    ++counters_.malformed;
    log::Get("drive")->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug, "node {}: NMT frame with DLC {} (expected 2) ignored", node_, f.dlc);
    return;
  }
  if (f.data[1] != 0 && f.data[1] != node_) return;
  ++counters_.nmt;
  switch (f.data[0]) {
    case static_cast<uint8_t>(NmtCommand::kStart): EnterNmt(NmtState::kOperational); break;
    case static_cast<uint8_t>(NmtCommand::kStop): EnterNmt(NmtState::kStopped); break;
    case static_cast<uint8_t>(NmtCommand::kEnterPreOperational): EnterNmt(NmtState::kPreOperational); break;
    case static_cast<uint8_t>(NmtCommand::kResetNode):
      if (nmt_ == NmtState::kOperational) ApplyAbortConnectionOption();
      Boot(true);
      break;
    case static_cast<uint8_t>(NmtCommand::kResetCommunication):
      if (nmt_ == NmtState::kOperational) ApplyAbortConnectionOption();
      Boot(false);
      break;
    default:
      ++counters_.malformed;
      log::Get("drive")->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug, "node {}: unknown NMT command 0x{:02X} ignored", node_, f.data[0]);
      return;
  }
  Update();
}

void DriveEmulator::SendHeartbeat() { Send(CanFrame::Make(kHeartbeat + node_, {static_cast<uint8_t>(nmt_)})); }

void DriveEmulator::ScheduleHeartbeat() {
  if (hb_timer_) loop_.Cancel(hb_timer_);
  hb_timer_ = 0;
  const double period = od_.GetUnsigned(0x1017, 0) / 1000.0;
  if (period <= 0 || nmt_ == NmtState::kBootUp) return;
  std::weak_ptr<bool> alive = alive_;
  hb_timer_ = loop_.CallAfter(period, [this, alive] {
    if (alive.expired()) return;
    hb_timer_ = 0;
    SendHeartbeat();
    ScheduleHeartbeat();
  });
}

void DriveEmulator::ArmConsumer() {
  if (consumer_timer_) loop_.Cancel(consumer_timer_);
  consumer_timer_ = 0;
  const uint32_t v = static_cast<uint32_t>(od_.GetUnsigned(0x1016, 1));
  const double t = (v & 0xFFFF) / 1000.0;
  if (t <= 0 || ((v >> 16) & 0xFF) == 0) return;
  std::weak_ptr<bool> alive = alive_;
  consumer_timer_ = loop_.CallAfter(t, [this, alive] {
    if (alive.expired()) return;
    consumer_timer_ = 0;
    OnControllerLost();
  });
}

void DriveEmulator::OnControllerLost() {
  ++counters_.controller_losses;
  log::Get("drive")->warn("node {}: controller heartbeat lost in state {} / {}", node_, ToString(nmt_),
                          cia402::ToString(state_));
  od_.SetValue(0x1001, 0, od_.GetUnsigned(0x1001, 0) | kErrRegCommunication);
  SendEmcy(kEmcyHeartbeat);
  ApplyAbortConnectionOption();
  switch (od_.GetUnsigned(0x1029, 1)) {
    case 0:
      if (nmt_ == NmtState::kOperational) nmt_ = NmtState::kPreOperational;
      break;
    case 2: nmt_ = NmtState::kStopped; break;
    default: break;
  }
  Update();
}

void DriveEmulator::ApplyAbortConnectionOption() {
  const bool enabled = state_ == State::kOperationEnabled;
  if (!enabled) return;
  switch (od_.GetSigned(cia402::kAbortConnectionOption, 0)) {
    case 0: break;
    case 1: EnterFault(kEmcyHeartbeat); break;
    case 2:
      StopMotion(Decel(cia402::kQuickStopDeceleration));
      state_ = State::kSwitchOnDisabled;
      break;
    default: StartQuickStop(); break;
  }
}

// ------------------------------------------------------------------ frames

void DriveEmulator::OnFrame(const CanFrame& f) {
  if (!powered_) return;
  if (f.extended || f.rtr) return;
  if (f.id == kNmt) {
    OnNmt(f);
    return;
  }
  if (nmt_ == NmtState::kBootUp) return;
  if (f.id == kSync) {
    ++counters_.sync;
    if (nmt_ != NmtState::kOperational) return;
    for (int n = 0; n < 2; ++n) {
      const PdoConfig cfg = ReadPdoConfig(od_, true, n);
      if ((cfg.cob_id & kPdoInvalid) || cfg.transmission_type == 0 || cfg.transmission_type > 240) continue;
      if (++sync_count_[n] >= cfg.transmission_type) {
        sync_count_[n] = 0;
        SendTpdo(n);
      }
    }
    return;
  }
  const uint32_t hb = static_cast<uint32_t>(od_.GetUnsigned(0x1016, 1));
  if (f.id == kHeartbeat + ((hb >> 16) & 0x7F) && ((hb >> 16) & 0x7F) != 0) {
    if (f.dlc != 1) {
      ++counters_.malformed;
      return;
    }
    ArmConsumer();
    return;
  }
  if (nmt_ == NmtState::kStopped) return;
  if (sdo_.HandleFrame(f)) return;
  const PdoConfig rpdo = ReadPdoConfig(od_, false, 0);
  if (!(rpdo.cob_id & kPdoInvalid) && f.id == (rpdo.cob_id & 0x7FF)) {
    if (nmt_ != NmtState::kOperational) return;
    in_pdo_ = true;
    const uint32_t abort = UnpackPdo(od_, rpdo, f);
    in_pdo_ = false;
    if (abort) {
      ++counters_.malformed;
      log::Get("drive")->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug, "node {}: RPDO {} not processed: {}", node_, ToCandumpCompact(f), AbortToString(abort));
      if (abort == kAbortPdoLength) SendEmcy(kEmcyPdoLength);
      return;
    }
    ++counters_.rpdo;
    ProcessControlword();
    Update();
  }
}

// ------------------------------------------------------------------ CiA 402

double DriveEmulator::Decel(uint16_t index) const {
  return static_cast<double>(od_.GetUnsigned(index, 0)) * DegPerCount();
}

void DriveEmulator::StopMotion(double decel_deg_s2) {
  const double now = loop_.Now();
  if (!model_.TargetReached(now) || std::abs(model_.Velocity(now)) > 0) model_.Stop(now, decel_deg_s2);
  commanded_deg_ = model_.commanded_target();
}

void DriveEmulator::StartQuickStop() {
  const int16_t option = static_cast<int16_t>(od_.GetSigned(cia402::kQuickStopOption, 0));
  double decel = Decel(cia402::kQuickStopDeceleration);
  if (option == 1 || option == 5) decel = Decel(cia402::kProfileDeceleration);
  if (option == 0) decel = drive_.limits.max_decel;
  StopMotion(decel);
  state_ = option == 0 ? State::kSwitchOnDisabled : State::kQuickStopActive;
}

void DriveEmulator::EnterFault(uint16_t code) {
  if (state_ == State::kFault || state_ == State::kFaultReactionActive) return;
  od_.SetValue(cia402::kErrorCode, 0, code);
  od_.SetValue(0x1001, 0, od_.GetUnsigned(0x1001, 0) | kErrRegGeneric);
  StopMotion(Decel(cia402::kQuickStopDeceleration));
  state_ = State::kFaultReactionActive;
  SendEmcy(code);
}

void DriveEmulator::InjectFault(uint16_t error_code) {
  EnterFault(error_code);
  Update();
}

void DriveEmulator::SendEmcy(uint16_t code) {
  ++counters_.emcy;
  CanFrame f;
  f.id = kEmcyBase + node_;
  f.dlc = 8;
  PutU16(f.data.data(), code);
  f.data[2] = static_cast<uint8_t>(od_.GetUnsigned(0x1001, 0));
  Send(f);
}

void DriveEmulator::ProcessControlword() {
  const uint16_t cw = static_cast<uint16_t>(od_.GetUnsigned(cia402::kControlword, 0));
  const uint16_t prev = prev_cw_;
  prev_cw_ = cw;
  const bool shutdown = (cw & 0x87) == 0x06, switch_on = (cw & 0x8F) == 0x07, enable_op = (cw & 0x8F) == 0x0F;
  const bool disable_voltage = (cw & 0x82) == 0x00, quick_stop = (cw & 0x86) == 0x02;
  const bool fault_reset_edge = (cw & cia402::kCwFaultReset) && !(prev & cia402::kCwFaultReset);
  const double qs_decel = Decel(cia402::kQuickStopDeceleration);
  // One case per state of CiA 402's power state machine, its transitions
  // numbered as in the standard's figure: the cases are alike on purpose.
  switch (state_) {
    case State::kFault:
      if (fault_reset_edge) {
        state_ = State::kSwitchOnDisabled;  // transition 15
        od_.SetValue(cia402::kErrorCode, 0, 0);
        od_.SetValue(0x1001, 0, 0);
        SendEmcy(kEmcyNoError);
      }
      return;
    case State::kFaultReactionActive:
    case State::kNotReadyToSwitchOn: return;
    case State::kSwitchOnDisabled:
      if (shutdown) state_ = State::kReadyToSwitchOn;  // 2
      return;
    case State::kReadyToSwitchOn:
      if (disable_voltage || quick_stop) {
        state_ = State::kSwitchOnDisabled;  // 7
      } else if (switch_on) {
        state_ = State::kSwitchedOn;  // 3
      } else if (enable_op) {
        state_ = State::kOperationEnabled;  // 3 + 4
        model_.SetPosition(loop_.Now(), model_.Position(loop_.Now()));
        commanded_deg_ = model_.commanded_target();
      }
      return;
    case State::kSwitchedOn:
      if (disable_voltage || quick_stop) {
        state_ = State::kSwitchOnDisabled;  // 10
      } else if (shutdown) {
        state_ = State::kReadyToSwitchOn;  // 6
      } else if (enable_op) {
        state_ = State::kOperationEnabled;  // 4
        commanded_deg_ = model_.Position(loop_.Now());
      }
      return;
    case State::kOperationEnabled:
      if (disable_voltage) {
        StopMotion(qs_decel);
        state_ = State::kSwitchOnDisabled;  // 9
      } else if (quick_stop) {
        StartQuickStop();  // 11
      } else if (shutdown) {
        StopMotion(qs_decel);
        state_ = State::kReadyToSwitchOn;  // 8
      } else if (switch_on) {
        StopMotion(qs_decel);
        state_ = State::kSwitchedOn;  // 5
      } else if ((cw & 0x0F) == 0x0F) {
        OnSetPoint(cw);
      }
      return;
    case State::kQuickStopActive:
      if (disable_voltage) {
        state_ = State::kSwitchOnDisabled;  // 12
      } else if ((cw & 0x0F) == 0x0F) {
        const int16_t option = static_cast<int16_t>(od_.GetSigned(cia402::kQuickStopOption, 0));
        if ((option == 5 || option == 6) && model_.TargetReached(loop_.Now())) state_ = State::kOperationEnabled;  // 16
      }
      return;
  }
}

void DriveEmulator::OnSetPoint(uint16_t cw) {
  const double now = loop_.Now();
  const int8_t mode = static_cast<int8_t>(od_.GetSigned(cia402::kModesOfOperation, 0));
  const bool halt = cw & cia402::kCwHalt;
  const bool new_sp = cw & cia402::kCwNewSetPoint;
  const bool new_sp_edge = new_sp && !setpoint_ack_;
  const double v = od_.GetUnsigned(cia402::kProfileVelocity, 0) * DegPerCount();
  const double a = od_.GetUnsigned(cia402::kProfileAcceleration, 0) * DegPerCount();
  const double d = Decel(cia402::kProfileDeceleration);
  if (halt && !halted_) {
    halted_ = true;  // stop on the profile deceleration, keep the set-point for when halt is released
    if (!model_.TargetReached(now)) model_.Stop(now, d);
  } else if (!halt && halted_) {
    halted_ = false;
    if (mode == cia402::kModeProfilePosition) model_.StartMove(now, commanded_deg_, v, a, d);
  }
  if (!new_sp) setpoint_ack_ = false;
  if (!new_sp_edge) return;
  if (mode == cia402::kModeHoming) {
    model_.SetPosition(now, static_cast<int32_t>(od_.GetSigned(cia402::kHomeOffset, 0)) * DegPerCount());
    commanded_deg_ = model_.commanded_target();
    homing_attained_ = true;
    setpoint_ack_ = true;
    return;
  }
  if (mode != cia402::kModeProfilePosition) return;
  ++counters_.setpoints;
  const int64_t lo = static_cast<int32_t>(od_.GetUnsigned(cia402::kSoftwareLimits, 1));
  const int64_t hi = static_cast<int32_t>(od_.GetUnsigned(cia402::kSoftwareLimits, 2));
  int64_t target = static_cast<int32_t>(od_.GetUnsigned(cia402::kTargetPosition, 0));
  if (cw & cia402::kCwRelative) target += axis_.ToCounts(commanded_deg_);
  limit_active_ = target < lo || target > hi;
  if (limit_active_) {
    log::Get("drive")->warn("node {}: set-point {} outside the software limits [{}, {}], clamped", node_, target, lo, hi);
    target = std::clamp(target, lo, hi);
  }
  commanded_deg_ = static_cast<double>(target) * DegPerCount();
  setpoint_ack_ = true;
  if (!halted_) model_.StartMove(now, commanded_deg_, v, a, d);
}

void DriveEmulator::Update() {
  if (!powered_) return;
  const double now = loop_.Now();
  const bool standstill = model_.TargetReached(now);
  if (standstill && state_ == State::kFaultReactionActive) state_ = State::kFault;
  if (standstill && state_ == State::kQuickStopActive) {
    const int16_t option = static_cast<int16_t>(od_.GetSigned(cia402::kQuickStopOption, 0));
    if (option == 1 || option == 2) state_ = State::kSwitchOnDisabled;
  }
  const int8_t mode = static_cast<int8_t>(od_.GetSigned(cia402::kModesOfOperation, 0));
  uint16_t sw = cia402::StateBits(state_) | cia402::kSwRemote;
  if (standstill) sw |= cia402::kSwTargetReached;
  if (limit_active_) sw |= cia402::kSwInternalLimit;
  if (mode == cia402::kModeHoming) {
    if (homing_attained_) sw |= cia402::kSwHomingAttained;
  } else if (setpoint_ack_) {
    sw |= cia402::kSwSetPointAck;
  }
  const bool changed = sw != statusword_;
  statusword_ = sw;
  od_.SetValue(cia402::kStatusword, 0, sw);
  if (changed && nmt_ == NmtState::kOperational) {
    const PdoConfig t1 = ReadPdoConfig(od_, true, 0);
    if (!(t1.cob_id & kPdoInvalid) && t1.transmission_type >= 254) {
      const double inhibit = t1.inhibit_100us * 1e-4;
      if (now - last_tpdo1_s_ >= inhibit) {
        SendTpdo(0);
      } else if (!inhibit_timer_) {
        std::weak_ptr<bool> alive = alive_;
        inhibit_timer_ = loop_.CallAt(last_tpdo1_s_ + inhibit, [this, alive] {
          if (alive.expired()) return;
          inhibit_timer_ = 0;
          SendTpdo(0);
        });
      }
    }
  }
  if (update_timer_) loop_.Cancel(update_timer_);
  update_timer_ = 0;
  if (!standstill) {
    std::weak_ptr<bool> alive = alive_;
    update_timer_ = loop_.CallAt(model_.reached_at_s(), [this, alive] {
      if (alive.expired()) return;
      update_timer_ = 0;
      Update();
    });
  }
}

void DriveEmulator::SendTpdo(int n) {
  if (nmt_ != NmtState::kOperational) return;
  const PdoConfig cfg = ReadPdoConfig(od_, true, n);
  if (cfg.cob_id & kPdoInvalid) return;
  if (n == 0) last_tpdo1_s_ = loop_.Now();
  ++counters_.tpdo;
  Send(PackPdo(od_, cfg));
}

void DriveEmulator::ScheduleEventTimer(int n) {
  if (event_timer_[n]) loop_.Cancel(event_timer_[n]);
  event_timer_[n] = 0;
  const PdoConfig cfg = ReadPdoConfig(od_, true, n);
  if (nmt_ != NmtState::kOperational || cfg.event_timer_ms == 0 || cfg.transmission_type < 254) return;
  std::weak_ptr<bool> alive = alive_;
  event_timer_[n] = loop_.CallAfter(cfg.event_timer_ms / 1000.0, [this, alive, n] {
    if (alive.expired()) return;
    event_timer_[n] = 0;
    SendTpdo(n);
    ScheduleEventTimer(n);
  });
}

}  // namespace verge::can
