// The one way every executable of the project turns its command line and its
// errors into an exit status (README "Exit statuses"): --help is 0, a bad
// flag 2 (CLI11 prints why); then `body` runs, and an InputError (a file, a
// flag value, a configuration key) is 2 and any other failure 1, each printed
// as "<program>: <what>" on stderr.
//
//   CLI::App app{"sim_head: ..."};
//   app.add_option(...);
//   return verge::RunMain("sim_head", app, argc, argv, [&] { ...; return app.Run(); });
#pragma once

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "common/data_dir.h"  // DataPath() for the default --config of each process
#include "common/error.h"

namespace verge {

// --log-level, the same in every executable (common/log.h: log::Init).
inline void AddLogLevelFlag(CLI::App& app, std::string& level) {
  app.add_option("--log-level", level, "trace, debug, info, warn (default), error, off; or $VERGE_LOG");
}
inline void AddLogLevelFlag(CLI::App& app, std::optional<std::string>& level) {
  app.add_option("--log-level", level, "trace, debug, info, warn (default), error, off; or $VERGE_LOG");
}

template <typename Body>
int RunMain(std::string_view program, CLI::App& app, int argc, char** argv, Body&& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace verge
