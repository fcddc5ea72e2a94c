#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "profiles/statistics.h"

namespace verge {
namespace {

TEST(Statistics, WilsonIntervalKnownValues) {
  const Interval ci = WilsonInterval(80, 100);
  EXPECT_NEAR(ci.low, 0.7112, 1e-3);
  EXPECT_NEAR(ci.high, 0.8666, 1e-3);
  const Interval zero = WilsonInterval(0, 50);
  EXPECT_DOUBLE_EQ(zero.low, 0.0);
  EXPECT_GT(zero.high, 0.0);
}

TEST(Statistics, BootstrapIntervalCoversTheTrueDeviation) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 2.0);
  std::vector<double> v(400);
  for (auto& x : v) x = n(rng);
  const Interval ci = BootstrapStdDevInterval(v, 500, 1);
  EXPECT_LT(ci.low, 2.0);
  EXPECT_GT(ci.high, 2.0);
  EXPECT_LT(ci.high - ci.low, 0.6);
}

TEST(Statistics, TwoProportionTestSeparatesRealDifferences) {
  EXPECT_LT(TwoProportionPValue(900, 1000, 800, 1000), 1e-6);
  EXPECT_GT(TwoProportionPValue(80, 100, 78, 100), 0.5);
}

TEST(Statistics, BudgetStatsFromTrials) {
  std::vector<TrialRecord> trials(10);
  for (int i = 0; i < 10; ++i) {
    trials[i].budget = 3;
    trials[i].executed = 3;
    trials[i].dropped = i == 0 ? 1 : 0;
    trials[i].success = i < 8;
    trials[i].final_p_col = (i % 3) - 1;
    trials[i].final_p_px = (i % 3) - 1.0;
    trials[i].cycle_durations_s = {0.62, 0.65, 0.9};
  }
  std::vector<const TrialRecord*> ptrs;
  for (auto& t : trials) ptrs.push_back(&t);
  const BudgetStats b = ComputeBudgetStats(ptrs, 3, 1);
  EXPECT_DOUBLE_EQ(b.success_rate, 0.8);
  EXPECT_EQ(b.trials, 10u);
  EXPECT_EQ(b.accuracy_hist_min_bin, -1);
  ASSERT_EQ(b.accuracy_hist.size(), 3u);
  EXPECT_EQ(b.accuracy_hist[0] + b.accuracy_hist[1] + b.accuracy_hist[2], 8u);
  EXPECT_NEAR(b.dropped_fraction, 1.0 / 31, 1e-12);
  EXPECT_NEAR(b.cycle_max_s, 0.9, 1e-12);
  EXPECT_GT(b.sigma_c, 0.5);
}

// With the matches' column width known, the accuracy histogram bins one
// pixel of the final p_px (a column of 8 px cannot tell 0.2 px from 3 px);
// the outermost bins take what lies beyond +-127 px.
TEST(Statistics, AccuracyHistogramBinsOnePixelOfTheFinalMatch) {
  const std::vector<double> p_px{-0.2, 0.3, 0.4, 1.2, 2.6, 3.0, 400.0};
  std::vector<TrialRecord> trials(p_px.size() + 1);
  for (size_t i = 0; i < trials.size(); ++i) {
    trials[i].budget = 2;
    trials[i].success = i < p_px.size();
    trials[i].final_p_px = i < p_px.size() ? p_px[i] : 50.0;
    trials[i].final_p_col = static_cast<int>(std::lround(trials[i].final_p_px / 8));
    trials[i].column_px = 8;
  }
  std::vector<const TrialRecord*> ptrs;
  for (auto& t : trials) ptrs.push_back(&t);
  const BudgetStats b = ComputeBudgetStats(ptrs, 2, 1);
  EXPECT_EQ(b.accuracy_bin_cols, 0.125);
  EXPECT_EQ(b.accuracy_hist_min_bin, 0);
  ASSERT_EQ(b.accuracy_hist.size(), 128u);
  EXPECT_EQ(b.accuracy_hist[0], 3u);  // -0.2, 0.3, 0.4
  EXPECT_EQ(b.accuracy_hist[1], 1u);
  EXPECT_EQ(b.accuracy_hist[3], 2u);  // 2.6, 3.0
  EXPECT_EQ(b.accuracy_hist[127], 1u);  // 400 px, clamped
  // Without a column width (records of old callers): whole columns, as before.
  for (auto& t : trials) t.column_px = 0;
  const BudgetStats cols = ComputeBudgetStats(ptrs, 2, 1);
  EXPECT_EQ(cols.accuracy_bin_cols, 1.0);
  EXPECT_EQ(cols.accuracy_hist_min_bin, 0);
  EXPECT_EQ(cols.accuracy_hist.size(), 51u);
  EXPECT_EQ(cols.accuracy_hist[0], 6u);
}

TEST(Statistics, SuccessPredictorSplitsByNeighbourBit) {
  std::vector<TrialRecord> t(4);
  for (auto& x : t) x.final_valid = true;
  t[0].success = true;  t[0].final_p_col = 0;
  t[1].success = true;  t[1].final_p_col = 5;
  t[2].success = false; t[2].final_p_col = 1;
  t[3].success = false; t[3].final_p_col = 7;
  const SuccessPredictor sp = ComputeSuccessPredictor(t);
  EXPECT_DOUBLE_EQ(sp.p_centred_given_neighbours, 0.5);
  EXPECT_DOUBLE_EQ(sp.p_centred_given_not, 0.5);
  EXPECT_EQ(sp.n_neighbours, 2);
}

}  // namespace
}  // namespace verge
