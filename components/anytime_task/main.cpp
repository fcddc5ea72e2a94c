// anytime_task: a synthetic anytime task competing for the scheduler's cycles
// over DDS. See anytime_task_process.h.
//
//   anytime_task [--config deploy/config/anytime_concave.yaml] [--task NAME] [--domain N]
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>

#include "anytime_task_process.h"
#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"
#include "common/signals.h"
#include "dds/process_flags.h"

int main(int argc, char** argv) {
  using namespace verge;
  signals::Install();  // before any thread: see common/signals.h
  StopOnSignal<sched::AnytimeTaskProcess> stop_on_signal;

  CLI::App app{"anytime_task: a synthetic anytime task (profile from YAML) served by the scheduler over DDS"};
  std::string config, task;
  verge::dds::ProcessFlags flags;
  double duration = 0.0;
  uint64_t seed = 0;
  // Alike the flags of components/scheduler/main.cpp on purpose: the shared ones are
  // AddProcessFlags', the rest each process's own.
  app.add_option("--config", config, "task YAML (deploy/config/anytime_*.yaml); default: a concave profile, K = 10");
  app.add_option("--task", task, "task name (overrides the config's `task`)");
  verge::dds::AddProcessFlags(
      app, flags,
      {.time_scale_help = "the scheduler's time scale (for state_period_s; default 1)",
       .clock_skew_help = "warn when the scheduler's grant stamps are off by more than S seconds (default 0.02; 0: off)"});
  app.add_option("--seed", seed, "random seed (overrides the config's)");
  app.add_option("--duration", duration, "stop after this many wall seconds (0: no limit)");
  return RunMain("anytime_task", app, argc, argv, [&] {
    log::Init("anytime_task", flags.log_level.value_or(""));
    sched::AnytimeTaskOptions options;
    if (!config.empty()) {
      options = sched::AnytimeTaskOptions::FromYaml(config, task);
    } else if (!task.empty()) {
      options.task = task;
    }
    if (duration < 0) throw InputError("--duration", "must not be negative");
    options.time_scale = verge::dds::CheckTimeScale(flags.time_scale.value_or(1.0), "--time-scale");
    options.duration_s = duration;
    if (seed) options.seed = seed;
    verge::dds::ApplySkewAndDdsFlags(options, flags);
    sched::AnytimeTaskProcess process(std::move(options));
    return stop_on_signal.Run(process);
  });
}
