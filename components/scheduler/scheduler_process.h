// The scheduler process: SchedulerCore served over Fast DDS.
//
// Subscribes to performance profiles, cycle requests and task outcomes (and
// the liveliness of their writers), publishes cycle grants, and runs the core
// on a real-time event loop whose clock may run `time_scale` times faster
// than the wall clock (tests, soaks). Every DDS callback only converts the
// sample and posts it to the loop; the core is touched on the loop thread
// alone.
//
// Clocks: the core plans on the loop's clock (seconds from the process start,
// scaled). Samples carry Unix seconds: a grant's start and deadline are
// mapped to Unix time and its period to wall seconds (period_s / time_scale),
// so a task needs no notion of the scale. The age of a conditional profile is
// measured from the sample's source timestamp (SampleMeta), not its receipt.
//
// Tasks: a task is known by the writers of its samples. When a writer of a
// task loses liveliness (or goes away with its killed process), the task's
// liveliness is lost (the core withdraws or cuts its grants and re-plans);
// when it comes back, it has joined again. A disposed overall profile
// instance means the task left. A request that arrives before its task's
// first profile (the two topics are not ordered) waits `request_grace_s`
// wall seconds for it and is then rejected as from an unknown task.
//
// Grant readers: a task is granted cycles only while the grant writer has
// matched a grant reader of the DDS participant its samples come from
// (scheduler/grant_reader_gate.h): a grant written before that match would
// be lost (the grant topic is volatile), which once happened to a component
// whose first profile arrived within milliseconds of its reader's creation.
// A task waiting for its reader longer than `grant_reader_report_s` wall
// seconds is logged (`no grant reader task=...`) and counted; it keeps
// waiting. A task whose last grant reader goes away is not granted until one
// matches again.
//
// Task owners (scheduler/task_owners.h): the participant whose profile made
// a task owns it; profiles, requests and outcomes naming the task from any
// other participant are logged (`conflict <what> task=...`) and counted, and
// change neither the plan nor the grant-reader gate. When the owner leaves,
// the latest conflicting participant still alive takes over with the
// profiles it sent meanwhile.
//
// Missing outcomes: a grant whose outcome has not arrived `outcome_grace_s`
// wall seconds after its end is a miss, in the frame log's deadline_misses
// and in the run's outcomes_missing (SchedulerCore::CheckOutcomes).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "dds/dds_choice.h"
#include "scheduler/scheduler_core.h"

namespace verge::sched {

struct SchedulerProcessOptions {
  SchedulerConfig scheduler;
  double time_scale = 1.0;       // clock seconds per wall second
  int frames = 0;                // stop after this many frames (0: until SIGINT/SIGTERM)
  double duration_s = 0.0;       // stop after this many wall seconds (0: no limit)
  double first_frame_s = 1.0;    // clock time of frame 0 (time for discovery)
  double request_grace_s = 2.0;  // wall seconds a request waits for its task's profile
  double grant_reader_report_s = 2.0;  // wall seconds a task waits for its grant reader before it is logged
  // Wall seconds a matched grant reader must have been matched before its
  // task is granted (the reader's side of the match may come later than the
  // writer's: scheduler/grant_reader_gate.h).
  double grant_reader_settle_s = 0.25;
  double outcome_grace_s = 1.0;  // wall seconds after a grant's end its outcome may take
  std::string csv_path;          // frame log (CSV), "" none
  dds::DdsChoice dds;  // domain and QoS profile (dds/dds_choice.h: flag, environment, file, default)
  // Warn when a task's timestamps (profiles, requests, outcomes) are off by
  // more than this (dds/clock_skew.h); 0: off.
  double clock_skew_tolerance_s = 0.020;

  // Reads a scheduler YAML file (deploy/config/scheduler.yaml): `scheduler:`
  // (SchedulerConfig::FromYaml) and time_scale, frames, duration_s,
  // first_frame_s, request_grace_s, grant_reader_report_s, grant_reader_settle_s, outcome_grace_s, csv,
  // domain, qos_profile, clock_skew_tolerance_s. Relative `csv` paths
  // are relative to the working folder. Throws InputError naming the file and key.
  static SchedulerProcessOptions FromYaml(const std::string& path);
};

// Totals of one run (also logged at the end).
struct SchedulerRunSummary {
  int64_t frames = 0;
  int64_t grants_published = 0;  // grant samples written (revisions included)
  int64_t grant_write_failures = 0;
  int64_t grants_repeated = 0;  // early grants written again (the discovery race, scheduler_process.cpp)
  int64_t outcomes_accepted = 0;
  int64_t rejected_samples = 0;  // refused by DDS validation (bad fields)
  int64_t rejected_by_core = 0;  // refused by the core (unknown task or grant, k > max_k, ...)
  int64_t grant_reader_waits = 0;  // live tasks logged as waiting grant_reader_report_s for their grant reader
  int64_t conflicts = 0;          // samples for a task from another participant than its owner
  int64_t outcomes_missing = 0;   // grants whose outcome did not arrive by their end + outcome_grace_s
  double predicted_sum = 0, realised_sum = 0;
  std::vector<std::string> calibration_flagged;
};

// Alike AnytimeTaskProcess (components/anytime_task) on purpose: the two
// processes share the shape Run / thread-safe Stop / pimpl, not their code.
class SchedulerProcess {
 public:
  // Throws InputError on bad options, std::runtime_error when DDS fails.
  explicit SchedulerProcess(SchedulerProcessOptions options);
  ~SchedulerProcess();
  SchedulerProcess(const SchedulerProcess&) = delete;
  SchedulerProcess& operator=(const SchedulerProcess&) = delete;

  // Serves until Stop(), `frames` frames or `duration_s`. Returns the summary.
  SchedulerRunSummary Run();
  // Thread-safe (e.g. from a signal thread).
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace verge::sched
