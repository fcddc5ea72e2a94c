// anytime_task: a synthetic anytime task as a DDS process.
//
// Its profile comes from YAML (scheduler/synthetic_task.h: concave, convex,
// step, table, a profiles file, or several states with conditional
// profiles). It publishes its overall (serving) profile and standing request,
// executes every grant addressed to it (GrantTracker: a repeated or older
// revision is ignored, a later one shortens or revokes the grant) by doing
// the work for each of its cycles at the grant's period, and reports an
// outcome drawn from the profile at the grant's end. A state-dependent task
// draws its state every `state_period_s` and publishes the conditional
// profile of that state. On stop it disposes its profiles: the scheduler
// sees the task leave.
//
// Config file (deploy/config/anytime_*.yaml; every key optional but the profile):
//   task: task_a                 # --task overrides
//   weight: 1.0                  # request
//   required_success: 0.8        # request; absent: none
//   max_k: 8                     # request: at most this many cycles
//   profile: {shape: concave, r_max: 0.95, rate: 0.4, max_k: 10}   # or states: [...]
//   state_persistence: 0.5       # state-dependent tasks
//   state_period_s: 14           # scheduler-clock seconds between state draws
//   drop_probability: 0.0        # each executed cycle dropped with it
//   work_fraction: 0.2           # of each cycle period spent computing
//   seed: 1
//   clock_skew_tolerance_s: 0.02 # warn when grants' issued_at is off by more (dds/clock_skew.h); 0: off
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "dds/dds_choice.h"
#include "scheduler/synthetic_task.h"

namespace verge::sched {

struct AnytimeTaskOptions {
  std::string task = "task";
  std::optional<SyntheticTask> synthetic;  // empty: a default concave profile
  double weight = 1.0;
  std::optional<double> required_success;
  int max_k = 0;                  // 0: no cap
  double state_period_s = 14.0;   // scheduler-clock seconds
  double work_fraction = 0.2;
  uint64_t seed = 1;
  double time_scale = 1.0;        // of the scheduler's clock (state_period_s only)
  double duration_s = 0.0;        // stop after this many wall seconds (0: no limit)
  dds::DdsChoice dds;  // domain and QoS profile (dds/dds_choice.h: flag, environment, file, default)
  double clock_skew_tolerance_s = 0.020;  // warn when the scheduler's grant stamps are off by more (0: off)

  // Reads the file (format above); `task_override` replaces its `task`.
  // Throws InputError naming the file and key.
  static AnytimeTaskOptions FromYaml(const std::string& path, const std::string& task_override);
};

struct AnytimeTaskSummary {
  int64_t grants_started = 0, revisions = 0, revoked = 0, ignored = 0, outcomes = 0, successes = 0;
  int64_t cycles_executed = 0;
};

// Alike SchedulerProcess (components/scheduler) on purpose: the two processes
// share the shape Run / thread-safe Stop / pimpl, not their code.
class AnytimeTaskProcess {
 public:
  explicit AnytimeTaskProcess(AnytimeTaskOptions options);
  ~AnytimeTaskProcess();
  AnytimeTaskProcess(const AnytimeTaskProcess&) = delete;
  AnytimeTaskProcess& operator=(const AnytimeTaskProcess&) = delete;

  AnytimeTaskSummary Run();
  void Stop();  // thread-safe

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace verge::sched
