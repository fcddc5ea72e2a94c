// `verge train`: learns the vergence strategies Theta(p, p', s_r) on the
// simulated rig with the paper's protocol (9667 trials, shaping) and writes the
// Q-table, the learning curve and the policy surface.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>

#include "cli.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "learning/qtable_file.h"
#include "progress.h"
#include "rig/calibrator.h"
#include "rig/scenario.h"
#include "rig/sim_rig.h"
#include "rig/trainer.h"
#include "rig/training.h"
#include "sim/scene.h"

namespace verge::cli {

std::string DefaultScenarioPath() { return DataPath("scenarios/default.yaml"); }

namespace {

struct TrainArgs {
  std::string scenario;
  std::string matcher;  // --matcher ("" = the scenario's)
  std::string out = "out/train";
  int64_t trials = 9667;
  uint64_t seed = 1;
  std::string actions = "paper";
  std::string action_map = "geometric";
  std::vector<double> gains;  // --gains ("" = ActionSet::Gains' six)
  std::string calibration;  // --calibration ("" = out/calibrate/calibration.yaml)
  std::string exploration = "softmax";
  std::string reward = "measured";
  std::string update = "q_learning";
  double min_alpha = 0.0;
  bool with_executed = false;
  int max_cycles = 5;
  int checkpoint_every = 1000;
  bool fresh = false;
};

void RunTrain(const TrainArgs& a) {
  if (a.trials < 1 || a.trials > 10'000'000) throw InputError("--trials", "must be in 1..10000000");
  if (a.exploration != "softmax" && a.exploration != "epsilon") throw InputError("--exploration", "must be softmax or epsilon");
  if (!a.gains.empty()) {  // checked before the rig boots, by the learning configuration's own rules
    if (a.actions != "gain") throw InputError("--gains", "is used only with --actions gain");
    if (std::adjacent_find(a.gains.begin(), a.gains.end(), std::greater_equal<>()) != a.gains.end()) {
      throw InputError("--gains", "must be strictly increasing");
    }
    LearningConfig check = LearningConfigForActions("gain", 1.0, "--gains");
    check.actions.values = a.gains;
    check.Validate("--gains");
  }
  const std::string scenario_path = a.scenario.empty() ? DefaultScenarioPath() : a.scenario;
  Scenario scenario = LoadScenario(scenario_path, DefaultTextureDir());
  scenario.matcher = cli::MatcherFlag(a.matcher, scenario.matcher);

  // Gain actions map through Theta_m when asked (the calibration is read once, here).
  std::vector<std::pair<double, double>> theta_m;
  if (a.action_map == "theta_m") {
    theta_m = LoadCalibrationFor(a.calibration, "out/calibrate/calibration.yaml", scenario.matcher, "--calibration")
                  .baselines.theta_m;
  } else if (a.action_map == "geometric" && !a.calibration.empty()) {
    throw InputError("--calibration", "is used only with --action-map theta_m");
  }
  TrainingRun run;
  run.scenario = scenario;
  run.seed = a.seed;
  run.trials = a.trials;
  run.learning = [&](const SimRig& rig) {
    LearningConfig cfg = LearningConfigForActions(a.actions, rig.head().camera().focal_px, "--actions");
    if (a.action_map != "geometric") cfg.actions = WithActionMap(cfg.actions, a.action_map, theta_m, "--action-map");
    if (!a.gains.empty()) cfg.actions.values = a.gains;
    cfg.max_cycles = a.max_cycles;
    cfg.exploration = a.exploration == "softmax" ? LearningConfig::Exploration::kSoftmax
                                                  : LearningConfig::Exploration::kEpsilonGreedy;
    cfg.min_alpha = a.min_alpha;
    cfg.reward = ParseReward(a.reward, "--reward");
    cfg.update = ParseUpdate(a.update, "--update");
    cfg.state_has_executed = a.with_executed;
    cfg.training_trials = static_cast<int>(a.trials);
    cfg.Validate("command line");
    return cfg;
  };
  std::filesystem::create_directories(a.out);
  const std::string qpath = a.out + "/qtable.yaml";
  run.checkpoint_path = qpath;
  run.checkpoint_every = a.checkpoint_every;
  run.fresh = a.fresh;
  run.on_resume = [&](const LearnerState& resumed) {
    std::cerr << "[train] resuming " << qpath << " at trial " << resumed.trials_done << "\n";
  };
  Progress progress("train", "trials");
  TrainingResult trained = TrainOnRig(run, [&](int64_t done, int64_t total) { progress.Update(done, total); });
  const LearnerState& state = trained.state;
  const auto& curve = trained.curve;
  WriteLearningCurveCsv(a.out + "/learning_curve.csv", curve);
  WritePolicyCsv(a.out + "/policy.csv", state.table);
  std::cout << "trained " << curve.size() << " trials in " << progress.elapsed_s() << " s (scenario " << scenario.name
            << ", " << scenario.hard_share() * 100 << " % hard, " << state.table.config().actions.Describe() << "); Q-table: " << qpath
            << "\n";
}

Registrar reg("train", [](CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand("train", "Learn vergence strategies on the simulated head (paper section 4)");
  cmd->add_option("--scenario", a->scenario, "scenario YAML (default deploy/scenarios/default.yaml)");
  cli::AddMatcherOption(cmd, &a->matcher);
  cmd->add_option("--out", a->out, "output folder: qtable.yaml, learning_curve.csv, policy.csv")->capture_default_str();
  cmd->add_option("--trials", a->trials, "training trials (the paper: 9667)")->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of the trials")->capture_default_str();
  cmd->add_option("--actions", a->actions,
                  "action set: paper (steps 0.1..5 deg, section 4.1) or gain (gains 0..1.25 on 2 atan(|p|/f))")
      ->capture_default_str();
  cmd->add_option("--action-map", a->action_map,
                  "inverse map of the gain actions: geometric (2 atan(|p|/f)) or theta_m (the calibrated table Theta_m)")
      ->capture_default_str();
  cmd->add_option("--gains", a->gains, "with --actions gain: the gains, comma-separated and increasing (default 0,0.25,0.5,0.75,1,1.25)")
      ->delimiter(',');
  cmd->add_option("--calibration", a->calibration,
                  "calibration.yaml of verge calibrate holding Theta_m, for --action-map theta_m (default "
                  "out/calibrate/calibration.yaml)");
  cmd->add_option("--exploration", a->exploration, "softmax (tau = 1000 * 0.99^k_s) or epsilon (10 % random)")->capture_default_str();
  cmd->add_option("--reward", a->reward,
                  "terminal reward: measured (-|p_px| of the final match, the paper's) or truth (-|true offset| of "
                  "the final frame: the simulator's ground truth)")
      ->capture_default_str();
  cmd->add_option("--update", a->update,
                  "update rule: q_learning (the paper's one-step backup at every cycle) or monte_carlo (one "
                  "exploring cycle per trial, greedy elsewhere, updated towards the trial's own final reward)")
      ->capture_default_str();
  cmd->add_option("--min-alpha", a->min_alpha, "fixed minimum step size (0: alpha = 1/k)")->capture_default_str();
  cmd->add_flag("--with-executed", a->with_executed, "state also holds the cycles already executed (paper 5.2)");
  cmd->add_option("--max-cycles", a->max_cycles, "K: longest budget with its own policy")->capture_default_str();
  cmd->add_option("--checkpoint-every", a->checkpoint_every, "trials between checkpoints")->capture_default_str();
  cmd->add_flag("--fresh", a->fresh, "start from an empty table even if OUT/qtable.yaml exists");
  cmd->callback([a] { RunTrain(*a); });
});

}  // namespace
}  // namespace verge::cli
