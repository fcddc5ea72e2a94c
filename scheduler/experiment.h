// Scheduler-policy experiments: synthetic anytime tasks (and
// profiles read from files) compete for the cycles of each frame; the same
// SchedulerCore as the scheduler process decides, on a virtual clock.
// `verge experiment FILE.yaml` reads an ExperimentSpec and prints the table.
// File format: docs/SCHEDULER.md.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scheduler/scheduler_core.h"
#include "scheduler/synthetic_task.h"

namespace verge::sched {

struct ExperimentTask {
  SyntheticTask task;
  TaskRequest request;
  double join_s = 0.0;
  double leave_s = std::numeric_limits<double>::infinity();  // leaves (OnTaskLeft)
  double lost_s = std::numeric_limits<double>::infinity();   // dies (liveliness lost)
};

struct ExperimentSpec {
  std::string name;
  std::string path;
  int frames = 100;
  std::vector<uint64_t> seeds{1};
  std::vector<std::string> policies{"exact"};
  // Also run every policy with overall profiles only and report the gain of
  // conditional ones.
  bool compare_conditional = false;
  SchedulerConfig scheduler;
  std::vector<ExperimentTask> tasks;
  // Throws InputError naming the file and key on anything wrong.
  static ExperimentSpec Load(const std::string& path);
};

struct FrameSample {
  std::string policy;
  std::string profiles;  // "default", or "conditional" / "overall" with compare_conditional
  uint64_t seed = 0;
  FrameRecord record;
};

struct PolicyResult {
  std::string policy;
  std::string profiles;
  int64_t frames = 0;
  double realised_mean = 0, realised_ci_low = 0, realised_ci_high = 0;
  double predicted_mean = 0;
  int64_t requirements = 0, requirements_met = 0;
  int64_t deadline_misses = 0;
  int64_t shortened = 0;
  int64_t grants = 0;
  double decision_us_mean = 0, decision_us_p99 = 0, decision_us_max = 0;
  int64_t calibration_flags = 0;  // tasks flagged at the end, summed over seeds
  // With compare_conditional, on the "conditional" row: realised minus that of
  // the same policy with overall profiles, paired by (seed, frame).
  std::optional<double> gain_mean, gain_ci_low, gain_ci_high;
};

struct ExperimentResult {
  std::vector<PolicyResult> summaries;
  std::vector<FrameSample> frames;
};

ExperimentResult RunExperiment(const ExperimentSpec& spec);
// The table rows from frames (e.g. read back from the scheduler process's
// frame logs by `verge experiment --live`): one row per (policy, profiles) in
// order of first appearance; the conditional-over-overall gain pairs frames
// by (seed, frame). `calibration_flags` per "policy/profiles", if known.
ExperimentResult SummariseFrames(std::vector<FrameSample> frames,
                                 const std::map<std::string, int64_t>& calibration_flags = {});
std::string FormatExperimentTable(const ExperimentSpec& spec, const ExperimentResult& r);
// summary.csv and frames.csv in `dir` (created), for tools/plots/experiment_plots.py.
void WriteExperimentCsv(const ExperimentResult& r, const std::string& dir);

}  // namespace verge::sched
