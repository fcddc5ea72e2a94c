// CAN frame parsing and rendering (src/can/can_frame.h) and SocketCAN error
// frame decoding (src/can/can_error.h). Invariants: a parsed frame is valid
// and survives a compact round trip; every frame renders and decodes without
// crashing.
#include <cstdlib>
#include <string>

#include "can/can_error.h"
#include "can/can_frame.h"
#include "fuzz/fuzz_util.h"

using namespace verge;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool()) {
    const std::string text = in.ConsumeRemainingBytesAsString();
    std::string problem;
    const auto f = can::ParseCandumpCompact(text, &problem);
    if (f) {
      if (!can::ValidateFrame(*f).empty()) abort();  // a parsed frame is valid
      const auto again = can::ParseCandumpCompact(can::ToCandumpCompact(*f), &problem);
      if (!again || again->id != f->id || again->dlc != f->dlc || again->extended != f->extended ||
          again->rtr != f->rtr || (!f->rtr && again->data != f->data)) {
        abort();  // compact form round trip
      }
      (void)can::ToCandumpHuman(*f, "vcan0");
      (void)can::ToCandumpLog(*f, "vcan0", 1.7e9);
    } else if (problem.empty()) {
      abort();  // a refusal says why
    }
    // The same text as a candump -l log line (verge can replay).
    problem.clear();
    const auto line = can::ParseCandumpLog(text, &problem);
    if (line) {
      if (!can::ValidateFrame(line->frame).empty()) abort();
      (void)can::CanOpenFunction(line->frame);
    } else if (problem.empty()) {
      abort();
    }
    return 0;
  }
  const can::CanFrame f = fuzz::ConsumeFrame(in);
  (void)can::ValidateFrame(f);
  const can::ErrorFrameInfo info = can::DecodeErrorFrame(f);
  (void)info;
  if (can::ValidateFrame(f).empty()) {
    (void)can::ToCandumpCompact(f);
    (void)can::ToCandumpHuman(f, "can0");
  }
  return 0;
}
