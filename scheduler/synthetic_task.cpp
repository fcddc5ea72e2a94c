#include "scheduler/synthetic_task.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.h"
#include "common/yaml_util.h"
#include "profiles/profile_file.h"

namespace verge::sched {

std::vector<PerformanceProfile> LoadProfilesYaml(const std::string& path) { return LoadProfiles(path); }

PerformanceProfile SelectProfile(const std::vector<PerformanceProfile>& profiles, const std::string& task,
                                 const std::string& policy, const std::string& where) {
  const PerformanceProfile* found = nullptr;
  int overall = 0;
  for (const auto& p : profiles) {
    if (p.task != task || !p.condition.empty()) continue;
    ++overall;
    if (!policy.empty() ? p.policy == policy : p.serving) found = &p;
  }
  if (!found && policy.empty() && overall == 1)
    for (const auto& p : profiles)
      if (p.task == task && p.condition.empty()) found = &p;
  if (!found)
    throw InputError(where, fmt::format("no overall profile of task '{}'{} ({} overall profiles of it)", task,
                                        policy.empty() ? " flagged serving" : " with policy '" + policy + "'", overall));
  PerformanceProfile out = *found;
  out.serving = true;
  return out;
}

namespace {

// A discretised normal histogram of final columns given success.
void FillAccuracy(BudgetStats& b, double sigma, int trials) {
  b.sigma_c = sigma;
  b.sigma_c_ci_low = b.sigma_c_ci_high = sigma;
  const int successes = static_cast<int>(std::lround(b.success_rate * trials));
  const int half = std::clamp(static_cast<int>(std::ceil(3 * sigma)), 1, 100);
  b.accuracy_hist_min_bin = -half;
  b.accuracy_hist.assign(static_cast<size_t>(2 * half + 1), 0);
  double total = 0;
  std::vector<double> w(b.accuracy_hist.size());
  for (int c = -half; c <= half; ++c) total += w[static_cast<size_t>(c + half)] = std::exp(-0.5 * c * c / std::max(sigma * sigma, 1e-6));
  for (size_t i = 0; i < w.size(); ++i) b.accuracy_hist[i] = static_cast<uint32_t>(std::lround(successes * w[i] / total));
}

std::vector<double> NumberOrList(const YAML::Node& n, const std::string& key, const std::string& where, int max_k,
                                 double fallback, bool per_sqrt_k) {
  std::vector<double> out(static_cast<size_t>(max_k));
  const YAML::Node v = n[key];
  if (v && v.IsSequence()) {
    if (static_cast<int>(v.size()) != max_k)
      throw InputError(where, fmt::format("'{}' has {} entries, max_k is {}", key, v.size(), max_k));
    for (int i = 0; i < max_k; ++i) {
      try {
        out[static_cast<size_t>(i)] = v[static_cast<size_t>(i)].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(where, fmt::format("'{}[{}]' is not a number", key, i));
      }
    }
    return out;
  }
  const double s = YamlGet<double>(n, key, where, fallback);
  for (int k = 1; k <= max_k; ++k) out[static_cast<size_t>(k - 1)] = per_sqrt_k ? s / std::sqrt(double(k)) : s;
  return out;
}

}  // namespace

PerformanceProfile ProfileFromYaml(const YAML::Node& n, const std::string& where, const std::string& task,
                                   const std::string& base_dir) {
  if (!n || !n.IsMap()) throw InputError(where, "expected a map with 'shape'");
  const std::string shape = YamlGet<std::string>(n, "shape", where);
  if (shape == "file") {
    RejectUnknownKeys(n, {"shape", "file", "task", "policy"}, where);
    std::string path = YamlGet<std::string>(n, "file", where);
    if (!path.empty() && path[0] != '/' && !base_dir.empty()) path = base_dir + "/" + path;
    PerformanceProfile p = SelectProfile(LoadProfilesYaml(path), YamlGet<std::string>(n, "task", where, task),
                                         YamlGet<std::string>(n, "policy", where, std::string()), where + ": " + path);
    p.task = task;
    return p;
  }
  RejectUnknownKeys(n, {"shape", "max_k", "r_max", "rate", "power", "step_k", "r_low", "r_high", "success", "sigma_c",
                        "trials", "policy"},
                    where);
  int max_k = YamlGet<int>(n, "max_k", where, 10);
  if (shape == "table") {
    const YAML::Node s = n["success"];
    if (!s || !s.IsSequence() || s.size() == 0) throw InputError(where, "shape 'table' needs a list 'success'");
    max_k = static_cast<int>(s.size());
  }
  RequireInRange(max_k, 1, 1000, where + ": max_k");
  const int trials = YamlGet<int>(n, "trials", where, 1000);
  RequireInRange(trials, 1, 1e9, where + ": trials");
  std::vector<double> r(static_cast<size_t>(max_k));
  const double r_max = RequireInRange(YamlGet<double>(n, "r_max", where, 0.9), 0, 1, where + ": r_max");
  if (shape == "concave") {
    const double rate = RequireInRange(YamlGet<double>(n, "rate", where, 0.4), 1e-6, 100, where + ": rate");
    for (int k = 1; k <= max_k; ++k) r[size_t(k - 1)] = r_max * (1 - std::exp(-rate * k));
  } else if (shape == "convex") {
    const double power = RequireInRange(YamlGet<double>(n, "power", where, 2.0), 1, 100, where + ": power");
    for (int k = 1; k <= max_k; ++k) r[size_t(k - 1)] = r_max * std::pow(double(k) / max_k, power);
  } else if (shape == "step") {
    const int step_k = YamlGet<int>(n, "step_k", where, std::max(1, max_k / 2));
    RequireInRange(step_k, 1, max_k, where + ": step_k");
    const double lo = RequireInRange(YamlGet<double>(n, "r_low", where, 0.05), 0, 1, where + ": r_low");
    const double hi = RequireInRange(YamlGet<double>(n, "r_high", where, r_max), 0, 1, where + ": r_high");
    for (int k = 1; k <= max_k; ++k) r[size_t(k - 1)] = k < step_k ? lo : hi;
  } else if (shape == "table") {
    r = NumberOrList(n, "success", where, max_k, 0, false);
    for (int k = 1; k <= max_k; ++k) RequireInRange(r[size_t(k - 1)], 0, 1, fmt::format("{}: success[{}]", where, k - 1));
  } else {
    throw InputError(where, "unknown shape '" + shape + "' (concave, convex, step, table, file)");
  }
  const std::vector<double> sigma = NumberOrList(n, "sigma_c", where, max_k, 3.0, !n["sigma_c"] || !n["sigma_c"].IsSequence());
  PerformanceProfile p;
  p.task = task;
  p.policy = YamlGet<std::string>(n, "policy", where, std::string("synthetic-") + shape);
  p.serving = true;
  for (int k = 1; k <= max_k; ++k) {
    BudgetStats b;
    b.k = k;
    b.success_rate = b.success_ci_low = b.success_ci_high = r[size_t(k - 1)];
    b.trials = static_cast<uint32_t>(trials);
    RequireInRange(sigma[size_t(k - 1)], 0, 1000, fmt::format("{}: sigma_c (k = {})", where, k));
    FillAccuracy(b, sigma[size_t(k - 1)], trials);
    p.budgets.push_back(std::move(b));
  }
  return p;
}

PerformanceProfile MixProfiles(const std::string& task, const std::vector<SyntheticTask::State>& states) {
  PerformanceProfile out = states.front().profile;
  out.task = task;
  out.condition.clear();
  out.serving = true;
  int max_k = 0;
  for (const auto& s : states) max_k = std::max(max_k, s.profile.max_k());
  out.budgets.assign(static_cast<size_t>(max_k), BudgetStats{});
  for (int k = 1; k <= max_k; ++k) {
    BudgetStats& b = out.budgets[size_t(k - 1)];
    b.k = k;
    int lo = 0, hi = 0;
    bool any = false;
    for (const auto& s : states) {
      const BudgetStats& sb = s.profile.budgets[size_t(std::min(k, s.profile.max_k()) - 1)];
      b.success_rate += s.probability * sb.success_rate;
      b.sigma_c += s.probability * sb.sigma_c * sb.sigma_c;
      b.trials += sb.trials;
      if (sb.accuracy_hist.empty()) continue;
      if (any && sb.accuracy_bin_cols != b.accuracy_bin_cols) {
        throw InputError(s.profile.policy, fmt::format("the states' accuracy histograms have bins of {} and {} columns",
                                                       b.accuracy_bin_cols, sb.accuracy_bin_cols));
      }
      b.accuracy_bin_cols = sb.accuracy_bin_cols;
      lo = any ? std::min(lo, sb.accuracy_hist_min_bin) : sb.accuracy_hist_min_bin;
      hi = std::max(any ? hi : sb.accuracy_hist_min_bin, sb.accuracy_hist_min_bin + int(sb.accuracy_hist.size()) - 1);
      any = true;
    }
    b.success_rate = std::clamp(b.success_rate, 0.0, 1.0);
    b.success_ci_low = b.success_ci_high = b.success_rate;
    b.sigma_c = std::sqrt(b.sigma_c);
    b.sigma_c_ci_low = b.sigma_c_ci_high = b.sigma_c;
    if (!any) continue;
    std::vector<double> mass(size_t(hi - lo + 1), 0.0);
    for (const auto& s : states) {
      const BudgetStats& sb = s.profile.budgets[size_t(std::min(k, s.profile.max_k()) - 1)];
      const double total = std::accumulate(sb.accuracy_hist.begin(), sb.accuracy_hist.end(), 0.0);
      if (total <= 0) continue;
      for (size_t i = 0; i < sb.accuracy_hist.size(); ++i)
        mass[size_t(sb.accuracy_hist_min_bin - lo) + i] += s.probability * sb.success_rate * sb.accuracy_hist[i] / total;
    }
    b.accuracy_hist_min_bin = lo;
    for (double m : mass) b.accuracy_hist.push_back(static_cast<uint32_t>(std::lround(m * 10000)));
  }
  return out;
}

SyntheticTask::SyntheticTask(std::string name, std::vector<State> states, double persistence, double drop)
    : name_(std::move(name)), states_(std::move(states)), persistence_(persistence), drop_probability_(drop) {
  double total = 0;
  for (const auto& s : states_) total += s.probability;
  for (auto& s : states_) {
    s.probability /= total;
    s.profile.task = name_;
    s.profile.serving = false;
    if (states_.size() > 1 && s.profile.condition.empty()) s.profile.condition = s.condition;
  }
  overall_ = states_.size() == 1 ? states_.front().profile : MixProfiles(name_, states_);
  overall_.condition.clear();
  overall_.serving = true;
}

SyntheticTask SyntheticTask::FromYaml(const YAML::Node& n, const std::string& where, const std::string& name,
                                      const std::string& base_dir) {
  const double persistence =
      RequireInRange(YamlGet<double>(n, "state_persistence", where, 0.0), 0, 1, where + ": state_persistence");
  const double drop = RequireInRange(YamlGet<double>(n, "drop_probability", where, 0.0), 0, 1, where + ": drop_probability");
  std::vector<State> states;
  if (n["states"]) {
    const YAML::Node list = n["states"];
    if (!list.IsSequence() || list.size() == 0) throw InputError(where, "'states' must be a non-empty list");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string w = fmt::format("{}: states[{}]", where, i);
      RejectUnknownKeys(list[i], {"condition", "probability", "profile"}, w);
      State s;
      s.condition = YamlGet<std::string>(list[i], "condition", w);
      s.probability = RequireInRange(YamlGet<double>(list[i], "probability", w), 1e-9, 1, w + ": probability");
      s.profile = ProfileFromYaml(list[i]["profile"], w + ": profile", name, base_dir);
      states.push_back(std::move(s));
    }
    // Conditional profiles belong to the same policy as the overall one.
    for (auto& s : states) s.profile.policy = states.front().profile.policy;
  } else {
    if (!n["profile"]) throw InputError(where, "needs 'profile' or 'states'");
    states.push_back(State{"", 1.0, ProfileFromYaml(n["profile"], where + ": profile", name, base_dir)});
  }
  return SyntheticTask(name, std::move(states), persistence, drop);
}

