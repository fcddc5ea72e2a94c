#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/checksummed_file.h"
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
  p.column_px = 16;
  for (int k = 1; k <= 5; ++k) {
    BudgetStats b;
    b.k = k;
    b.success_rate = 0.5 + 0.08 * k;
    b.success_ci_low = b.success_rate - 0.03;
    b.success_ci_high = b.success_rate + 0.03;
    b.sigma_c = 3.0 / k;
    b.trials = 100 * k;
    b.accuracy_hist_min_bin = -2;
    b.accuracy_bin_cols = 0.125;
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
  EXPECT_EQ(loaded[0].budgets[2].accuracy_hist_min_bin, -2);
  EXPECT_EQ(loaded[0].budgets[2].accuracy_bin_cols, 0.125);
  EXPECT_EQ(loaded[0].column_px, 16);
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

// A file written before sub-column bins (`hist_min_col`) reads as whole
// columns; a bin width outside [0.001, 1] is refused naming the key.
TEST(ProfileFile, WholeColumnFilesReadAndBadBinWidthsAreRefused) {
  const std::string path = (std::filesystem::temp_directory_path() / "verge_prof_bins.yaml").string();
  const std::string head = "profiles:\n  - task: vergence\n    policy: specialised\n"
                           "    condition: \"\"\n    serving: true\n    computed_at_unix_s: 1.8e9\n    budgets:\n";
  auto write = [&](const std::string& budget) {
    WriteChecksummedYaml(path, "verge-profiles", kProfilesFileVersion, head + "      - " + budget + "\n");
  };
  write("{k: 1, r: 0.9, trials: 10, hist_min_col: -1, hist: [1, 7, 1]}");
  const auto old = LoadProfiles(path);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].budgets[0].accuracy_hist_min_bin, -1);
  EXPECT_EQ(old[0].budgets[0].accuracy_bin_cols, 1.0);
  EXPECT_EQ(old[0].column_px, 8.0);  // files without column_px: the dense matcher's
  for (const std::string bad : {"0", "2", "-0.5"}) {
    write("{k: 1, r: 0.9, trials: 10, hist_min_bin: -1, hist_bin_cols: " + bad + ", hist: [1, 7, 1]}");
    try {
      LoadProfiles(path);
      ADD_FAILURE() << "accepted hist_bin_cols " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("hist_bin_cols " + bad + " is not in [0.001, 1]"), std::string::npos)
          << e.what();
    }
  }
  std::filesystem::remove(path);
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
