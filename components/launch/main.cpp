// verge_launch: starts the processes of a launch configuration
// (deploy/launch/*.yaml), prefixes their output, forwards SIGINT/SIGTERM,
// restarts what the configuration says, and stops everything cleanly.
// Format and exit statuses: docs/DEPLOY.md, launch_config.h, supervisor.h.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"
#include "launch_config.h"
#include "supervisor.h"

#ifndef VERGE_SOURCE_DIR
#define VERGE_SOURCE_DIR ""
#endif

namespace {

std::string ExecutableDir(const char* argv0) {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) self = std::filesystem::absolute(argv0);
  return self.parent_path().string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"verge_launch: run a deployment's processes from a launch file (deploy/launch/*.yaml)"};
  std::string file, log_level;
  double duration_s = -1;
  bool check = false, no_prefix = false;
  app.add_option("file", file, "launch configuration (YAML)")->required();
  app.add_option("--duration", duration_s, "stop everything after S seconds (overrides duration_s)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--check", check, "check the launch file, print the resolved processes and exit (0 or 2)");
  app.add_flag("--no-prefix", no_prefix, "do not prefix output lines with the process name");
  std::optional<int> domain;
  std::optional<std::string> qos_profile;
  app.add_option("--domain", domain,
                 "DDS domain id of every process (default: $VERGE_DDS_DOMAIN, else the launch file's domain)")
      ->check(CLI::Range(0, 232));
  app.add_option("--qos-profile", qos_profile,
                 "QoS profile of every process (default: $VERGE_QOS_PROFILE, else the launch file's qos.profile)");
  verge::AddLogLevelFlag(app, log_level);
  return verge::RunMain("verge_launch", app, argc, argv, [&] {
    verge::log::Init("launch", log_level);
    verge::launch::LoadContext context;
    context.bin_dir = ExecutableDir(argv[0]);
    context.source_dir = VERGE_SOURCE_DIR;
    context.domain = domain;
    context.qos_profile = qos_profile;
    verge::launch::LaunchConfig config = verge::launch::LoadLaunchConfig(file, context);
    if (duration_s >= 0) config.duration_s = duration_s;
    if (check) {
      std::cout << "launch " << config.name << " (" << config.path << "): " << config.processes.size()
                << " processes, stop timeout " << config.stop_timeout_s << " s\n";
      for (const auto& p : config.processes) {
        std::cout << "  " << p.name << ": " << p.command;
        for (const auto& a : p.args) std::cout << " " << a;
        std::cout << "\n    restart " << verge::launch::ToString(p.restart.policy) << " (max "
                  << p.restart.max_restarts << ", delay " << p.restart.delay_s << " s)"
                  << (p.required ? ", required" : ", optional");
        if (!p.qos_profile.empty()) std::cout << ", qos " << p.qos_profile;
        std::cout << "\n";
        for (const auto& [k, v] : p.environment) std::cout << "    " << k << "=" << v << "\n";
      }
      return verge::kExitOk;
    }
    verge::launch::SupervisorOptions options;
    options.prefix_output = !no_prefix;
    options.color = ::isatty(1) && ::isatty(2);
    verge::launch::Supervisor supervisor(std::move(config), options);
    return supervisor.Run();
  }, verge::kToolErrorWords);
}
