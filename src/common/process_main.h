// The one way every executable of the project turns its command line and its
// errors into an exit status (README "Exit statuses"): --help is 0, a bad
// flag 2 (CLI11 prints why); then `body` runs, and an InputError (a file, a
// flag value, a configuration key) is 2 and any other failure 1, each printed
// as "<program>: <what>" on stderr ("<program>: error: <what>" and
// "<program>: failed: <what>" with kToolErrorWords). An error thrown by a
// subcommand's callback, which runs while the command line is parsed, counts
// as one of `body`'s.
//
//   CLI::App app{"sim_head: ..."};
//   app.add_option(...);
//   return verge::RunMain("sim_head", app, argc, argv, [&] { ...; return app.Run(); });
//
// StopOnSignal: the SIGINT/SIGTERM/SIGHUP stop of a process object's Run().
#pragma once

#include <CLI/CLI.hpp>

#include <atomic>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "common/data_dir.h"  // DataPath() for the default --config of each process
#include "common/error.h"
#include "common/signals.h"

namespace verge {

// --log-level, the same in every executable (common/log.h: log::Init);
// `level` is a std::string or a std::optional<std::string>.
template <typename Level>
void AddLogLevelFlag(CLI::App& app, Level& level) {
  app.add_option("--log-level", level, "trace, debug, info, warn (default), error, off; or $VERGE_LOG");
}

// What RunMain prints between "<program>: " and an error's text.
struct ErrorWords {
  std::string_view input_error;  // before an InputError's
  std::string_view failure;      // before any other exception's
};
// The words of the tools for people (verge, verge_launch).
inline constexpr ErrorWords kToolErrorWords{"error: ", "failed: "};

template <typename Body>
int RunMain(std::string_view program, CLI::App& app, int argc, char** argv, Body&& body, ErrorWords words = {}) {
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e) == 0 ? kExitOk : kExitBadInput;
    }
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": " << words.input_error << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << words.failure << e.what() << "\n";
    return kExitFailure;
  }
}

// Stops the Process object that Run(process) runs, by its thread-safe Stop(),
// when SIGINT, SIGTERM or SIGHUP arrives (SIGUSR1 does nothing); a signal
// thread of its own. signals::Install() must have run (first thing in main).
//
//   verge::signals::Install();
//   verge::StopOnSignal<sched::SchedulerProcess> stop_on_signal;
//   ...
//   return verge::RunMain("scheduler", app, argc, argv, [&] {
//     sched::SchedulerProcess process(std::move(options));
//     return stop_on_signal.Run(process);
//   });
template <class Process>
class StopOnSignal {
 public:
  // process.Run() unless a stop signal came already (start-up may be long);
  // kExitOk.
  int Run(Process& process) {
    process_ = &process;
    if (!signals::StopRequested()) process.Run();
    process_ = nullptr;
    return kExitOk;
  }

 private:
  std::atomic<Process*> process_{nullptr};
  SignalThread thread_{[this](int signo) {
    if (signo == SIGUSR1) return;
    if (auto* p = process_.load()) p->Stop();
  }};
};

}  // namespace verge
