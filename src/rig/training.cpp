#include "rig/training.h"

#include <filesystem>

#include "common/clock.h"
#include "profiles/statistics.h"

namespace verge {

RigConfig DefaultRig(uint64_t seed) {
  RigConfig rc;
  rc.vergence_axis = DefaultRigAxis();
  rc.seed = seed;
  return rc;
}

TrainingResult TrainOnRig(const TrainingRun& run, const Trainer::Progress& progress) {
  SimRig rig(run.scenario, DefaultRig(run.seed));
  LearningConfig cfg = run.learning(rig);
  cfg.training_trials = static_cast<int>(run.trials);
  cfg.Validate("training");
  TrainingResult result{LearnerState{QTable(cfg)}, {}};
  const std::string& path = run.checkpoint_path;
  if (!path.empty() && std::filesystem::exists(path)) {
    LearnerState loaded = LoadLearnerState(path);  // refuses corrupt files; they are never overwritten
    if (!run.fresh) {
      RequireCompatible(loaded.table.config(), cfg, path);
      RequireMatcher(loaded, run.scenario.matcher, path);
      result.state = std::move(loaded);
      if (run.on_resume) run.on_resume(result.state);
    }
  }
  result.state.scenario = run.scenario.name;
  result.state.matcher = run.scenario.matcher;
  TrainOptions opt;
  opt.trials = run.trials;
  opt.seed = run.seed;
  opt.checkpoint_path = path;
  opt.checkpoint_every = run.checkpoint_every;
  result.curve = Trainer(rig, result.state, opt).Run(progress);
  return result;
}

EvaluationResult EvaluateOnRig(const Scenario& scenario, const QTable& table, const Baselines& baselines,
                               const EvalOptions& options, const std::string& task,
                               const Evaluator::Progress& progress) {
  const int K = table.config().max_cycles;
  Evaluator ev(scenario, DefaultRig(options.seed), &table, baselines, K);
  EvaluationResult out;
  out.trials = ev.Run(options, progress);
  out.profiles = ProfilesFromTrials(out.trials, task, K, UnixTimeNow());
  return out;
}

}  // namespace verge
