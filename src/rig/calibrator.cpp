#include "rig/calibrator.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <numeric>

#include "common/atomic_file.h"
#include "common/checksummed_file.h"
#include "common/error.h"
#include "common/yaml_util.h"
#include "profiles/statistics.h"
#include "rig/trainer.h"

namespace verge {

namespace {
// The grid of TunePd (docs/LEARNING.md "The PD baseline").
constexpr double kPdKp[] = {0.5, 0.7, 0.85, 1.0, 1.15};
constexpr double kPdKd[] = {-0.2, 0.0, 0.2};
constexpr int kPdGainPairs = static_cast<int>(std::size(kPdKp) * std::size(kPdKd));
}  // namespace

Calibration Calibrate(SimRig& rig, const CalibrationOptions& o, const CalibrationProgress& progress) {
  const int64_t total = o.runs + static_cast<int64_t>(kPdGainPairs) * o.pd_trials;
  int64_t done = 0;
  auto step = [&] {
    if (progress) progress(++done, total);
  };
  Calibration cal;
  cal.matcher = rig.scenario().matcher;
  for (double d = 0; d <= o.max_delta_deg + 1e-9; d += o.step_deg) cal.delta_deg.push_back(d);
  cal.p_samples.resize(cal.delta_deg.size());
  const auto& hc = rig.head().config();
  for (int run = 0; run < o.runs; ++run, step()) {
    const TrialSetup setup = rig.BeginTrial(TrialSeed(o.seed, run));
    // Reference at a vergence that leaves room for every increment.
    const double v0 = std::clamp(setup.start_vergence_deg, hc.vergence_min_deg + 0.5,
                                 hc.vergence_max_deg - o.max_delta_deg - 0.5);
    if (!rig.MoveVergenceTo(v0)) continue;
    auto ref = rig.camera().WaitForPairExposedAfter(rig.loop().Now(), rig.loop().Now() + 1.0);
    if (!ref) continue;
    const cv::Mat reference = ref->left.clone();
    for (size_t i = 0; i < cal.delta_deg.size(); ++i) {
      if (!rig.MoveVergenceTo(v0 + cal.delta_deg[i])) continue;
      auto pair = rig.camera().WaitForPairExposedAfter(rig.loop().Now(), rig.loop().Now() + 1.0);
      if (!pair) continue;
      const MatchResult m = rig.matcher().Match(reference, pair->left);
      cal.p_samples[i].push_back(2.0 * m.p_px);
    }
  }
  BuildThetaTables(cal, o.edge_quantile);
  std::tie(cal.baselines.pd_kp, cal.baselines.pd_kd) = TunePd(rig, o.pd_trials, o.seed + 1, step);
  return cal;
}

void BuildThetaTables(Calibration& cal, double edge_quantile) {
  auto build = [&](auto statistic) {
    std::vector<std::pair<double, double>> pts{{0.0, 0.0}};
    for (size_t i = 1; i < cal.delta_deg.size(); ++i) {
      if (cal.p_samples[i].size() < 3) continue;
      const double p = statistic(cal.p_samples[i]);
      if (p > pts.back().first + 0.25) pts.emplace_back(p, cal.delta_deg[i]);  // keep the table monotone
    }
    return pts;
  };
  cal.baselines.theta_m = build([](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  });
  cal.baselines.theta_s = build([&](const std::vector<double>& v) { return Quantile(v, edge_quantile); });
}

std::pair<double, double> TunePd(SimRig& rig, int trials, uint64_t seed, const std::function<void()>& on_trial) {
  const double focal = rig.head().camera().focal_px;
  double best = 1e18, best_kp = 1.0, best_kd = 0.0;
  for (double kp : kPdKp) {
    for (double kd : kPdKd) {
      PdPolicy pd(kp, kd, focal);
      double sum = 0;
      int n = 0;
      for (int t = 0; t < trials; ++t) {
        const int budget = 1 + t % 3;
        const TrialRecord r = RunTrial(rig, pd, "pd", budget, TrialSeed(seed, t));
        if (on_trial) on_trial();
        if (!r.final_valid) continue;
        sum += std::abs(r.final_p_px);
        ++n;
      }
      const double mean = n ? sum / n : 1e18;
      if (mean < best) best = mean, best_kp = kp, best_kd = kd;
    }
  }
  return {best_kp, best_kd};
}

namespace {
std::string Points(const std::vector<std::pair<double, double>>& pts) {
  std::string s = "[";
  for (size_t i = 0; i < pts.size(); ++i) s += fmt::format("{}[{:.6g}, {:.6g}]", i ? ", " : "", pts[i].first, pts[i].second);
  return s + "]";
}
std::vector<std::pair<double, double>> ReadPoints(const YAML::Node& doc, const std::string& key, const std::string& path) {
  const YAML::Node n = doc[key];
  if (!n || !n.IsSequence() || n.size() == 0) throw InputError(path, "missing table '" + key + "'");
  std::vector<std::pair<double, double>> out;
  for (const auto& p : n) {
    if (!p.IsSequence() || p.size() != 2) throw InputError(path, "'" + key + "' entries must be [p_px, delta_deg]");
    const double a = p[0].as<double>(), b = p[1].as<double>();
    if (!std::isfinite(a) || !std::isfinite(b) || a < 0 || b < 0 || b > 30) {
      throw InputError(path, "'" + key + "' holds an entry out of range");
    }
    out.emplace_back(a, b);
  }
  return out;
}
}  // namespace

void SaveCalibration(const std::string& path, const Calibration& cal) {
  std::string b;
  b += "theta_m: " + Points(cal.baselines.theta_m) + "\n";
  b += "theta_s: " + Points(cal.baselines.theta_s) + "\n";
  b += fmt::format("pd_kp: {:.6g}\npd_kd: {:.6g}\n", cal.baselines.pd_kp, cal.baselines.pd_kd);
  b += fmt::format("matcher: {}\n", ToString(cal.matcher));
  WriteChecksummedYaml(path, "verge-calibration", kCalibrationFileVersion, b);
}

Calibration LoadCalibration(const std::string& path) {
  const YAML::Node doc = ReadChecksummedYaml(path, "verge-calibration", kCalibrationFileVersion);
  Calibration cal;
  try {
    cal.baselines.theta_m = ReadPoints(doc, "theta_m", path);
    cal.baselines.theta_s = ReadPoints(doc, "theta_s", path);
  } catch (const YAML::Exception&) {
    throw InputError(path, "a Theta table holds a non-number");
  }
  cal.baselines.pd_kp = RequireInRange(YamlGet<double>(doc, "pd_kp", path), -10, 10, path + ": pd_kp");
  cal.baselines.pd_kd = RequireInRange(YamlGet<double>(doc, "pd_kd", path), -10, 10, path + ": pd_kd");
  cal.matcher = ParseMatcherKind(YamlGet<std::string>(doc, "matcher", path, "dense"), path + ": matcher");
  return cal;
}

// Alike RequireMatcher (learning/qtable_file.cpp) on purpose: its own words
// and remedy (verge calibrate).
void RequireCalibrationMatcher(const Calibration& cal, MatcherKind wanted, const std::string& path) {
  if (cal.matcher == wanted) return;
  throw InputError(path, fmt::format("was calibrated with matcher '{}', but matcher '{}' is selected (run verge calibrate "
                                     "--matcher {}, or select matcher '{}')",
                                     ToString(cal.matcher), ToString(wanted), ToString(wanted), ToString(cal.matcher)));
}

Calibration LoadCalibrationFor(const std::string& given, const std::string& fallback, MatcherKind matcher,
                               const std::string& flag) {
  if (given.empty() && !std::filesystem::exists(fallback)) {
    throw InputError(flag, fmt::format("no calibration given and no {}: run verge calibrate --matcher {} (it writes {}) "
                                       "or pass {} FILE",
                                       fallback, ToString(matcher), fallback, flag));
  }
  const std::string path = given.empty() ? fallback : given;
  if (!std::filesystem::exists(path)) throw InputError(path, "no such calibration file (" + flag + ")");
  Calibration cal = LoadCalibration(path);
  RequireCalibrationMatcher(cal, matcher, path);
  return cal;
}

void WriteCalibrationCsv(const std::string& path, const Calibration& cal) {
  std::string out = "delta_deg,n,mean_p,p10,p90\n";
  for (size_t i = 0; i < cal.delta_deg.size(); ++i) {
    const auto& v = cal.p_samples[i];
    if (v.empty()) continue;
    out += fmt::format("{:g},{},{:.4f},{:.4f},{:.4f}\n", cal.delta_deg[i], v.size(),
                       std::accumulate(v.begin(), v.end(), 0.0) / v.size(), Quantile(v, 0.1), Quantile(v, 0.9));
  }
  WriteFileAtomic(path, out);
}

}  // namespace verge
