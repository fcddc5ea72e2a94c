#include "can/cia402.h"

namespace verge::can::cia402 {

// Alike the ToString switches of src/can/canopen.cpp on purpose: one case per enumerator of
// another enum, so that the compiler names any left out.
const char* ToString(State s) {
  switch (s) {
    case State::kNotReadyToSwitchOn: return "not-ready-to-switch-on";
    case State::kSwitchOnDisabled: return "switch-on-disabled";
    case State::kReadyToSwitchOn: return "ready-to-switch-on";
    case State::kSwitchedOn: return "switched-on";
    case State::kOperationEnabled: return "operation-enabled";
    case State::kQuickStopActive: return "quick-stop-active";
    case State::kFaultReactionActive: return "fault-reaction-active";
    case State::kFault: return "fault";
  }
  return "unknown";
}

State DecodeState(uint16_t sw) {
  if ((sw & 0x4F) == 0x00) return State::kNotReadyToSwitchOn;
  if ((sw & 0x4F) == 0x40) return State::kSwitchOnDisabled;
  if ((sw & 0x6F) == 0x21) return State::kReadyToSwitchOn;
  if ((sw & 0x6F) == 0x23) return State::kSwitchedOn;
  if ((sw & 0x6F) == 0x27) return State::kOperationEnabled;
  if ((sw & 0x6F) == 0x07) return State::kQuickStopActive;
  if ((sw & 0x4F) == 0x0F) return State::kFaultReactionActive;
  if ((sw & 0x4F) == 0x08) return State::kFault;
  return State::kNotReadyToSwitchOn;
}

uint16_t StateBits(State s) {
  switch (s) {
    case State::kNotReadyToSwitchOn: return 0x0000;
    case State::kSwitchOnDisabled: return 0x0040;
    case State::kReadyToSwitchOn: return 0x0031;
    case State::kSwitchedOn: return 0x0033;
    case State::kOperationEnabled: return 0x0037;
    case State::kQuickStopActive: return 0x0017;
    case State::kFaultReactionActive: return 0x001F;
    case State::kFault: return 0x0018;
  }
  return 0;
}

}  // namespace verge::can::cia402
