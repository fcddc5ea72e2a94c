#include <gtest/gtest.h>

#include "common/error.h"
#include "dds/convert.h"
#include "dds/validate.h"

namespace verge::dds {
namespace {

// Alike profiles/test_profile_file.cpp's Sample() on purpose: every field set (the
// round trip checks them all), its values this file's own.
PerformanceProfile Plain() {
  PerformanceProfile p;
  p.task = "vergence";
  p.policy = "specialised";
  p.condition = "pbin=1,nb=0";
  p.serving = true;
  p.computed_at_unix_s = 1.7e9;
  p.column_px = 16;
  for (int k = 1; k <= 5; ++k) {
    BudgetStats b;
    b.k = k;
    b.success_rate = 0.5 + 0.1 * k / 2;
    b.success_ci_low = b.success_rate - 0.1;
    b.success_ci_high = b.success_rate + 0.1;
    b.sigma_c = 1.0 / k;
    b.sigma_c_ci_low = 0.5 / k;
    b.sigma_c_ci_high = 1.5 / k;
    b.accuracy_hist_min_bin = -1;
    b.accuracy_bin_cols = 0.0625;
    b.accuracy_hist = {2, 10, 3};
    b.cycle_mean_s = 0.8;
    b.cycle_p50_s = 0.7;
    b.cycle_p90_s = 1.2;
    b.cycle_max_s = 1.7;
    b.dropped_fraction = 0.05;
    b.trials = 40;
    p.budgets.push_back(b);
  }
  return p;
}

TEST(DdsConvert, ProfileRoundTripKeepsEveryField) {
  const PerformanceProfile plain = Plain();
  const msg::PerformanceProfile m = ToMsg(plain);
  EXPECT_EQ(Validate(m, {}), "");
  const PerformanceProfile back = FromMsg(m);
  EXPECT_EQ(back.task, plain.task);
  EXPECT_EQ(back.policy, plain.policy);
  EXPECT_EQ(back.condition, plain.condition);
  EXPECT_EQ(back.serving, plain.serving);
  EXPECT_EQ(back.computed_at_unix_s, plain.computed_at_unix_s);
  EXPECT_EQ(back.column_px, plain.column_px);
  ASSERT_EQ(back.budgets.size(), plain.budgets.size());
  for (size_t i = 0; i < plain.budgets.size(); ++i) {
    const auto& a = plain.budgets[i];
    const auto& b = back.budgets[i];
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.success_rate, b.success_rate);
    EXPECT_EQ(a.success_ci_low, b.success_ci_low);
    EXPECT_EQ(a.success_ci_high, b.success_ci_high);
    EXPECT_EQ(a.sigma_c, b.sigma_c);
    EXPECT_EQ(a.sigma_c_ci_low, b.sigma_c_ci_low);
    EXPECT_EQ(a.sigma_c_ci_high, b.sigma_c_ci_high);
    EXPECT_EQ(a.accuracy_hist_min_bin, b.accuracy_hist_min_bin);
    EXPECT_EQ(a.accuracy_bin_cols, b.accuracy_bin_cols);
    EXPECT_EQ(a.accuracy_hist, b.accuracy_hist);
    EXPECT_EQ(a.cycle_mean_s, b.cycle_mean_s);
    EXPECT_EQ(a.cycle_p50_s, b.cycle_p50_s);
    EXPECT_EQ(a.cycle_p90_s, b.cycle_p90_s);
    EXPECT_EQ(a.cycle_max_s, b.cycle_max_s);
    EXPECT_EQ(a.dropped_fraction, b.dropped_fraction);
    EXPECT_EQ(a.trials, b.trials);
  }
  EXPECT_DOUBLE_EQ(back.success_rate(3), plain.success_rate(3));
}

TEST(DdsConvert, ProfilesBeyondTheIdlBoundsAreRefusedNamingTheField) {
  PerformanceProfile p = Plain();
  p.task = std::string(65, 't');
  EXPECT_THROW(ToMsg(p), InputError);
  p = Plain();
  p.budgets.resize(65);
  try {
    ToMsg(p);
    FAIL() << "65 budgets accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "PerformanceProfile.budgets");
  }
  p = Plain();
  p.budgets[2].accuracy_hist.resize(300);
  try {
    ToMsg(p);
    FAIL() << "300 bins accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "PerformanceProfile.budgets[2].accuracy_hist");
  }
}

}  // namespace
}  // namespace verge::dds
