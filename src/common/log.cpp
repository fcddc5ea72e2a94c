#include "common/log.h"

#include <spdlog/sinks/stdout_sinks.h>

#include <cstdlib>
#include <mutex>

#include "common/error.h"

namespace verge::log {
namespace {

std::mutex g_mutex;
std::string g_component = "verge";
spdlog::level::level_enum g_level = spdlog::level::warn;
spdlog::sink_ptr Sink() {
  static spdlog::sink_ptr sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  return sink;
}

std::shared_ptr<spdlog::logger> Make(const std::string& part) {
  auto logger = std::make_shared<spdlog::logger>(part, Sink());
  logger->set_pattern("ts=%Y-%m-%dT%H:%M:%S.%eZ level=%l comp=" + g_component + " part=%n msg=\"%v\"",
                      spdlog::pattern_time_type::utc);
  logger->set_level(g_level);
  return logger;
}

}  // namespace

spdlog::level::level_enum ParseLevel(const std::string& name, const std::string& input) {
  static const char* kNames[] = {"trace", "debug", "info", "warn", "error", "critical", "off"};
  for (int i = 0; i < 7; ++i) {
    if (name == kNames[i]) return static_cast<spdlog::level::level_enum>(i);
  }
  throw InputError(input, "unknown log level '" + name + "' (trace, debug, info, warn, error, off)");
}

void Init(const std::string& component, const std::string& level) {
  std::lock_guard lock(g_mutex);
  g_component = component;
  if (!level.empty()) {
    g_level = ParseLevel(level, "--log-level");
  } else if (const char* env = std::getenv("VERGE_LOG"); env && *env) {
    g_level = ParseLevel(env, "VERGE_LOG");
  }
  spdlog::drop_all();
  auto logger = Make("main");
  spdlog::set_default_logger(logger);
}

std::shared_ptr<spdlog::logger> Get(const std::string& part) {
  std::lock_guard lock(g_mutex);
  if (auto existing = spdlog::get(part)) return existing;
  auto logger = Make(part);
  spdlog::register_logger(logger);
  return logger;
}

}  // namespace verge::log
