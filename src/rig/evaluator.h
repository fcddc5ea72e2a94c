// Evaluation on the rig (paper section 5): the paper's protocol (8715 trials
// of random length 1..K, greedy actions) for every policy, every policy on
// the same trials (same seeds), cycle drops always simulated.
//
// Parallel over trials: `threads` workers, one rig each (sharing one scene
// pool), take the next (policy, trial) pair from a shared counter; records are
// placed by index. A trial is a pure function of (policy, budget, trial seed)
// (rig/sim_rig.h), so the records do not depend on the number of threads,
// the order of the policies or which worker ran a trial.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learning/q_learning.h"
#include "profiles/performance_profile.h"
#include "profiles/statistics.h"  // ProfilesFromTrials, ConditionLabel
#include "profiles/trial_record.h"
#include "rig/sim_rig.h"
#include "vergence/baseline_policies.h"

namespace verge {

// The hand-calibrated tables of `verge calibrate` and the PD gains.
struct Baselines {
  std::vector<std::pair<double, double>> theta_m;  // (|p_px|, |delta_deg|)
  std::vector<std::pair<double, double>> theta_s;
  double pd_kp = 0.8, pd_kd = 0.1;
};

struct EvalOptions {
  int64_t trials = 8715;      // per policy
  uint64_t seed = 1001;       // different from training seeds
  int threads = 2;
  // 0: the protocol's budgets (EvalBudget). k in 1..K: every trial of every
  // policy has budget k (shortcut-5: the length-K policy cut after k cycles,
  // on the same worlds as the others).
  int budget = 0;
  std::vector<std::string> policies{"specialised", "iterated-1", "shortcut-5", "theta-m", "theta-s", "pd"};
};

// All policy names `verge evaluate` knows.
const std::vector<std::string>& KnownPolicies();

// Makes one policy by name. `table` is needed for the Q-table policies,
// `baselines` for theta-m, theta-s and pd. Throws InputError on an unknown name.
std::unique_ptr<VergencePolicy> MakePolicy(const std::string& name, const QTable* table, const Baselines& baselines,
                                           double focal_px);

// The budget of evaluation trial i (uniform 1..K, the same for every policy
// but shortcut-5, whose trial i is world i / K with budget i % K + 1: every
// world cut after 1..K cycles, the paper's short-cut measurement).
int EvalBudget(uint64_t seed, int64_t trial, int max_cycles);

class Evaluator {
 public:
  using Progress = std::function<void(int64_t done, int64_t total)>;
  Evaluator(const Scenario& scenario, RigConfig rig, const QTable* table, Baselines baselines, int max_cycles);
  // Runs every policy of `options`; returns all trial records.
  std::vector<TrialRecord> Run(const EvalOptions& options, const Progress& progress = nullptr);

 private:
  Scenario scenario_;
  RigConfig rig_;
  const QTable* table_;
  Baselines baselines_;
  int max_cycles_;
  std::shared_ptr<ScenePool> pool_;  // shared by the workers' rigs and by every Run
};

// Runs one trial of `policy` with `budget` on `rig` and records it (its
// world's description included; `trial` is stored as the record's index).
TrialRecord RunTrial(SimRig& rig, VergencePolicy& policy, const std::string& policy_name, int budget,
                     uint64_t trial_seed, int64_t trial = 0);

// trials.csv: one row per trial record, in the order given: policy, budget,
// executed, dropped, final_valid, success, final_p_col, final_p_px,
// true_error_deg, true_offset_px (NaN written "nan"), scene_class, then the
// trial's world: trial (index), seed, texture (index in the class' pool),
// photo, distance_m, start_error_deg.
std::string TrialsCsv(const std::vector<TrialRecord>& trials);

}  // namespace verge
