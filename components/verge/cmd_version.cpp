// `verge version`: prints the tool's version and the libraries it was built with.
#include <opencv2/core/version.hpp>

#include <iostream>

#include "cli.h"

namespace {
verge::cli::Registrar reg("zz-version", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the version of verge and of the libraries it uses");
  cmd->callback([] {
    std::cout << "verge 0.1.0 (OpenCV " << CV_VERSION << ")\n";
  });
});
}  // namespace
