#include "vergence_component/train.h"

#include <filesystem>

#include "common/clock.h"
#include "common/log.h"
#include "profiles/profile_file.h"
#include "profiles/statistics.h"
#include "rig/evaluator.h"
#include "rig/scenario.h"
#include "rig/sim_rig.h"
#include "rig/trainer.h"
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
  Scenario scenario = t.scenario.empty() ? ProceduralScenario(true) : LoadScenario(t.scenario, DefaultTextureDir());
  scenario.matcher = matcher;  // the component serves with its own matcher, so it learns with it
  RigConfig rc;
  rc.vergence_axis = DefaultRigAxis();
  rc.seed = t.seed;
  std::filesystem::create_directories(t.out);
  std::unique_ptr<LearnerState> state;
  {
    SimRig rig(scenario, rc);
    LearningConfig lc = LearningConfigForActions(t.actions, rig.head().camera().focal_px, "train.actions");
    lc.training_trials = static_cast<int>(t.trials);
    lc.Validate("train");
    state = std::make_unique<LearnerState>(LearnerState{QTable(lc)});
    state->scenario = scenario.name;
    state->matcher = matcher;
    TrainOptions opt;
    opt.trials = t.trials;
    opt.seed = t.seed;
    opt.checkpoint_path = t.out + "/qtable.yaml";  // atomic checkpoints, resumed if present
    Trainer(rig, *state, opt).Run();
  }
  const int K = state->table.config().max_cycles;
  Evaluator ev(scenario, rc, &state->table, Baselines{}, K);
  EvalOptions eo;
  eo.trials = t.eval_trials;
  eo.threads = 2;
  eo.policies = {"specialised", "iterated-1", "shortcut-5"};
  Learned out;
  out.profiles = ProfilesFromTrials(ev.Run(eo), task, K, UnixTimeNow());
  SaveProfiles(t.out + "/profiles.yaml", out.profiles);
  out.learner = std::move(state);
  Log()->warn("trained: {}/qtable.yaml, {}/profiles.yaml", t.out, t.out);
  return out;
}

}  // namespace verge::component
