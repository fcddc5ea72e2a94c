// CiA 402 (IEC 61800-7-201) drive profile: the power state machine, the
// controlword commands and statusword bits, and the object indices used by
// the axis client and the drive emulator.
//
//   NOT READY -> SWITCH ON DISABLED -(shutdown)-> READY TO SWITCH ON
//   -(switch on)-> SWITCHED ON -(enable operation)-> OPERATION ENABLED
//   OPERATION ENABLED -(quick stop)-> QUICK STOP ACTIVE -> (0x605A) ...
//   any -(fault)-> FAULT REACTION ACTIVE -> FAULT -(fault reset, bit 7 edge)-> SWITCH ON DISABLED
#pragma once

#include <cstdint>

namespace verge::can::cia402 {

enum class State {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};
const char* ToString(State s);

// The state a statusword announces (CiA 402 table 30).
State DecodeState(uint16_t statusword);
// The statusword bits 0..6 of a state (bit 4 voltage enabled set when powered).
uint16_t StateBits(State s);

// Statusword bits.
inline constexpr uint16_t kSwReadyToSwitchOn = 1 << 0, kSwSwitchedOn = 1 << 1, kSwOperationEnabled = 1 << 2,
                          kSwFault = 1 << 3, kSwVoltageEnabled = 1 << 4, kSwQuickStop = 1 << 5,
                          kSwSwitchOnDisabled = 1 << 6, kSwWarning = 1 << 7, kSwRemote = 1 << 9,
                          kSwTargetReached = 1 << 10, kSwInternalLimit = 1 << 11, kSwSetPointAck = 1 << 12,
                          kSwFollowingError = 1 << 13;
// Controlword bits and commands.
inline constexpr uint16_t kCwSwitchOn = 1 << 0, kCwEnableVoltage = 1 << 1, kCwQuickStop = 1 << 2,
                          kCwEnableOperation = 1 << 3, kCwNewSetPoint = 1 << 4, kCwChangeImmediately = 1 << 5,
                          kCwRelative = 1 << 6, kCwFaultReset = 1 << 7, kCwHalt = 1 << 8;
inline constexpr uint16_t kCmdShutdown = 0x0006, kCmdSwitchOn = 0x0007, kCmdEnableOperation = 0x000F,
                          kCmdDisableVoltage = 0x0000, kCmdQuickStop = 0x0002, kCmdFaultReset = 0x0080;

// Objects.
inline constexpr uint16_t kAbortConnectionOption = 0x6007, kErrorCode = 0x603F, kControlword = 0x6040,
                          kStatusword = 0x6041, kQuickStopOption = 0x605A, kShutdownOption = 0x605B,
                          kHaltOption = 0x605D, kFaultReactionOption = 0x605E, kModesOfOperation = 0x6060,
                          kModesDisplay = 0x6061, kPositionActual = 0x6064, kVelocityActual = 0x606C,
                          kTargetPosition = 0x607A, kHomeOffset = 0x607C, kSoftwareLimits = 0x607D,
                          kProfileVelocity = 0x6081, kProfileAcceleration = 0x6083,
                          kProfileDeceleration = 0x6084, kQuickStopDeceleration = 0x6085,
                          kHomingMethod = 0x6098, kSupportedModes = 0x6502;
inline constexpr int8_t kModeProfilePosition = 1, kModeHoming = 6;
// Homing on the current position (method 37; 35 in older editions): the
// position becomes the home offset 0x607C, no motion.
inline constexpr int8_t kHomingCurrentPosition = 37, kHomingCurrentPositionOld = 35;
inline constexpr uint32_t kDeviceTypeServo = 0x00020192;  // 0x1000: CiA 402, servo drive
// Statusword bit 12 in homing mode: homing attained.
inline constexpr uint16_t kSwHomingAttained = 1 << 12;

}  // namespace verge::can::cia402
