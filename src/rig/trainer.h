// Training on the rig (paper section 4.2): the shaping schedule (1000 trials
// of each length 1..K, then random lengths), softmax (or 10 %-random)
// exploration, 1/k step sizes, updates at the end of every cycle, reward
// -|p_px| from the final stereo match (or, with the table's `reward: truth`,
// -|true offset| of the final frame from the simulator). Training uses the same executor as
// evaluation, so it also experiences dropped cycles (s_r counts ticks).
//
// Checkpoints: the whole learner state (learning/qtable_file.h) is written
// atomically every `checkpoint_every` trials and at the end; a run started on
// an existing, compatible file resumes from its trials_done.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learning/qtable_file.h"
#include "rig/sim_rig.h"

namespace verge {

struct TrainOptions {
  int64_t trials = 9667;          // total trials of the run (the paper's 9667)
  uint64_t seed = 1;
  std::string checkpoint_path;    // "" = no checkpoints
  int checkpoint_every = 1000;
};

struct CurvePoint {
  int64_t trial = 0;
  int length = 0;
  double reward = 0.0;  // the terminal reward, -|p_px| or -|true offset| (NaN: invalid final frame)
  bool success = false;
};

// Per-trial seed: every trial's world and length derive from (seed, trial).
uint64_t TrialSeed(uint64_t seed, int64_t trial);

class Trainer {
 public:
  using Progress = std::function<void(int64_t done, int64_t total)>;
  Trainer(SimRig& rig, LearnerState& state, TrainOptions options);
  // Runs until state.trials_done == options.trials. Returns the curve of the
  // trials run in this call.
  std::vector<CurvePoint> Run(const Progress& progress = nullptr);

 private:
  SimRig& rig_;
  LearnerState& state_;
  TrainOptions options_;
};

// learning_curve.csv: trial, length, reward, success, mean_reward_100 (mean
// of the last 100 trials of the same length). Written atomically.
void WriteLearningCurveCsv(const std::string& path, const std::vector<CurvePoint>& curve);
// policy.csv: the greedy policy surface (Figure 11): p_bin, p_mid_px,
// neighbours, s_r, action_deg (|delta theta| at p_mid_px), q, visits, action
// (the chosen step in deg or gain, by the table's action set).
void WritePolicyCsv(const std::string& path, const QTable& table);

}  // namespace verge
