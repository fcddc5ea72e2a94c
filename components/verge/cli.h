// Subcommand registration for the `verge` tool. Each cmd_<area>.cpp defines
//
//   static verge::cli::Registrar reg("match", [](CLI::App& app) { ... });
//
// where the function adds one subcommand (with its own --help) to `app`.
// A subcommand reports bad input by throwing verge::InputError; main() prints
// it and exits with status 2.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "vision/fovea.h"

namespace verge::cli {

using RegisterFn = std::function<void(CLI::App& app)>;

struct Registrar {
  Registrar(const std::string& order_key, RegisterFn fn);
};

// Adds every registered subcommand to `app`, in order of their keys.
void RegisterAll(CLI::App& app);

// Adds `--matcher fixed|dense` to `cmd`, stored as text in `value` ("" when
// absent); MatcherFlag parses it (InputError "--matcher: ..." on a bad name),
// or returns `fallback` (the scenario's matcher) when the flag was not given.
void AddMatcherOption(CLI::App* cmd, std::string* value);
MatcherKind MatcherFlag(const std::string& value, MatcherKind fallback);

// The project's source folder (for default configuration files and scripts).
std::string SourceDir();

// Runs a plotting script from tools/plots/ with Debian's python3-matplotlib:
// `python3 tools/plots/<script> <args...>`. Throws std::runtime_error when it fails.
void RunPlotScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace verge::cli
