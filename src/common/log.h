// Structured, quiet-by-default logging (logfmt lines on stderr).
//
//   ts=2026-12-12T06:01:02.123Z level=warn comp=vergence msg="frame timeout" seq=12
//
// The default level is `warn`; `--log-level` flags and the VERGE_LOG
// environment variable (trace, debug, info, warn, error, off) change it.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace verge::log {

// Installs the process-wide logger for `component`. `level` empty means
// VERGE_LOG or, failing that, "warn". Throws InputError on an unknown level.
void Init(const std::string& component, const std::string& level = "");

// The logger of a sub-part (e.g. "can", "sdo"); shares the process sink.
std::shared_ptr<spdlog::logger> Get(const std::string& part);

// Parses a level name; throws InputError naming `input` on an unknown one.
spdlog::level::level_enum ParseLevel(const std::string& name, const std::string& input);

}  // namespace verge::log
