// Performance profiles (paper section 5.2): for a policy, and each budget of
// k = 1..K perception-action cycles, how likely success is and how accurate
// the result. k = 0 means no cycles and no improvement. The scheduler plans
// with these; it never sees a Q-table.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace verge {

struct BudgetStats {
  int k = 0;                     // cycles granted
  double success_rate = 0.0;     // r: fraction of trials ending with p, p' adjacent
  double success_ci_low = 0.0;   // 95 % Wilson interval of r
  double success_ci_high = 0.0;
  double sigma_c = 0.0;          // std. deviation of the final p_px given success (pixels)
  double sigma_c_ci_low = 0.0;   // 95 % bootstrap interval of sigma_c
  double sigma_c_ci_high = 0.0;
  // Histogram of the final p given success, in bins of accuracy_bin_cols
  // columns (1: whole columns, the paper's resolution; the evaluator bins one
  // pixel, 1 / column_px): bin i counts p = (accuracy_hist_min_bin + i) *
  // accuracy_bin_cols columns.
  int accuracy_hist_min_bin = 0;
  double accuracy_bin_cols = 1.0;
  std::vector<uint32_t> accuracy_hist;
  double cycle_mean_s = 0.0;     // cycle-duration statistics of executed cycles
  double cycle_p50_s = 0.0;
  double cycle_p90_s = 0.0;
  double cycle_max_s = 0.0;
  double dropped_fraction = 0.0; // cycles dropped at their tick / cycles scheduled
  uint32_t trials = 0;           // how many trials stand behind these numbers
};

struct PerformanceProfile {
  std::string task;       // e.g. "vergence"
  std::string policy;     // e.g. "specialised", "iterated-1", "shortcut-5", "theta-m"
  std::string condition;  // "" (overall) or a state bin such as "pbin=2,nb=1"
  bool serving = false;   // the profile this task serves grants with
  double computed_at_unix_s = 0.0;
  // Width of one column in pixels (the matcher's; outcomes report final p in
  // pixels, p in columns = p_px / column_px). Files without it: 8.
  double column_px = 8.0;
  std::vector<BudgetStats> budgets;  // budgets[i].k == i + 1

  int max_k() const { return static_cast<int>(budgets.size()); }
  // r for k cycles; 0 for k = 0 (no cycles, no improvement); the r of max_k()
  // for k beyond it.
  double success_rate(int k) const {
    if (k <= 0 || budgets.empty()) return 0.0;
    return budgets[static_cast<size_t>(std::min(k, max_k()) - 1)].success_rate;
  }
};

}  // namespace verge
