#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "profiles/profile_file.h"

namespace verge {
namespace {

// Alike dds/test_convert.cpp's Plain() on purpose: the values RoundTrip asserts
// (success 0.74 at k = 3, this histogram), and only the fields a file keeps.
PerformanceProfile Sample() {
  PerformanceProfile p;
  p.task = "vergence";
  p.policy = "specialised";
  p.serving = true;
  p.computed_at_unix_s = 1.8e9;
  for (int k = 1; k <= 5; ++k) {
    BudgetStats b;
    b.k = k;
    b.success_rate = 0.5 + 0.08 * k;
    b.success_ci_low = b.success_rate - 0.03;
    b.success_ci_high = b.success_rate + 0.03;
    b.sigma_c = 3.0 / k;
    b.trials = 100 * k;
    b.accuracy_hist_min_col = -2;
    b.accuracy_hist = {1, 5, 20, 4, 1};
    p.budgets.push_back(b);
  }
  return p;
}

TEST(ProfileFile, RoundTrip) {
  const std::string path = (std::filesystem::temp_directory_path() / "verge_prof_rt.yaml").string();
  SaveProfiles(path, {Sample()});
  const auto loaded = LoadProfiles(path);
  ASSERT_EQ(loaded.size(), 1u);
  EXPECT_EQ(loaded[0].task, "vergence");
  EXPECT_TRUE(loaded[0].serving);
  ASSERT_EQ(loaded[0].max_k(), 5);
  EXPECT_NEAR(loaded[0].success_rate(3), 0.74, 1e-6);
  EXPECT_EQ(loaded[0].budgets[2].accuracy_hist, (std::vector<uint32_t>{1, 5, 20, 4, 1}));
  EXPECT_EQ(loaded[0].success_rate(0), 0.0);
  std::filesystem::remove(path);
}

TEST(ProfileFile, ValidationRejectsBadNumbers) {
  PerformanceProfile p = Sample();
  EXPECT_EQ(ValidateProfile(p), "");
  p.budgets[1].success_rate = std::nan("");
  EXPECT_NE(ValidateProfile(p), "");
  p = Sample();
  p.budgets[1].k = 7;
  EXPECT_NE(ValidateProfile(p), "");
  p = Sample();
  p.budgets[0].sigma_c = -1;
  EXPECT_NE(ValidateProfile(p), "");
  p = Sample();
  p.task.clear();
  EXPECT_NE(ValidateProfile(p), "");
}

TEST(ProfileFile, CorruptFileIsRefused) {
  const std::string path = (std::filesystem::temp_directory_path() / "verge_prof_bad.yaml").string();
  SaveProfiles(path, {Sample()});
  std::string bytes = ReadFile(path);
  bytes[bytes.size() / 2] = '#';
  WriteFileAtomic(path, bytes);
  EXPECT_THROW(LoadProfiles(path), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace verge
