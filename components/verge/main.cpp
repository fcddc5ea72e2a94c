// verge: the command-line tool for people. `verge --help` lists the
// subcommands; every subcommand has its own --help.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli.h"
#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"

int main(int argc, char** argv) {
  CLI::App app{"verge: learned real-time binocular vergence (match, sim, can, train, evaluate, report, ...)"};
  app.require_subcommand(1);
  std::string log_level;
  verge::AddLogLevelFlag(app, log_level);
  app.parse_complete_callback([&] { verge::log::Init("verge", log_level); });
  verge::cli::RegisterAll(app);
  // The subcommand runs in app.parse (its callback), inside RunMain's catch.
  return verge::RunMain("verge", app, argc, argv, [] { return verge::kExitOk; }, verge::kToolErrorWords);
}
