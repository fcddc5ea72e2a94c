// scheduler: allocates perception-action cycles among the tasks on the DDS
// domain (issue 7). See scheduler_process.h and docs/SCHEDULER.md.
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
#include "dds/dds_flags.h"
#include "scheduler/allocation.h"
#include "dds/clock_skew.h"
#include "scheduler_process.h"

int main(int argc, char** argv) {
  using namespace verge;
  std::atomic<sched::SchedulerProcess*> process_ptr{nullptr};
  signals::Install();  // before any thread: see common/signals.h
  SignalThread signal_thread([&](int signo) {
    if (signo == SIGUSR1) return;
    if (auto* p = process_ptr.load()) p->stop();
  });

  CLI::App app{"scheduler: allocates perception-action cycles among competing anytime tasks over DDS"};
  std::string config, csv, policy, log_level;
  int frames = -1;
  verge::dds::DdsFlags dds_flags;
  double time_scale = 0, duration = -1;
  std::optional<double> clock_skew_tolerance;
  app.add_option("--config", config, "scheduler YAML (default: built-in defaults; see deploy/config/scheduler.yaml)");
  verge::dds::AddDdsFlags(app, dds_flags);
  app.add_option("--time-scale", time_scale, "clock seconds per wall second (default 1, or the config's)");
  app.add_option("--frames", frames, "stop after N frames (0: until SIGINT/SIGTERM)");
  app.add_option("--duration", duration, "stop after this many wall seconds (0: no limit)");
  app.add_option("--policy", policy, "allocation policy: " + [] {
    std::string s;
    for (const auto& n : sched::PolicyNames()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }());
  app.add_option("--csv", csv, "write the frame log (one CSV row per frame) to FILE");
  app.add_option("--clock-skew-tolerance", clock_skew_tolerance,
                 "warn when a task's timestamps are off by more than S seconds (default 0.02; 0: off)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn (default), error, off; or $VERGE_LOG");
  return RunMain("scheduler", app, argc, argv, [&] {
    log::Init("scheduler", log_level);
    sched::SchedulerProcessOptions options;
    if (!config.empty()) options = sched::SchedulerProcessOptions::FromYaml(config);
    if (time_scale != 0) {
      if (!(time_scale > 0 && time_scale <= 1000)) throw InputError("--time-scale", "must be in (0, 1000]");
      options.time_scale = time_scale;
    }
    if (frames >= 0) options.frames = frames;
    if (duration >= 0) options.duration_s = duration;
    if (!policy.empty()) {
      sched::MakePolicy(policy, "--policy");
      options.scheduler.policy = policy;
    }
    if (!csv.empty()) options.csv_path = csv;
    if (clock_skew_tolerance)
      options.clock_skew_tolerance_s = verge::dds::CheckClockSkewTolerance(*clock_skew_tolerance, "--clock-skew-tolerance");
    options.dds = verge::dds::ResolveDds(options.dds, dds_flags);
    sched::SchedulerProcess process(std::move(options));
    process_ptr = &process;
    if (signals::StopRequested()) return kExitOk;
    process.run();
    process_ptr = nullptr;
    return kExitOk;
  });
}
