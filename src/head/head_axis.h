// The hardware boundary for one axis of the stereo head (pan, tilt, vergence),
// in the manner of ros2_control's hardware interfaces: the component holds
// only HeadAxis, and the CiA 402 axis client (src/can) implements it on a
// real or emulated drive; nothing above this interface knows CAN.
//
// Lifecycle:
//   Boot()      configure the drive from its axis file and start it (after
//               power-on, and after the drive lost its controller);
//   Enable()    to OPERATION ENABLED (boots first when needed);
//   MoveTo() / WaitTargetReached() / OnTargetReached()   any number of moves;
//   Recover()   from a fault back to enabled (fault reset; when that does not
//               clear it, boot again);
//   Disable()   stop: the drive holds no torque.
// fault() names why the axis cannot move; state() is what telemetry reports.
//
// Angles are in degrees at this interface; the implementation converts to
// drive counts. For the vergence axis the angle is the total vergence angle
// (each camera turns by half of it).
//
// This header depends on nothing but the standard library, so that the CAN
// stack and its statically linked real-kernel test can use it.
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace verge {

enum class AxisResult {
  kOk = 0,
  kTimeout,      // the drive did not answer or reach the target in time
  kFault,        // the drive is in FAULT (see fault())
  kLimit,        // the target lies outside the software position limits
  kNotEnabled,   // Enable() has not succeeded
  kBusError,     // the bus is off or the node is not reachable
};
const char* ToString(AxisResult r);

// What an axis is doing, as telemetry reports it.
enum class AxisState {
  kDisabled,  // not enabled (booting, switched off, quick stop)
  kIdle,      // enabled, target reached
  kMoving,    // enabled, a move under way
  kFault,     // in fault (or reacting to one)
};

struct AxisFault {
  uint16_t error_code = 0;  // CiA 301/402 error code (EMCY), 0 if unknown
  std::string message;
};

class HeadAxis {
 public:
  virtual ~HeadAxis() = default;

  virtual const std::string& name() const = 0;
  // Configures and starts the drive; kTimeout (with fault() naming the node)
  // when it does not come up within the axis file's boot_timeout_s.
  virtual AxisResult Boot() = 0;
  // Brings the drive to OPERATION ENABLED in profile position mode.
  virtual AxisResult Enable(double timeout_s) = 0;
  // From a fault back to OPERATION ENABLED: a fault reset, and when that does
  // not clear it (a drive that lost the controller's heartbeat), Boot() again.
  virtual AxisResult Recover(double timeout_s) = 0;
  virtual AxisResult Disable(double timeout_s) = 0;
  // Issues a set-point and returns once the drive acknowledged it (or failed).
  // `relative`: angle_deg is added to the current target.
  virtual AxisResult MoveTo(double angle_deg, bool relative, double timeout_s) = 0;
  // Waits (driving the event loop) until the drive reports target reached.
  virtual AxisResult WaitTargetReached(double timeout_s) = 0;
  // Called once when the current move's target is reached.
  virtual void OnTargetReached(std::function<void()> callback) = 0;
  virtual bool target_reached() const = 0;
  virtual double actual_position_deg() const = 0;
  virtual std::optional<AxisFault> fault() const = 0;
  virtual AxisState state() const = 0;
  // Clock time the last set-point was sent (latency figures); 0 before any.
  virtual double last_setpoint_sent_s() const = 0;
};

inline const char* ToString(AxisResult r) {
  switch (r) {
    case AxisResult::kOk: return "ok";
    case AxisResult::kTimeout: return "timeout";
    case AxisResult::kFault: return "fault";
    case AxisResult::kLimit: return "limit";
    case AxisResult::kNotEnabled: return "not-enabled";
    case AxisResult::kBusError: return "bus-error";
  }
  return "unknown";
}

}  // namespace verge
