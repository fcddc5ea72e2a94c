#include "dds/endpoint.h"

#include <cstdio>
#include <map>

#include "common/log.h"

namespace verge::dds::detail {

namespace {

// The first `bytes` bytes of `handle`, two lower-case hex digits each.
std::string Hex(const fdds::InstanceHandle_t& handle, size_t bytes) {
  std::string out;
  out.reserve(2 * bytes);
  char buffer[3];
  for (size_t i = 0; i < bytes; ++i) {
    std::snprintf(buffer, sizeof buffer, "%02x", static_cast<unsigned>(handle.value[i]));
    out += buffer;
  }
  return out;
}

}  // namespace

std::string HandleToString(const fdds::InstanceHandle_t& handle) { return Hex(handle, sizeof handle.value); }

std::string ParticipantOfHandle(const fdds::InstanceHandle_t& endpoint) {
  return Hex(endpoint, eprosima::fastrtps::rtps::GuidPrefix_t::size);
}

double ToUnixSeconds(const eprosima::fastrtps::rtps::Time_t& time) {
  return static_cast<double>(time.seconds()) + static_cast<double>(time.nanosec()) * 1e-9;
}

namespace {
bool ShouldLog(uint64_t count) { return count <= 20 || count % 1000 == 0; }
}  // namespace

void LogRejection(const std::string& topic, const std::string& reason, uint64_t count) {
  if (ShouldLog(count)) {
    log::Get("dds")->warn("rejected sample topic={} rejected={} reason='{}'", topic, count, reason);
  }
}

void LogWriteFailure(const std::string& topic, const std::string& what, uint64_t count) {
  if (ShouldLog(count)) log::Get("dds")->warn("topic={} failures={} problem='{}'", topic, count, what);
}

void LogUndecodable(const std::string& type_name, uint64_t count) {
  if (ShouldLog(count)) {
    log::Get("dds")->warn("undecodable sample type={} undecodable={} reason='malformed CDR payload'",
                          type_name, count);
  }
}

std::atomic<uint64_t>& UndecodableCounter(const std::string& type_name) {
  static std::mutex mutex;
  static std::map<std::string, std::atomic<uint64_t>> counters;  // nodes are stable
  std::lock_guard lock(mutex);
  return counters[type_name];
}

}  // namespace verge::dds::detail
