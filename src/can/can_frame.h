// A classic CAN 2.0 frame (11- or 29-bit identifier, 0..8 data bytes) as it
// travels through every transport of src/can, and candump's text formats.
//
// Error frames carry the Linux SocketCAN error class in `id` (CAN_ERR_* bits
// of <linux/can/error.h>) and its 8 data bytes; `error` marks them. All
// transports, the in-memory bus and the fault-injecting wrapper included,
// use this one representation, so that one decoder (DecodeErrorFrame) serves
// all of them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace verge::can {

struct CanFrame {
  uint32_t id = 0;          // 11-bit (standard) or 29-bit (extended) identifier; error class for error frames
  bool extended = false;    // 29-bit identifier
  bool rtr = false;         // remote transmission request (no data on the wire)
  bool error = false;       // a controller error frame (see can_error.h)
  uint8_t dlc = 0;          // 0..8
  std::array<uint8_t, 8> data{};
  double timestamp_s = 0.0; // receive time on the owning event loop's clock

  static CanFrame Make(uint32_t id, std::initializer_list<uint8_t> bytes);
};

inline constexpr uint32_t kStandardIdMask = 0x7FF;
inline constexpr uint32_t kExtendedIdMask = 0x1FFFFFFF;

// Checks identifier range and DLC; returns a message naming the problem or "" if valid.
std::string ValidateFrame(const CanFrame& f);

// candump's compact form: "123#DEADBEEF", "12345678#00", "123#R", "123#R2".
std::string ToCandumpCompact(const CanFrame& f);
// One line of `candump -l` logs: "(1700000000.123456) vcan0 123#DEADBEEF".
std::string ToCandumpLog(const CanFrame& f, const std::string& interface, double unix_time_s);
// Parses the compact form; std::nullopt and `*problem` set when malformed.
std::optional<CanFrame> ParseCandumpCompact(const std::string& text, std::string* problem);

// One parsed line of a `candump -l` log.
struct CandumpLogLine {
  double unix_time_s = 0;
  std::string interface;
  CanFrame frame;
};
// Parses "(1700000000.123456) can0 123#DEADBEEF" (what ToCandumpLog writes
// and `candump -l` logs; a trailing " T"/" R" direction flag of newer
// can-utils is accepted); std::nullopt and `*problem` when malformed.
std::optional<CandumpLogLine> ParseCandumpLog(const std::string& line, std::string* problem);

// The CANopen function of a standard frame's COB-ID, for summaries:
// "nmt", "sync", "emcy", "time", "tpdo", "rpdo", "sdo", "heartbeat",
// "error" (error frames), "other" (extended or unassigned identifiers).
std::string CanOpenFunction(const CanFrame& f);

// Readable one-line rendering for the live dump: "  vcan0  581   [8]  43 00 10 00 92 01 02 00".
std::string ToCandumpHuman(const CanFrame& f, const std::string& interface);

}  // namespace verge::can
