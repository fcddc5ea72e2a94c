// Shared set-up of the libFuzzer targets: silence the project's logging (the
// decoders log malformed input at warn, which would drown the fuzzer's output
// and slow it down) and a helper that turns bytes into CAN frames.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <cstdlib>

#include "can/can_frame.h"
#include "common/log.h"

namespace verge::fuzz {

inline void QuietLogs() {
  setenv("VERGE_LOG", "off", 1);
  log::Init("fuzz", "off");
  spdlog::set_level(spdlog::level::off);
}

// Any frame, including ones that ValidateFrame() refuses (DLC > 8, id out of
// range): decoders must cope with what a transport hands them.
inline can::CanFrame ConsumeFrame(FuzzedDataProvider& in) {
  can::CanFrame f;
  const uint8_t flags = in.ConsumeIntegral<uint8_t>();
  f.extended = flags & 1;
  f.rtr = flags & 2;
  f.error = flags & 4;
  f.id = in.ConsumeIntegral<uint32_t>();
  if (!(flags & 8)) f.id &= f.extended ? can::kExtendedIdMask : can::kStandardIdMask;
  f.dlc = (flags & 16) ? in.ConsumeIntegral<uint8_t>() : in.ConsumeIntegralInRange<uint8_t>(0, 8);
  for (auto& b : f.data) b = in.ConsumeIntegral<uint8_t>();
  return f;
}

}  // namespace verge::fuzz
