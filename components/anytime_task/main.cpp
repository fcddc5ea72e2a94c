// anytime_task: a synthetic anytime task competing for the scheduler's cycles
// over DDS (issue 7). See anytime_task_process.h.
//
//   anytime_task [--config deploy/config/anytime_concave.yaml] [--task NAME] [--domain N]
#include <CLI/CLI.hpp>

#include <atomic>
#include <iostream>
#include <optional>

#include "anytime_task_process.h"
#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"
#include "common/signals.h"
#include "dds/clock_skew.h"
#include "dds/dds_flags.h"

int main(int argc, char** argv) {
  using namespace verge;
  std::atomic<sched::AnytimeTaskProcess*> process_ptr{nullptr};
  signals::Install();  // before any thread: see common/signals.h
  SignalThread signal_thread([&](int signo) {
    if (signo == SIGUSR1) return;
    if (auto* p = process_ptr.load()) p->stop();
  });

  CLI::App app{"anytime_task: a synthetic anytime task (profile from YAML) served by the scheduler over DDS"};
  std::string config, task, log_level;
  verge::dds::DdsFlags dds_flags;
  double time_scale = 1.0, duration = 0.0;
  uint64_t seed = 0;
  std::optional<double> clock_skew_tolerance;
  app.add_option("--config", config, "task YAML (deploy/config/anytime_*.yaml); default: a concave profile, K = 10");
  app.add_option("--task", task, "task name (overrides the config's `task`)");
  verge::dds::AddDdsFlags(app, dds_flags);
  app.add_option("--time-scale", time_scale, "the scheduler's time scale (for state_period_s; default 1)");
  app.add_option("--seed", seed, "random seed (overrides the config's)");
  app.add_option("--duration", duration, "stop after this many wall seconds (0: no limit)");
  app.add_option("--clock-skew-tolerance", clock_skew_tolerance,
                 "warn when the scheduler's grant stamps are off by more than S seconds (default 0.02; 0: off)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn (default), error, off; or $VERGE_LOG");
  return RunMain("anytime_task", app, argc, argv, [&] {
    log::Init("anytime_task", log_level);
    sched::AnytimeTaskOptions options;
    if (!config.empty()) {
      options = sched::AnytimeTaskOptions::FromYaml(config, task);
    } else if (!task.empty()) {
      options.task = task;
    }
    if (!(time_scale > 0 && time_scale <= 1000)) throw InputError("--time-scale", "must be in (0, 1000]");
    if (duration < 0) throw InputError("--duration", "must not be negative");
    options.time_scale = time_scale;
    options.duration_s = duration;
    if (seed) options.seed = seed;
    if (clock_skew_tolerance)
      options.clock_skew_tolerance_s = verge::dds::CheckClockSkewTolerance(*clock_skew_tolerance, "--clock-skew-tolerance");
    options.dds = verge::dds::ResolveDds(options.dds, dds_flags);
    sched::AnytimeTaskProcess process(std::move(options));
    process_ptr = &process;
    if (signals::StopRequested()) return kExitOk;
    process.run();
    process_ptr = nullptr;
    return kExitOk;
  });
}
