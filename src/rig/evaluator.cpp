#include "rig/evaluator.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include "common/error.h"
#include "learning/learned_policy.h"
#include "profiles/statistics.h"
#include "rig/trainer.h"

namespace verge {

const std::vector<std::string>& KnownPolicies() {
  static const std::vector<std::string> k{"specialised", "iterated-1", "shortcut-5", "theta-m", "theta-s", "pd"};
  return k;
}

std::unique_ptr<VergencePolicy> MakePolicy(const std::string& name, const QTable* table, const Baselines& b,
                                           double focal_px) {
  auto need_table = [&] {
    if (!table) throw InputError("--policies", "policy '" + name + "' needs a Q-table (--qtable)");
  };
  if (name == "specialised") {
    need_table();
    return std::make_unique<GreedyQPolicy>(*table, GreedyQPolicy::Mode::kSpecialised, 0, name);
  }
  if (name == "iterated-1") {
    need_table();
    return std::make_unique<GreedyQPolicy>(*table, GreedyQPolicy::Mode::kIterated1, 0, name);
  }
  if (name == "shortcut-5") {
    need_table();
    return std::make_unique<GreedyQPolicy>(*table, GreedyQPolicy::Mode::kNominal, table->config().max_cycles, name);
  }
  if (name == "theta-m" || name == "theta-s") {
    const auto& pts = name == "theta-m" ? b.theta_m : b.theta_s;
    if (pts.empty()) throw InputError("--policies", "policy '" + name + "' needs a calibration (--calibration)");
    return std::make_unique<ThetaTablePolicy>(name, pts);
  }
  if (name == "pd") return std::make_unique<PdPolicy>(b.pd_kp, b.pd_kd, focal_px);
  std::string list;
  for (const auto& k : KnownPolicies()) list += (list.empty() ? "" : ", ") + k;
  throw InputError("--policies", "unknown policy '" + name + "' (known: " + list + ")");
}

int EvalBudget(uint64_t seed, int64_t trial, int max_cycles) {
  std::mt19937_64 rng(TrialSeed(seed, trial) ^ 0x5EEDULL);
  return std::uniform_int_distribution<int>(1, max_cycles)(rng);
}

TrialRecord RunTrial(SimRig& rig, VergencePolicy& policy, const std::string& policy_name, int budget,
                     uint64_t trial_seed, int64_t trial) {
  const TrialSetup setup = rig.BeginTrial(trial_seed);
  const BudgetOutcome out = rig.RunBudget(budget, policy);
  TrialRecord r;
  r.policy = policy_name;
  r.budget = budget;
  r.trial = trial;
  r.seed = trial_seed;
  r.texture_index = setup.texture_index;
  r.photo = setup.photo;
  r.distance_m = setup.distance_m;
  r.start_error_deg = setup.start_error_deg;
  r.executed = out.executed;
  r.dropped = out.dropped;
  r.final_valid = out.final_valid;
  r.success = out.final_valid && out.final_match.reliable;
  r.final_p_col = out.final_match.p_col;
  r.column_px = out.final_valid ? out.final_match.column_px : 0.0;
  r.final_p_px = out.final_match.p_px;
  r.scene_class = setup.scene_class;
  if (const auto& t = rig.last_truth()) {
    r.true_error_deg = t->vergence_error_deg;
    r.true_offset_px = t->offset_px;
  } else {
    r.true_error_deg = std::nan("");
    r.true_offset_px = std::nan("");
  }
  for (const auto& c : out.cycles) {
    if (!c.valid) continue;
    if (r.start_p_bin < 0) {
      r.start_p_bin = PQuantizer::Default().Bin(std::abs(c.obs.p_px));
      r.start_neighbours = c.obs.reliable;
    }
    r.cycle_durations_s.push_back(c.duration_s);
    r.cycle_actions_deg.push_back(std::abs(c.adjustment_deg));
  }
  return r;
}

Evaluator::Evaluator(const Scenario& scenario, RigConfig rig, const QTable* table, Baselines baselines, int max_cycles)
    : scenario_(scenario),
      rig_(std::move(rig)),
      table_(table),
      baselines_(std::move(baselines)),
      max_cycles_(max_cycles),
      pool_(std::make_shared<ScenePool>(scenario_)) {}

std::vector<TrialRecord> Evaluator::Run(const EvalOptions& options, const Progress& progress) {
  if (options.budget < 0 || options.budget > max_cycles_) {
    throw InputError("--budget", "must be in 1.." + std::to_string(max_cycles_) + " (the Q-table's K), got " +
                                     std::to_string(options.budget));
  }
  // Check every policy can be made before starting threads.
  const double focal = StereoHead(scenario_.classes.front().spec.head).camera().focal_px;
  for (const auto& p : options.policies) MakePolicy(p, table_, baselines_, focal);
  const int64_t n_trials = options.trials;
  const int64_t total = n_trials * static_cast<int64_t>(options.policies.size());
  std::vector<TrialRecord> all(static_cast<size_t>(total));
  std::atomic<int64_t> done{0}, next{0};
  std::mutex progress_mutex;
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      SimRig rig(scenario_, rig_, pool_);
      std::vector<std::unique_ptr<VergencePolicy>> policies;  // this worker's own (some keep per-trial state)
      for (const auto& p : options.policies) policies.push_back(MakePolicy(p, table_, baselines_, focal));
      for (int64_t j; (j = next++) < total;) {
        const size_t p = static_cast<size_t>(j / n_trials);
        const int64_t t = j % n_trials;
        const std::string& name = options.policies[p];
        // The short-cut policy is measured the paper's way, after the first
        // 1, 2, ... cycles of length-5 trials: each of its worlds is run with
        // every budget 1..K (paired across k, so that r and sigma_c against k
        // compare the same scenes); same number of trials as the others.
        // At one budget it runs on the same worlds as the others.
        const bool paired = name == "shortcut-5" && options.budget == 0;
        const int64_t world = paired ? t / max_cycles_ : t;
        const int budget = options.budget > 0 ? options.budget
                           : paired           ? static_cast<int>(t % max_cycles_) + 1
                                              : EvalBudget(options.seed, t, max_cycles_);
        all[static_cast<size_t>(j)] = RunTrial(rig, *policies[p], name, budget, TrialSeed(options.seed, world), t);
        const int64_t d = ++done;
        if (progress) {
          std::lock_guard lock(progress_mutex);
          progress(d, total);
        }
      }
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next = total;
    }
  };
  const int n = static_cast<int>(std::clamp<int64_t>(options.threads, 1, std::max<int64_t>(1, total)));
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return all;
}

std::string TrialsCsv(const std::vector<TrialRecord>& trials) {
  auto num = [](double v) { return std::isnan(v) ? std::string("nan") : fmt::format("{:.4f}", v); };
  std::string out =
      "policy,budget,executed,dropped,final_valid,success,final_p_col,final_p_px,true_error_deg,true_offset_px,scene_class,"
      "trial,seed,texture,photo,distance_m,start_error_deg\n";
  for (const auto& t : trials) {
    out += fmt::format("{},{},{},{},{},{},{},{:.3f},{},{},{},{},{},{},{},{:.4f},{:.4f}\n", t.policy, t.budget, t.executed,
                       t.dropped, t.final_valid ? 1 : 0, t.success ? 1 : 0, t.final_p_col, t.final_p_px,
                       num(t.true_error_deg), num(t.true_offset_px), t.scene_class, t.trial, t.seed, t.texture_index,
                       t.photo, t.distance_m, t.start_error_deg);
  }
  return out;
}


}  // namespace verge
