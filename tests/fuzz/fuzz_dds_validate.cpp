// The validators of every incoming DDS type (src/dds/validate.h) on samples
// decoded from the fuzz bytes by the generated CDR type support, the very path
// a sample from the wire takes. The first byte selects the type; the rest is
// the serialized payload (encapsulation header included). A sample that
// passes Validate() must also convert (FromMsg) without throwing.
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/convert.h"
#include "dds/topics.h"
#include "dds/validate.h"
#include "fuzz/fuzz_util.h"

using namespace verge;
using namespace verge::dds;

namespace {

template <class T>
void DecodeAndValidate(const uint8_t* data, size_t size, const ValidationContext& context) {
  typename TopicTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  T sample;
  // Fast CDR throws on a bad encapsulation or a short buffer; the project's
  // readers wrap deserialize() the same way (dds/endpoint.h) and drop the sample.
  try {
    if (!type.deserialize(&payload, &sample)) return;
  } catch (...) {
    return;
  }
  const std::string why = Validate(sample, context);
  if constexpr (std::is_same_v<T, msg::PerformanceProfile>) {
    if (why.empty()) (void)FromMsg(sample);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  static const std::set<std::string> known = {"vergence", "anytime_a", ""};
  ValidationContext context;
  context.now_unix_s = 1.7e9;
  if (data[1] & 1) context.known_tasks = &known;
  if (data[1] & 2) context.is_known_grant = [](const msg::GrantId& id) { return id.seq() % 2 == 0; };
  if (data[1] & 4) context.max_k = data[1] >> 3;
  const uint8_t* body = data + 2;
  const size_t n = size - 2;
  switch (data[0] % 6) {
    case 0: DecodeAndValidate<msg::PerformanceProfile>(body, n, context); break;
    case 1: DecodeAndValidate<msg::CycleRequest>(body, n, context); break;
    case 2: DecodeAndValidate<msg::CycleGrant>(body, n, context); break;
    case 3: DecodeAndValidate<msg::TaskOutcome>(body, n, context); break;
    case 4: DecodeAndValidate<msg::StereoFrame>(body, n, context); break;
    case 5: DecodeAndValidate<msg::VergenceTelemetry>(body, n, context); break;
  }
  return 0;
}
