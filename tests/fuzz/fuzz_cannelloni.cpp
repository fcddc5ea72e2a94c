// The CAN-over-UDP (cannelloni) packet decoder, UdpCanBus::Decode. Invariants:
// a refused packet says why; every decoded frame is valid; re-encoding the
// decoded frames decodes to the same frames.
#include <cstdlib>
#include <string>

#include "can/udp_bus.h"
#include "fuzz/fuzz_util.h"

using namespace verge;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string problem;
  const auto frames = can::UdpCanBus::Decode(data, size, &problem);
  if (!frames) {
    if (problem.empty()) abort();
    return 0;
  }
  for (const auto& f : *frames) {
    if (!f.error && !can::ValidateFrame(f).empty()) abort();
  }
  const auto bytes = can::UdpCanBus::Encode(*frames, size > 2 ? data[2] : 0);
  const auto again = can::UdpCanBus::Decode(bytes.data(), bytes.size(), &problem);
  if (!again || again->size() != frames->size()) abort();
  for (size_t i = 0; i < frames->size(); ++i) {
    const auto &a = (*frames)[i], &b = (*again)[i];
    if (a.id != b.id || a.dlc != b.dlc || a.extended != b.extended || a.rtr != b.rtr || a.error != b.error) abort();
  }
  return 0;
}
