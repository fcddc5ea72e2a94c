// scheduler: allocates perception-action cycles among the tasks on the DDS
// domain. See scheduler_process.h and docs/SCHEDULER.md.
//
//   scheduler [--config deploy/config/scheduler.yaml] [--domain N] [--time-scale X]
//             [--frames N] [--policy NAME] [--csv FILE] [--log-level info]
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>

#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"
#include "common/signals.h"
#include "dds/process_flags.h"
#include "scheduler/allocation.h"
#include "scheduler_process.h"

int main(int argc, char** argv) {
  using namespace verge;
  signals::Install();  // before any thread: see common/signals.h
  StopOnSignal<sched::SchedulerProcess> stop_on_signal;

  CLI::App app{"scheduler: allocates perception-action cycles among competing anytime tasks over DDS"};
  std::string config, csv, policy;
  int frames = -1;
  verge::dds::ProcessFlags flags;
  double duration = -1;
  // Alike the flags of components/anytime_task/main.cpp on purpose: the shared ones are
  // AddProcessFlags', the rest each process's own.
  app.add_option("--config", config, "scheduler YAML (default: built-in defaults; see deploy/config/scheduler.yaml)");
  verge::dds::AddProcessFlags(
      app, flags,
      {.time_scale_help = "clock seconds per wall second (default 1, or the config's)",
       .clock_skew_help = "warn when a task's timestamps are off by more than S seconds (default 0.02; 0: off)"});
  app.add_option("--frames", frames, "stop after N frames (0: until SIGINT/SIGTERM)");
  app.add_option("--duration", duration, "stop after this many wall seconds (0: no limit)");
  app.add_option("--policy", policy, "allocation policy: " + [] {
    std::string s;
    for (const auto& n : sched::PolicyNames()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }());
  app.add_option("--csv", csv, "write the frame log (one CSV row per frame) to FILE");
  return RunMain("scheduler", app, argc, argv, [&] {
    log::Init("scheduler", flags.log_level.value_or(""));
    sched::SchedulerProcessOptions options;
    if (!config.empty()) options = sched::SchedulerProcessOptions::FromYaml(config);
    if (flags.time_scale) options.time_scale = verge::dds::CheckTimeScale(*flags.time_scale, "--time-scale");
    if (frames >= 0) options.frames = frames;
    if (duration >= 0) options.duration_s = duration;
    if (!policy.empty()) {
      sched::MakePolicy(policy, "--policy");
      options.scheduler.policy = policy;
    }
    if (!csv.empty()) options.csv_path = csv;
    verge::dds::ApplySkewAndDdsFlags(options, flags);
    sched::SchedulerProcess process(std::move(options));
    return stop_on_signal.Run(process);
  });
}
