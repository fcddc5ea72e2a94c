// Training and evaluation on the simulated rig as one call each, shared by
// `verge train` / `verge evaluate` and the vergence component's --train mode
// (components/vergence_component/train.cpp), so that both learn and measure
// in the same way.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learning/qtable_file.h"
#include "profiles/performance_profile.h"
#include "profiles/trial_record.h"
#include "rig/evaluator.h"
#include "rig/scenario.h"
#include "rig/trainer.h"

namespace verge {

struct TrainingRun {
  Scenario scenario;  // its matcher is the one the table is learned with
  uint64_t seed = 1;
  int64_t trials = 9667;
  // The learning configuration for the rig (its camera's focal length sets
  // the gain actions' map); validated here.
  std::function<LearningConfig(const SimRig& rig)> learning;
  std::string checkpoint_path;  // the learner state, written atomically ("" = none)
  int checkpoint_every = 1000;
  // A compatible checkpoint is resumed; `fresh` starts from an empty table
  // instead. Either way an unreadable checkpoint is refused, never replaced.
  bool fresh = false;
  // Called before training when a checkpoint is resumed (e.g. to say so).
  std::function<void(const LearnerState& resumed)> on_resume;
};

struct TrainingResult {
  LearnerState state;
  std::vector<CurvePoint> curve;  // the trials run by this call
};

// Trains on a SimRig of run.scenario with DefaultRigAxis().
TrainingResult TrainOnRig(const TrainingRun& run, const Trainer::Progress& progress = nullptr);

struct EvaluationResult {
  std::vector<TrialRecord> trials;
  std::vector<PerformanceProfile> profiles;  // ProfilesFromTrials, computed now
};

// Evaluates `options.policies` of `table` (and the baselines) on `scenario`
// with DefaultRigAxis(); the profiles are named for `task`.
EvaluationResult EvaluateOnRig(const Scenario& scenario, const QTable& table, const Baselines& baselines,
                               const EvalOptions& options, const std::string& task,
                               const Evaluator::Progress& progress = nullptr);

// RigConfig of the training and evaluation runs: DefaultRigAxis(), `seed`.
RigConfig DefaultRig(uint64_t seed);

}  // namespace verge
