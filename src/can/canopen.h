// CANopen (CiA 301) constants: function codes of the pre-defined connection
// set, NMT commands and states, SDO command specifiers and abort codes, and
// the little-endian byte helpers every CANopen message uses.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace verge::can::co {

// Pre-defined connection set: COB-ID = function code + node id (1..127).
inline constexpr uint32_t kNmt = 0x000;
inline constexpr uint32_t kSync = 0x080;
inline constexpr uint32_t kEmcyBase = 0x080;
inline constexpr uint32_t kTpdo1 = 0x180, kRpdo1 = 0x200, kTpdo2 = 0x280, kRpdo2 = 0x300;
inline constexpr uint32_t kSdoTx = 0x580;  // server -> client
inline constexpr uint32_t kSdoRx = 0x600;  // client -> server
inline constexpr uint32_t kHeartbeat = 0x700;

inline constexpr uint8_t kMaxNodeId = 127;
inline bool ValidNodeId(int id) { return id >= 1 && id <= kMaxNodeId; }

enum class NmtCommand : uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};
// The state byte of heartbeat messages.
enum class NmtState : uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};
const char* ToString(NmtState s);
const char* ToString(NmtCommand c);

// SDO abort codes (CiA 301 table 22).
enum SdoAbort : uint32_t {
  kAbortNone = 0,
  kAbortToggle = 0x05030000,
  kAbortTimeout = 0x05040000,
  kAbortCommand = 0x05040001,
  kAbortOutOfMemory = 0x05040005,
  kAbortUnsupportedAccess = 0x06010000,
  kAbortWriteOnly = 0x06010001,
  kAbortReadOnly = 0x06010002,
  kAbortNoObject = 0x06020000,
  kAbortNotMappable = 0x06040041,
  kAbortPdoLength = 0x06040042,
  kAbortLength = 0x06070010,
  kAbortLengthHigh = 0x06070012,
  kAbortLengthLow = 0x06070013,
  kAbortNoSubindex = 0x06090011,
  kAbortValueRange = 0x06090030,
  kAbortValueHigh = 0x06090031,
  kAbortValueLow = 0x06090032,
  kAbortGeneral = 0x08000000,
  kAbortDataTransfer = 0x08000020,
  kAbortLocalControl = 0x08000021,
  kAbortDeviceState = 0x08000022,
};
// "0x06020000 (object does not exist in the object dictionary)".
std::string AbortToString(uint32_t code);

// EMCY error codes used here (CiA 301 / 402).
inline constexpr uint16_t kEmcyNoError = 0x0000;
inline constexpr uint16_t kEmcyGeneric = 0x1000;
inline constexpr uint16_t kEmcyOverCurrent = 0x2310;
inline constexpr uint16_t kEmcyHeartbeat = 0x8130;      // life guard / heartbeat error
inline constexpr uint16_t kEmcyPdoLength = 0x8210;      // PDO not processed due to length error
inline constexpr uint16_t kEmcyFollowingError = 0x8611;
inline constexpr uint16_t kEmcySoftwareLimit = 0xFF01;  // manufacturer specific: set-point outside 0x607D

// Malformed traffic is logged at warn for the first few frames of a kind and
// at debug after that (the counters count them all), so garbage cannot flood the log.
inline bool WarnWorthy(uint64_t count) { return count <= 5; }

inline void PutU16(uint8_t* p, uint16_t v) { p[0] = v & 0xFF; p[1] = v >> 8; }
inline void PutU32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
inline uint16_t GetU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | p[1] << 8); }
inline uint32_t GetU32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

}  // namespace verge::can::co
