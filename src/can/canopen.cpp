#include "can/canopen.h"

#include <cstdio>

namespace verge::can::co {

// Alike the ToString switches of src/can/cia402.cpp on purpose: one case per enumerator of
// another enum, so that the compiler names any left out.
const char* ToString(NmtState s) {
  switch (s) {
    case NmtState::kBootUp: return "boot-up";
    case NmtState::kStopped: return "stopped";
    case NmtState::kOperational: return "operational";
    case NmtState::kPreOperational: return "pre-operational";
  }
  return "unknown";
}

const char* ToString(NmtCommand c) {
  switch (c) {
    case NmtCommand::kStart: return "start";
    case NmtCommand::kStop: return "stop";
    case NmtCommand::kEnterPreOperational: return "pre-operational";
    case NmtCommand::kResetNode: return "reset-node";
    case NmtCommand::kResetCommunication: return "reset-communication";
  }
  return "unknown";
}

std::string AbortToString(uint32_t code) {
  const char* what = "unknown abort code";
  switch (code) {
    case kAbortToggle: what = "toggle bit not alternated"; break;
    case kAbortTimeout: what = "SDO protocol timed out"; break;
    case kAbortCommand: what = "command specifier not valid or unknown"; break;
    case kAbortOutOfMemory: what = "out of memory"; break;
    case kAbortUnsupportedAccess: what = "unsupported access to an object"; break;
    case kAbortWriteOnly: what = "attempt to read a write only object"; break;
    case kAbortReadOnly: what = "attempt to write a read only object"; break;
    case kAbortNoObject: what = "object does not exist in the object dictionary"; break;
    case kAbortNotMappable: what = "object cannot be mapped to the PDO"; break;
    case kAbortPdoLength: what = "number and length of mapped objects exceed PDO length"; break;
    case kAbortLength: what = "data type does not match, length of service parameter does not match"; break;
    case kAbortLengthHigh: what = "data type does not match, length of service parameter too high"; break;
    case kAbortLengthLow: what = "data type does not match, length of service parameter too low"; break;
    case kAbortNoSubindex: what = "sub-index does not exist"; break;
    case kAbortValueRange: what = "invalid value for parameter"; break;
    case kAbortValueHigh: what = "value of parameter written too high"; break;
    case kAbortValueLow: what = "value of parameter written too low"; break;
    case kAbortGeneral: what = "general error"; break;
    case kAbortDataTransfer: what = "data cannot be transferred or stored to the application"; break;
    case kAbortLocalControl: what = "data cannot be transferred because of local control"; break;
    case kAbortDeviceState: what = "data cannot be transferred because of the present device state"; break;
    default: break;
  }
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", code);
  return std::string(buf) + " (" + what + ")";
}

}  // namespace verge::can::co
