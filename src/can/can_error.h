// Decoding of Linux SocketCAN error frames (<linux/can/error.h>) into a bus
// state and a readable description, and the inverse for tests and the
// fault-injecting bus. The SocketCAN transport, the fault wrapper and the
// tests all go through these two functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "can/can_frame.h"

namespace verge::can {

// ISO 11898-1 fault confinement states as SocketCAN reports them.
enum class BusState {
  kErrorActive = 0,  // normal
  kErrorWarning,     // an error counter >= 96
  kErrorPassive,     // an error counter >= 128: may only send passive error flags
  kBusOff,           // transmit error counter > 255: the controller is off the bus
};
const char* ToString(BusState s);

inline constexpr uint32_t kCanErrFlag = 0x20000000U;       // CAN_ERR_FLAG
inline constexpr uint32_t kErrorClassMask = 0x1FFFFFFFU;   // CAN_ERR_MASK

struct ErrorFrameInfo {
  std::optional<BusState> state;  // the state the frame announces, if any
  bool restarted = false;         // CAN_ERR_RESTARTED: the controller left bus-off
  std::optional<uint8_t> tx_error_count, rx_error_count;
  std::string description;        // e.g. "bus-off", "controller: tx error-passive; tec=130 rec=0"
};

// Decodes an error frame (f.error must be true; otherwise the description says so).
ErrorFrameInfo DecodeErrorFrame(const CanFrame& f);

// Builds the error frame a SocketCAN driver sends when it enters `state`
// (bus-off: CAN_ERR_BUSOFF; passive/warning/active: CAN_ERR_CRTL with the
// tx/rx bits and counters) or, with `restarted`, CAN_ERR_RESTARTED.
CanFrame MakeStateErrorFrame(BusState state, uint8_t tec, uint8_t rec);
CanFrame MakeRestartedErrorFrame();

}  // namespace verge::can
