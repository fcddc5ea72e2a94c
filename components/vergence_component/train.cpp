#include "vergence_component/train.h"

#include <filesystem>

#include "common/clock.h"
#include "common/log.h"
#include "profiles/profile_file.h"
#include "rig/sim_rig.h"
#include "rig/training.h"
#include "sim/scene.h"

namespace verge::component {
namespace {

std::shared_ptr<spdlog::logger> Log() {
  static auto log = log::Get("vergence");
  return log;
}

}  // namespace

Learned TrainAndEvaluate(const TrainConfig& t, const std::string& task, MatcherKind matcher) {
  Log()->warn("training trials={} then evaluating trials={} out={} matcher={}", t.trials, t.eval_trials, t.out,
              ToString(matcher));
  TrainingRun run;
  run.scenario = t.scenario.empty() ? ProceduralScenario(true) : LoadScenario(t.scenario, DefaultTextureDir());
  run.scenario.matcher = matcher;  // the component serves with its own matcher, so it learns with it
  run.seed = t.seed;
  run.trials = t.trials;
  run.learning = [&](const SimRig& rig) {
    return LearningConfigForActions(t.actions, rig.head().camera().focal_px, "train.actions");
  };
  // Atomic checkpoints; every --train starts afresh (an unreadable file there is refused, never replaced).
  run.checkpoint_path = t.out + "/qtable.yaml";
  run.fresh = true;
  std::filesystem::create_directories(t.out);
  TrainingResult trained = TrainOnRig(run);
  EvalOptions eo;
  eo.trials = t.eval_trials;
  eo.threads = 2;
  eo.policies = {"specialised", "iterated-1", "shortcut-5"};
  Learned out;
  out.profiles = EvaluateOnRig(run.scenario, trained.state.table, Baselines{}, eo, task).profiles;
  SaveProfiles(t.out + "/profiles.yaml", out.profiles);
  out.learner = std::make_unique<LearnerState>(std::move(trained.state));
  Log()->warn("trained: {}/qtable.yaml, {}/profiles.yaml", t.out, t.out);
  return out;
}

}  // namespace verge::component
