#include "learning/learned_policy.h"

#include <algorithm>
#include <cmath>

namespace verge {

GreedyQPolicy::GreedyQPolicy(const QTable& table, Mode mode, int nominal_budget, std::string name)
    : table_(table), mode_(mode), nominal_(nominal_budget), name_(std::move(name)) {}

double GreedyQPolicy::Adjustment(const Observation& obs) {
  int s_r = obs.s_r;
  if (mode_ == Mode::kIterated1) {
    s_r = 0;
  } else if (mode_ == Mode::kNominal) {
    const int tick = obs.budget - 1 - obs.s_r;
    s_r = std::max(0, nominal_ - 1 - tick);
  }
  const QState s = table_.MakeState(obs.p_px, obs.reliable, s_r, obs.executed);
  last_action_ = table_.GreedyAction(s);
  return AdjustmentDirection(obs.p_px) * table_.config().actions.Magnitude(last_action_, obs.p_px);
}

LearningPolicy::LearningPolicy(QTable& table, Explorer& explorer) : table_(table), explorer_(explorer) {}

void LearningPolicy::BeginTrial(int budget) {
  pending_.reset();
  episode_.clear();
  if (table_.config().update == LearningConfig::Update::kMonteCarlo) explore_tick_ = explorer_.Uniform(std::max(1, budget));
}

double LearningPolicy::Adjustment(const Observation& obs) {
  const QState s = table_.MakeState(obs.p_px, obs.reliable, obs.s_r, obs.executed);
  int a = 0;
  if (table_.config().update == LearningConfig::Update::kMonteCarlo) {
    const int tick = obs.budget - 1 - obs.s_r;  // 0 for the budget's first tick
    const bool explore = episode_.empty() && tick >= explore_tick_;  // episode_ starts at the exploring cycle
    table_.CountStateVisit(s);
    a = explore ? explorer_.Select(s) : table_.GreedyAction(s);
    if (!episode_.empty() || explore) episode_.push_back(Pending{s, a});
  } else {
    if (pending_) table_.Update(pending_->s, pending_->a, 0.0, s);  // within-trial reward is 0
    table_.CountStateVisit(s);
    a = explorer_.Select(s);
    pending_ = Pending{s, a};
  }
  return AdjustmentDirection(obs.p_px) * table_.config().actions.Magnitude(a, obs.p_px);
}

void LearningPolicy::EndTrial(const Observation& final_obs, bool final_valid) {
  std::optional<double> final_px;
  if (final_valid) final_px = truth_ ? truth_() : std::optional<double>(final_obs.p_px);
  last_reward_ = final_px ? -std::abs(*final_px) : std::nan("");
  if (pending_ && final_px) table_.Update(pending_->s, pending_->a, last_reward_, std::nullopt);
  if (final_px) {
    for (const Pending& e : episode_) table_.Update(e.s, e.a, last_reward_, std::nullopt);
  }
  pending_.reset();
  episode_.clear();
}

}  // namespace verge
