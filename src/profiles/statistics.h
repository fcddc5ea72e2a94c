// Statistics behind the performance profiles (paper section 5.2): success
// rate with a Wilson interval, sigma_c with a bootstrap interval, accuracy
// histograms, cycle-duration statistics, and the success predictor of 5.1.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "profiles/performance_profile.h"
#include "profiles/trial_record.h"

namespace verge {

struct Interval {
  double low = 0, high = 0;
};

// 95 % Wilson score interval of a proportion successes/n (n = 0: [0, 1]).
Interval WilsonInterval(int64_t successes, int64_t n, double z = 1.96);
// Sample standard deviation (n - 1); 0 for fewer than two values.
double StdDev(const std::vector<double>& v);
// 95 % percentile-bootstrap interval of the standard deviation; deterministic for a seed.
Interval BootstrapStdDevInterval(const std::vector<double>& v, int resamples, uint64_t seed);
// Quantile by linear interpolation, q in [0, 1]; 0 for an empty vector.
double Quantile(std::vector<double> v, double q);
// Two-sided p-value of the difference of two proportions (pooled z test).
double TwoProportionPValue(int64_t s1, int64_t n1, int64_t s2, int64_t n2);

// BudgetStats for the trials of one policy and budget k.
BudgetStats ComputeBudgetStats(const std::vector<const TrialRecord*>& trials, int k, uint64_t seed);

// Paper 5.1: P(|p| <= 1 column | neighbours) and P(|p| <= 1 column | not neighbours).
struct SuccessPredictor {
  int64_t n_neighbours = 0, n_not = 0;
  double p_centred_given_neighbours = 0, p_centred_given_not = 0;
};
SuccessPredictor ComputeSuccessPredictor(const std::vector<TrialRecord>& trials);

// The condition of a conditional profile: "pbin=<|p| bin>,nb=<0|1>".
std::string ConditionLabel(int p_bin, bool neighbours);

// Profiles of every policy (serving = the specialised one) from the records,
// and the specialised policy's conditional profiles per starting state.
std::vector<PerformanceProfile> ProfilesFromTrials(const std::vector<TrialRecord>& trials, const std::string& task,
                                                   int max_cycles, double computed_at_unix_s);

}  // namespace verge
