#include "profiles/statistics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <numeric>
#include <random>

namespace verge {

Interval WilsonInterval(int64_t s, int64_t n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = double(s) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double StdDev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / (v.size() - 1));
}

Interval BootstrapStdDevInterval(const std::vector<double>& v, int resamples, uint64_t seed) {
  if (v.size() < 2 || resamples <= 0) return {0.0, 0.0};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, v.size() - 1);
  std::vector<double> sds(resamples), sample(v.size());
  for (int r = 0; r < resamples; ++r) {
    for (auto& x : sample) x = v[pick(rng)];
    sds[r] = StdDev(sample);
  }
  return {Quantile(sds, 0.025), Quantile(sds, 0.975)};
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * (v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

double TwoProportionPValue(int64_t s1, int64_t n1, int64_t s2, int64_t n2) {
  if (n1 <= 0 || n2 <= 0) return 1.0;
  const double p1 = double(s1) / n1, p2 = double(s2) / n2, p = double(s1 + s2) / (n1 + n2);
  const double se = std::sqrt(p * (1 - p) * (1.0 / n1 + 1.0 / n2));
  if (se <= 0) return p1 == p2 ? 1.0 : 0.0;
  const double z = std::abs(p1 - p2) / se;
  return std::erfc(z / std::sqrt(2.0));
}

BudgetStats ComputeBudgetStats(const std::vector<const TrialRecord*>& trials, int k, uint64_t seed) {
  BudgetStats b;
  b.k = k;
  b.trials = static_cast<uint32_t>(trials.size());
  int64_t successes = 0, scheduled = 0, dropped = 0;
  std::vector<double> final_p_success, durations;
  // The accuracy histogram bins one pixel when the matches say their column
  // width (a column, the paper's resolution, cannot tell 0.1 from 1 deg),
  // within +-kHalfBins bins (the outermost bins take what lies beyond).
  constexpr int kHalfBins = 127;
  double column_px = 0;
  for (const TrialRecord* t : trials) {
    if (t->success && t->column_px > 0) column_px = t->column_px;
  }
  const auto bin_of = [&](const TrialRecord& t) {
    const long bin = column_px > 0 ? std::lround(t.final_p_px) : t.final_p_col;
    return static_cast<int>(std::clamp<long>(bin, -kHalfBins, kHalfBins));
  };
  int min_bin = 0, max_bin = 0;
  for (const TrialRecord* t : trials) {
    scheduled += t->executed + t->dropped;
    dropped += t->dropped;
    durations.insert(durations.end(), t->cycle_durations_s.begin(), t->cycle_durations_s.end());
    if (t->success) {
      ++successes;
      final_p_success.push_back(t->final_p_px);
      min_bin = std::min(min_bin, bin_of(*t));
      max_bin = std::max(max_bin, bin_of(*t));
    }
  }
  b.success_rate = trials.empty() ? 0.0 : double(successes) / trials.size();
  const Interval ci = WilsonInterval(successes, static_cast<int64_t>(trials.size()));
  b.success_ci_low = ci.low;
  b.success_ci_high = ci.high;
  b.sigma_c = StdDev(final_p_success);
  const Interval sci = BootstrapStdDevInterval(final_p_success, 400, seed);
  b.sigma_c_ci_low = sci.low;
  b.sigma_c_ci_high = sci.high;
  b.accuracy_hist_min_bin = min_bin;
  b.accuracy_bin_cols = column_px > 0 ? 1.0 / column_px : 1.0;
  b.accuracy_hist.assign(static_cast<size_t>(max_bin - min_bin + 1), 0);
  for (const TrialRecord* t : trials) {
    if (t->success) b.accuracy_hist[static_cast<size_t>(bin_of(*t) - min_bin)]++;
  }
  if (!durations.empty()) {
    b.cycle_mean_s = std::accumulate(durations.begin(), durations.end(), 0.0) / durations.size();
    b.cycle_p50_s = Quantile(durations, 0.5);
    b.cycle_p90_s = Quantile(durations, 0.9);
    b.cycle_max_s = *std::max_element(durations.begin(), durations.end());
  }
  b.dropped_fraction = scheduled ? double(dropped) / scheduled : 0.0;
  return b;
}

SuccessPredictor ComputeSuccessPredictor(const std::vector<TrialRecord>& trials) {
  SuccessPredictor sp;
  int64_t c_nb = 0, c_not = 0;
  for (const auto& t : trials) {
    if (!t.final_valid) continue;
    const bool centred = std::abs(t.final_p_col) <= 1;
    if (t.success) {
      ++sp.n_neighbours;
      c_nb += centred;
    } else {
      ++sp.n_not;
      c_not += centred;
    }
  }
  sp.p_centred_given_neighbours = sp.n_neighbours ? double(c_nb) / sp.n_neighbours : 0.0;
  sp.p_centred_given_not = sp.n_not ? double(c_not) / sp.n_not : 0.0;
  return sp;
}

std::string ConditionLabel(int p_bin, bool neighbours) {
  return "pbin=" + std::to_string(p_bin) + ",nb=" + std::to_string(neighbours ? 1 : 0);
}

std::vector<PerformanceProfile> ProfilesFromTrials(const std::vector<TrialRecord>& trials, const std::string& task,
                                                   int max_cycles, double computed_at_unix_s) {
  std::map<std::string, std::vector<std::vector<const TrialRecord*>>> by;
  std::vector<std::string> order;
  for (const auto& t : trials) {
    auto [it, inserted] = by.try_emplace(t.policy, std::vector<std::vector<const TrialRecord*>>(max_cycles));
    if (inserted) order.push_back(t.policy);
    if (t.budget >= 1 && t.budget <= max_cycles) it->second[static_cast<size_t>(t.budget - 1)].push_back(&t);
  }
  // The matches' column width (every trial of a run has the same matcher).
  double column_px = PerformanceProfile{}.column_px;
  for (const auto& t : trials) {
    if (t.column_px > 0) {
      column_px = t.column_px;
      break;
    }
  }
  std::vector<PerformanceProfile> out;
  for (const auto& name : order) {
    PerformanceProfile p;
    p.task = task;
    p.policy = name;
    p.column_px = column_px;
    p.serving = name == "specialised";
    p.computed_at_unix_s = computed_at_unix_s;
    for (int k = 1; k <= max_cycles; ++k) {
      p.budgets.push_back(ComputeBudgetStats(by[name][static_cast<size_t>(k - 1)], k, 17 + k));
    }
    out.push_back(std::move(p));
  }
  // Conditional profiles (after Zilberstein): the serving policy's profile
  // given the state a grant starts in, from the same trials. Only states seen
  // in at least kMinConditionalTrials trials get one.
  constexpr size_t kMinConditionalTrials = 50;
  std::map<std::string, std::vector<std::vector<const TrialRecord*>>> cond;
  for (const auto& t : trials) {
    if (t.policy != "specialised" || t.start_p_bin < 0 || t.budget < 1 || t.budget > max_cycles) continue;
    auto [it, inserted] = cond.try_emplace(ConditionLabel(t.start_p_bin, t.start_neighbours),
                                           std::vector<std::vector<const TrialRecord*>>(max_cycles));
    it->second[static_cast<size_t>(t.budget - 1)].push_back(&t);
  }
  for (const auto& [label, by_k] : cond) {
    size_t n = 0;
    for (const auto& v : by_k) n += v.size();
    if (n < kMinConditionalTrials) continue;
    PerformanceProfile p;
    p.task = task;
    p.policy = "specialised";
    p.condition = label;
    p.serving = true;
    p.column_px = column_px;
    p.computed_at_unix_s = computed_at_unix_s;
    for (int k = 1; k <= max_cycles; ++k) p.budgets.push_back(ComputeBudgetStats(by_k[static_cast<size_t>(k - 1)], k, 31 + k));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace verge
