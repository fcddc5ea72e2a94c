// Hand calibration of the vergence axis (paper section 5.2): a reference
// image at theta_0, then the vergence axis turned in small increments while
// p is computed by the same foveal match, but against the reference image
// taken earlier by the same (left) camera. Repeated over many scenes, this
// gives distributions of p against the adjustment, from which two tables:
//   Theta_m turns the mean of the p distribution into the fovea;
//   Theta_s, more conservative, turns just its edge (the 90th percentile).
// Matching the left camera against its own reference measures half its image
// shift; a vergence error of the same size would show p = twice that
// (docs/LEARNING.md derives it), so samples are stored as 2 * p_sym.
//
// The same command tunes the PD baseline's gains on the rig (grid search).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rig/evaluator.h"
#include "rig/sim_rig.h"

namespace verge {

struct CalibrationOptions {
  int runs = 24;               // scenes (reference images)
  double max_delta_deg = 12.0; // largest total-vergence increment
  double step_deg = 0.25;
  uint64_t seed = 77;
  double edge_quantile = 0.9;  // Theta_s: the edge of the distribution
  int pd_trials = 300;         // per gain pair in the PD grid search
};

struct Calibration {
  std::vector<double> delta_deg;               // increments
  std::vector<std::vector<double>> p_samples;  // per increment: p (vergence-equivalent px)
  Baselines baselines;                         // theta_m, theta_s, PD gains
  // The matcher whose p the tables map (key `matcher`; files without it were
  // written before there was a choice and are read as dense).
  MatcherKind matcher = MatcherKind::kDense;
};

// Progress in steps: one per reference scene, one per PD trial
// (runs + 15 * pd_trials in all).
using CalibrationProgress = std::function<void(int64_t done, int64_t total)>;
Calibration Calibrate(SimRig& rig, const CalibrationOptions& options, const CalibrationProgress& progress = nullptr);
// Builds Theta_m and Theta_s from the samples (monotone tables).
void BuildThetaTables(Calibration& cal, double edge_quantile);
// Grid search of (kp, kd) minimising the mean final |p_px| over budgets 1..3.
// `on_trial` is called after every trial.
std::pair<double, double> TunePd(SimRig& rig, int trials, uint64_t seed, const std::function<void()>& on_trial = nullptr);

inline constexpr int kCalibrationFileVersion = 1;
void SaveCalibration(const std::string& path, const Calibration& cal);
// Throws InputError naming `path` on a bad file.
Calibration LoadCalibration(const std::string& path);
// Throws InputError naming `path` and both matchers unless `cal` was made
// with `wanted` (Theta_m of one matcher's p is not a map of the other's).
void RequireCalibrationMatcher(const Calibration& cal, MatcherKind wanted, const std::string& path);
// The calibration at `given`, or at `fallback` (verge calibrate's default
// output) when `given` is empty, made with `matcher`. Throws InputError naming
// `flag` when `given` is empty and `fallback` does not exist (saying to run
// verge calibrate or pass the flag), and naming the file when it is missing,
// bad or of another matcher.
Calibration LoadCalibrationFor(const std::string& given, const std::string& fallback, MatcherKind matcher,
                               const std::string& flag);
// calibration.csv: delta_deg, n, mean_p, p10, p90 (for plots).
void WriteCalibrationCsv(const std::string& path, const Calibration& cal);

}  // namespace verge
