// Evaluation on the rig (paper section 5): the paper's protocol (8715 trials
// of random length 1..K, greedy actions) for every policy, every policy on
// the same trials (same seeds), cycle drops always simulated. Policies run in
// parallel threads, each with its own rig.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learning/q_learning.h"
#include "profiles/performance_profile.h"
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
};

// Runs one trial of `policy` with `budget` on `rig` and records it.
TrialRecord RunTrial(SimRig& rig, VergencePolicy& policy, const std::string& policy_name, int budget,
                     uint64_t trial_seed);

// trials.csv: one row per trial record, in the order given (the columns are
// those of TrialRecord; NaN ground truth is written "nan").
std::string TrialsCsv(const std::vector<TrialRecord>& trials);

// The condition of a conditional profile: "pbin=<|p| bin>,nb=<0|1>".
std::string ConditionLabel(int p_bin, bool neighbours);

// Profiles of every policy (serving = the specialised one) from the records,
// and the specialised policy's conditional profiles per starting state.
std::vector<PerformanceProfile> ProfilesFromTrials(const std::vector<TrialRecord>& trials, const std::string& task,
                                                   int max_cycles, double computed_at_unix_s);

}  // namespace verge
