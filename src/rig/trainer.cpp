#include "rig/trainer.h"

#include <fmt/format.h>

#include <cmath>
#include <deque>
#include <map>

#include "common/atomic_file.h"
#include "learning/learned_policy.h"

namespace verge {

uint64_t TrialSeed(uint64_t seed, int64_t trial) {
  // splitmix64 of (seed, trial)
  uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(trial) + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Trainer::Trainer(SimRig& rig, LearnerState& state, TrainOptions options)
    : rig_(rig), state_(state), options_(std::move(options)) {}

std::vector<CurvePoint> Trainer::Run(const Progress& progress) {
  QTable& table = state_.table;
  const LearningConfig& cfg = table.config();
  Explorer explorer(table, options_.seed);
  if (!state_.explorer_rng.empty()) explorer.LoadRng(state_.explorer_rng);
  state_.seed = options_.seed;
  LearningPolicy policy(table, explorer);
  if (cfg.reward == LearningConfig::Reward::kTruth) {
    policy.RewardTruth([this]() -> std::optional<double> {
      const auto t = rig_.last_truth();
      return t ? std::optional<double>(t->offset_px) : std::nullopt;
    });
  }
  ShapingSchedule schedule(cfg.max_cycles, cfg.shaping_trials_per_length);
  std::vector<CurvePoint> curve;
  auto checkpoint = [&] {
    if (options_.checkpoint_path.empty()) return;
    state_.explorer_rng = explorer.SaveRng();
    SaveLearnerState(options_.checkpoint_path, state_);
  };
  while (state_.trials_done < options_.trials) {
    const int64_t trial = state_.trials_done;
    const uint64_t ts = TrialSeed(options_.seed, trial);
    std::mt19937_64 len_rng(ts ^ 0xA5A5A5A5ULL);
    const int length = schedule.LengthOf(trial, len_rng);
    rig_.BeginTrial(ts);
    const BudgetOutcome out = rig_.RunBudget(length, policy);
    curve.push_back({trial, length, policy.last_reward(), out.final_valid && out.final_match.reliable});
    state_.trials_done = trial + 1;
    if (options_.checkpoint_every > 0 && state_.trials_done % options_.checkpoint_every == 0) checkpoint();
    if (progress) progress(state_.trials_done, options_.trials);
  }
  checkpoint();
  return curve;
}

void WriteLearningCurveCsv(const std::string& path, const std::vector<CurvePoint>& curve) {
  std::string out = "trial,length,reward,success,mean_reward_100\n";
  std::map<int, std::deque<double>> window;
  std::map<int, double> sum;
  for (const auto& c : curve) {
    if (!std::isnan(c.reward)) {
      auto& w = window[c.length];
      w.push_back(c.reward);
      sum[c.length] += c.reward;
      if (w.size() > 100) {
        sum[c.length] -= w.front();
        w.pop_front();
      }
    }
    const auto& w = window[c.length];
    const double mean = w.empty() ? 0.0 : sum[c.length] / w.size();
    out += fmt::format("{},{},{:.4f},{},{:.4f}\n", c.trial, c.length, std::isnan(c.reward) ? 0.0 : c.reward,
                       c.success ? 1 : 0, mean);
  }
  WriteFileAtomic(path, out);
}

void WritePolicyCsv(const std::string& path, const QTable& table) {
  const auto& cfg = table.config();
  const auto& e = cfg.quantizer.edges_px;
  std::string out = "p_bin,p_mid_px,neighbours,s_r,action_deg,q,visits,action\n";
  for (int b = 0; b < cfg.quantizer.bins(); ++b) {
    const double mid = (b + 1 < static_cast<int>(e.size())) ? 0.5 * (e[b] + e[b + 1]) : e[b] * 1.2;
    for (int nb = 0; nb < 2; ++nb) {
      for (int s_r = 0; s_r < cfg.max_cycles; ++s_r) {
        QState s{b, nb == 1, s_r, 0};
        const int a = table.GreedyAction(s);
        uint32_t visits = 0;
        for (int i = 0; i < table.num_actions(); ++i) visits += table.visits(s, i);
        out += fmt::format("{},{:.3f},{},{},{:.4g},{:.4f},{},{:g}\n", b, mid, nb, s_r, cfg.actions.Magnitude(a, mid),
                           table.q(s, a), visits, cfg.actions.values[static_cast<size_t>(a)]);
      }
    }
  }
  WriteFileAtomic(path, out);
}

}  // namespace verge
