// Policies backed by a Q-table (paper sections 4 and 5.2).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "learning/q_learning.h"
#include "vergence/policy.h"

namespace verge {

// Greedy evaluation of a Q-table: Theta_f(p, p', s_r) = argmax_a Q(s, a).
class GreedyQPolicy : public VergencePolicy {
 public:
  enum class Mode {
    kSpecialised,  // s_r as the executor counts it: the length-k policy for a budget of k
    kIterated1,    // the length-1 policy at every cycle (s_r = 0): "iterated length-1"
    kNominal,      // acts as if the budget were `nominal_budget` ("short-cut length-5")
  };
  GreedyQPolicy(const QTable& table, Mode mode, int nominal_budget, std::string name);
  std::string name() const override { return name_; }
  double Adjustment(const Observation& obs) override;
  // The action index chosen last (for telemetry), -1 before the first.
  int last_action() const { return last_action_; }

 private:
  const QTable& table_;
  Mode mode_;
  int nominal_;
  std::string name_;
  int last_action_ = -1;
};

// Exploring, learning policy: training and online learning. It counts the
// visit of every state it sees. With the paper's update rule (q_learning), at
// the start of every cycle it completes the previous cycle's update with the
// observed state s' (target max_a' Q(s', a')) and selects an action by the
// configured exploration rule; at the end of a trial it applies the terminal
// update with reward -|p_px| of the final match (or -|true offset| with
// RewardTruth). With monte_carlo, one tick of the budget, drawn at the start
// of the trial, explores (the first cycle executed at or after it, when a
// dropped cycle skips it); the others are greedy, and at the end of the trial
// the exploring cycle's (s, a) and the greedy ones after it are updated
// towards the terminal reward.
class LearningPolicy : public VergencePolicy {
 public:
  // The true final offset (px, p_px's convention), nullopt when unknown.
  using TruthSource = std::function<std::optional<double>()>;
  LearningPolicy(QTable& table, Explorer& explorer);
  // Reward -|true offset| instead of -|p_px| (the table's `reward: truth`,
  // in simulation only): `truth` is asked once, at the end of each trial.
  void RewardTruth(TruthSource truth) { truth_ = std::move(truth); }
  std::string name() const override { return "learning"; }
  void BeginTrial(int budget) override;
  double Adjustment(const Observation& obs) override;
  void EndTrial(const Observation& final_obs, bool final_valid) override;
  // The reward of the last trial (NaN if its final frame was invalid).
  double last_reward() const { return last_reward_; }

 private:
  struct Pending {
    QState s;
    int a;
  };
  QTable& table_;
  Explorer& explorer_;
  std::optional<Pending> pending_;
  // monte_carlo: the tick that explores, and the (s, a) from the exploring
  // cycle on (empty until it has explored).
  int explore_tick_ = 0;
  std::vector<Pending> episode_;
  TruthSource truth_;
  double last_reward_ = 0.0;
};

}  // namespace verge