void SyntheticTask::DrawState(std::mt19937_64& rng) {
  if (states_.size() < 2) return;
  std::uniform_real_distribution<double> u(0, 1);
  if (u(rng) < persistence_) return;
  double x = u(rng);
  for (size_t i = 0; i < states_.size(); ++i) {
    x -= states_[i].probability;
    if (x < 0 || i + 1 == states_.size()) {
      state_ = i;
      return;
    }
  }
}

SyntheticOutcome SyntheticTask::Execute(int cycles, std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> u(0, 1);
  SyntheticOutcome o;
  for (int i = 0; i < cycles; ++i)
    if (!(u(rng) < drop_probability_)) ++o.cycles_executed;
  const PerformanceProfile& p = conditional_profile();
  o.success = u(rng) < p.success_rate(o.cycles_executed);
  if (o.success && o.cycles_executed > 0) {
    const BudgetStats& b = p.budgets[size_t(std::min(o.cycles_executed, p.max_k()) - 1)];
    const double total = std::accumulate(b.accuracy_hist.begin(), b.accuracy_hist.end(), 0.0);
    if (total > 0) {
      std::discrete_distribution<int> d(b.accuracy_hist.begin(), b.accuracy_hist.end());
      o.final_p_cols = (b.accuracy_hist_min_bin + d(rng)) * b.accuracy_bin_cols;
    } else {
      o.final_p_cols = std::round(std::normal_distribution<double>(0, std::max(b.sigma_c, 1e-9))(rng));
    }
  }
  return o;
}

}  // namespace verge::sched
