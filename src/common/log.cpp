#include "common/log.h"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <cstdlib>
#include <mutex>
#include <vector>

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

constexpr const char* kLevelNames[] = {"trace", "debug", "info", "warn", "error", "critical", "off"};

bool IsKeyChar(char c, bool first) {
  const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  return first ? alpha : alpha || (c >= '0' && c <= '9') || c == '.' || c == '-';
}

// The length of the key of `word` when it is key=value, else 0.
size_t KeyLength(std::string_view word) {
  const size_t eq = word.find('=');
  if (eq == std::string_view::npos || eq == 0) return 0;
  for (size_t i = 0; i < eq; ++i) {
    if (!IsKeyChar(word[i], i == 0)) return 0;
  }
  return eq;
}

// Words of `text` split at spaces; a value quoted right after its '='
// (key="a b" or key='a b', with \" escapes) stays inside its word.
std::vector<std::string_view> Words(std::string_view text) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    if (i >= text.size()) break;
    const size_t start = i;
    char quote = 0;
    for (; i < text.size(); ++i) {
      const char c = text[i];
      if (quote) {
        if (c == '\\' && i + 1 < text.size()) {
          ++i;
        } else if (c == quote) {
          quote = 0;
        }
      } else if ((c == '"' || c == '\'') && i > start && text[i - 1] == '=') {
        quote = c;
      } else if (c == ' ') {
        break;
      }
    }
    out.push_back(text.substr(start, i - start));
  }
  return out;
}

// The text of a value written key="..." or key='...' (escapes undone);
// other values as they are.
std::string Unquoted(std::string_view v) {
  if (v.size() < 2 || (v.front() != '"' && v.front() != '\'') || v.back() != v.front()) return std::string(v);
  std::string out;
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    if (v[i] == '\\' && i + 2 < v.size()) ++i;
    out += v[i];
  }
  return out;
}

class LevelFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    const std::string_view name = kLevelNames[static_cast<int>(msg.level)];
    dest.append(name.data(), name.data() + name.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<LevelFlag>(); }
};

class BodyFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    const std::string body = FormatLogfmtBody(std::string_view(msg.payload.data(), msg.payload.size()));
    dest.append(body.data(), body.data() + body.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<BodyFlag>(); }
};

std::shared_ptr<spdlog::logger> Make(const std::string& part) {
  auto logger = std::make_shared<spdlog::logger>(part, Sink());
  auto formatter = std::make_unique<spdlog::pattern_formatter>(spdlog::pattern_time_type::utc);
  formatter->add_flag<LevelFlag>('*').add_flag<BodyFlag>('&');
  formatter->set_pattern("ts=%Y-%m-%dT%H:%M:%S.%eZ level=%* comp=" + LogfmtValue(g_component) + " part=" +
                         LogfmtValue(part) + " %&");
  logger->set_formatter(std::move(formatter));
  logger->set_level(g_level);
  return logger;
}

}  // namespace

std::string LogfmtValue(std::string_view value) {
  bool quote = value.empty();
  for (const char c : value) {
    if (c == ' ' || c == '=' || c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20) quote = true;
  }
  if (!quote) return std::string(value);
  std::string out = "\"";
  for (const char c : value) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string FormatLogfmtBody(std::string_view text) {
  std::string msg, fields;
  for (const std::string_view word : Words(text)) {
    const size_t key = KeyLength(word);
    const std::string_view name = word.substr(0, key);
    // The header's keys cannot be repeated: their words stay in the message.
    if (key == 0 || name == "ts" || name == "level" || name == "comp" || name == "part" || name == "msg") {
      if (key != 0 && name == "msg") {
        msg += (msg.empty() ? "" : " ") + Unquoted(word.substr(key + 1));
      } else {
        msg += (msg.empty() ? "" : " ") + std::string(word);
      }
      continue;
    }
    fields += ' ';
    fields += name;
    fields += '=';
    fields += LogfmtValue(Unquoted(word.substr(key + 1)));
  }
  return "msg=" + LogfmtValue(msg) + fields;
}

spdlog::level::level_enum ParseLevel(const std::string& name, const std::string& input) {
  for (int i = 0; i < 7; ++i) {
    if (name == kLevelNames[i]) return static_cast<spdlog::level::level_enum>(i);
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
