// Structured, quiet-by-default logging: one logfmt line per event on stderr.
//
//   ts=2026-12-12T06:01:02.123Z level=warn comp=vergence part=camera msg="frame timeout" seq=12
//
// `ts`, `level` (trace, debug, info, warn, error, critical), `comp` (the
// process), `part` (the logger) and `msg` come first, then the event's own
// fields. A call site writes its fields into the message as key=value:
//
//   Log()->warn("frame timeout seq={} waited_s={:.3f}", seq, waited);
//
// and the formatter (FormatLogfmtBody) takes every `key=value` word out as a
// field and keeps the other words, in order, as `msg`; values with spaces,
// quotes or '=' are quoted with \" and \\ escapes, as logfmt parsers expect.
// A value of a field written as key="..." keeps its spaces.
//
// The default level is `warn`; `--log-level` flags and the VERGE_LOG
// environment variable (trace, debug, info, warn, error, off) change it.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <string_view>

namespace verge::log {

// Installs the process-wide logger for `component`. `level` empty means
// VERGE_LOG or, failing that, "warn". Throws InputError on an unknown level.
void Init(const std::string& component, const std::string& level = "");

// The logger of a sub-part (e.g. "can", "sdo"); shares the process sink.
std::shared_ptr<spdlog::logger> Get(const std::string& part);

// Parses a level name; throws InputError naming `input` on an unknown one.
spdlog::level::level_enum ParseLevel(const std::string& name, const std::string& input);

// `msg=... key=value ...` of one event from the text of a call site (above).
std::string FormatLogfmtBody(std::string_view text);

// A logfmt value, quoted and escaped when it has to be (empty, spaces, '=',
// quotes, control characters).
std::string LogfmtValue(std::string_view value);

}  // namespace verge::log
