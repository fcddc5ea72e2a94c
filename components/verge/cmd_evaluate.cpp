// `verge calibrate` and `verge evaluate` (paper section 5): the hand
// calibration and PD tuning, then the evaluation protocol (8715 trials of
// random length per policy, the same trials for every policy), the
// performance profiles, the success predictor and the cycle durations.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli.h"
#include "common/atomic_file.h"
#include "common/clock.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "common/log.h"
#include "learning/qtable_file.h"
#include "profiles/profile_file.h"
#include "profiles/statistics.h"
#include "progress.h"
#include "rig/calibrator.h"
#include "rig/evaluator.h"
#include "rig/scenario.h"
#include "rig/sim_rig.h"
#include "rig/training.h"
#include "sim/camera_timing.h"
#include "sim/scene.h"

namespace verge::cli {
std::string DefaultScenarioPath();

namespace {

// Hand calibration is made on a well-textured scene, as on a lab bench.
std::string CalibrationScenarioPath() { return DataPath("scenarios/textured.yaml"); }

Calibration RunCalibration(const Scenario& scenario, const CalibrationOptions& o, const std::string& out_dir) {
  SimRig rig(scenario, DefaultRig(o.seed));
  std::cerr << "[calibrate] " << o.runs << " reference scenes, increments up to " << o.max_delta_deg
            << " deg; then a PD gain search\n";
  Progress progress("calibrate", "steps");
  Calibration cal = Calibrate(rig, o, [&](int64_t d, int64_t t) { progress.Update(d, t); });
  std::filesystem::create_directories(out_dir);
  SaveCalibration(out_dir + "/calibration.yaml", cal);
  WriteCalibrationCsv(out_dir + "/calibration.csv", cal);
  return cal;
}

struct CalArgs {
  std::string scenario, out = "out/calibrate";
  std::string matcher;  // --matcher ("" = the scenario's)
  CalibrationOptions opt;
};

Registrar reg_cal("calibrate", [](CLI::App& app) {
  auto a = std::make_shared<CalArgs>();
  auto* cmd = app.add_subcommand("calibrate", "Hand-calibrate Theta_m and Theta_s (paper 5.2) and tune the PD baseline");
  cmd->add_option("--scenario", a->scenario, "scenario YAML (default deploy/scenarios/textured.yaml: a calibration is made on a well-textured scene)");
  AddMatcherOption(cmd, &a->matcher);
  cmd->add_option("--out", a->out, "output folder: calibration.yaml, calibration.csv")->capture_default_str();
  cmd->add_option("--runs", a->opt.runs, "reference scenes")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("--max-delta", a->opt.max_delta_deg, "largest increment (deg of total vergence)")->capture_default_str()->check(CLI::Range(0.5, 25.0));
  cmd->add_option("--seed", a->opt.seed, "seed")->capture_default_str();
  cmd->callback([a] {
    Scenario s = LoadScenario(a->scenario.empty() ? CalibrationScenarioPath() : a->scenario, DefaultTextureDir());
    s.matcher = MatcherFlag(a->matcher, s.matcher);
    const Calibration cal = RunCalibration(s, a->opt, a->out);
    std::cout << "Theta_m: " << cal.baselines.theta_m.size() << " points, Theta_s: " << cal.baselines.theta_s.size()
              << " points, PD kp=" << cal.baselines.pd_kp << " kd=" << cal.baselines.pd_kd << " -> " << a->out
              << "/calibration.yaml\n";
  });
});

// The calibration of the theta-m, theta-s and pd baselines: `given` if set;
// else out/calibrate/calibration.yaml (verge calibrate's default output);
// else the one an earlier evaluation made in `out_dir`; else a new one, made
// here (said on stderr and in the log) and written to `out_dir` for the next
// call. Which one is used is always said.
// Theta_m and Theta_s are maps of one matcher's p: a new calibration uses `matcher`.
Calibration EvaluationCalibration(const std::string& given, const std::string& out_dir, MatcherKind matcher) {
  static auto log = log::Get("evaluate");
  std::string path = given, why = "--calibration";
  if (path.empty() && std::filesystem::exists("out/calibrate/calibration.yaml")) {
    path = "out/calibrate/calibration.yaml", why = "verge calibrate's default output";
  } else if (path.empty() && std::filesystem::exists(out_dir + "/calibration.yaml")) {
    path = out_dir + "/calibration.yaml", why = "made by an earlier verge evaluate in --out";
  }
  if (!path.empty()) {
    if (!std::filesystem::exists(path)) throw InputError(path, "no such calibration file (--calibration)");
    log->info("baselines' calibration: {} ({})", path, why);
    std::cerr << "[evaluate] baselines' calibration: " << path << " (" << why << ")\n";
    Calibration cal = LoadCalibration(path);
    RequireCalibrationMatcher(cal, matcher, path);
    return cal;
  }
  log->info("calibrating the baselines: no --calibration given and no out/calibrate/calibration.yaml; writing {}/calibration.yaml",
            out_dir);
  std::cerr << "[evaluate] calibrating the baselines (no --calibration given, no out/calibrate/calibration.yaml); "
               "the calibration goes to "
            << out_dir << "/calibration.yaml and is reused by the next evaluation into " << out_dir << "\n";
  Scenario cal_scenario = LoadScenario(CalibrationScenarioPath(), DefaultTextureDir());
  cal_scenario.matcher = matcher;
  return RunCalibration(cal_scenario, CalibrationOptions{}, out_dir);
}

struct EvalArgs {
  std::string scenario, qtable = "out/train/qtable.yaml", calibration, out = "out/evaluate";
  std::string matcher;  // --matcher ("" = the scenario's)
  EvalOptions opt;
  std::string policies;
};

std::vector<std::string> SplitPolicies(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : list + ",") {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

// trials.csv (every trial) and cycles.csv (the cycles of the first policy).
void WriteTrialFiles(const std::vector<TrialRecord>& trials, const std::string& first_policy, const std::string& out) {
  std::string ccsv = "policy,budget,index,action_deg,duration_s,dropped\n";
  for (const auto& t : trials) {
    if (t.policy != first_policy) continue;
    for (size_t i = 0; i < t.cycle_durations_s.size(); ++i) {
      ccsv += fmt::format("{},{},{},{:g},{:.4f},0\n", t.policy, t.budget, i, t.cycle_actions_deg[i], t.cycle_durations_s[i]);
    }
  }
  WriteFileAtomic(out + "/trials.csv", TrialsCsv(trials));
  WriteFileAtomic(out + "/cycles.csv", ccsv);
}

// summary.csv and the table on stdout: per policy and budget, r and sigma_c
// with their intervals and the ground-truth errors.
void WriteSummary(const std::vector<TrialRecord>& trials, const std::vector<PerformanceProfile>& profiles,
                  const std::string& out) {
  std::string scsv = "policy,k,trials,r,r_low,r_high,sigma_c,sigma_c_low,sigma_c_high,true_err_median_deg,true_err_p90_deg,true_offset_median_px,true_offset_p90_px,centred_rate,dropped_fraction\n";
  std::cout << fmt::format("{:<12} {:>2} {:>6} {:>22} {:>22} {:>10} {:>9}\n", "policy", "k", "trials", "r [95% CI]",
                           "sigma_c px [95% CI]", "|err| med", "|err| p90");
  std::map<std::pair<std::string, int>, std::vector<const TrialRecord*>> groups;
  for (const auto& t : trials) groups[{t.policy, t.budget}].push_back(&t);
  for (const auto& p : profiles) {
    // The summary is per policy; the conditional profiles are in
    // profiles.yaml only (their ground-truth columns would be the policy's).
    if (!p.condition.empty()) continue;
    for (const auto& b : p.budgets) {
      if (b.trials == 0) continue;  // --budget: the other budgets were not evaluated
      std::vector<double> err, off;
      int centred = 0, valid = 0;
      for (const TrialRecord* t : groups[{p.policy, b.k}]) {
        if (!std::isnan(t->true_error_deg)) err.push_back(std::abs(t->true_error_deg));
        if (!std::isnan(t->true_offset_px)) off.push_back(std::abs(t->true_offset_px));
        if (t->final_valid) ++valid, centred += std::abs(t->final_p_col) <= 1;
      }
      const double emed = Quantile(err, 0.5), e90 = Quantile(err, 0.9);
      scsv += fmt::format("{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n",
                          p.policy, b.k, b.trials, b.success_rate, b.success_ci_low, b.success_ci_high, b.sigma_c,
                          b.sigma_c_ci_low, b.sigma_c_ci_high, emed, e90, Quantile(off, 0.5), Quantile(off, 0.9),
                          valid ? double(centred) / valid : 0.0, b.dropped_fraction);
      std::cout << fmt::format("{:<12} {:>2} {:>6} {:>6.3f} [{:.3f}, {:.3f}] {:>6.2f} [{:>5.2f}, {:>5.2f}] {:>9.3f}° {:>8.3f}°\n",
                               p.policy, b.k, b.trials, b.success_rate, b.success_ci_low, b.success_ci_high, b.sigma_c,
                               b.sigma_c_ci_low, b.sigma_c_ci_high, emed, e90);
    }
  }
  WriteFileAtomic(out + "/summary.csv", scsv);
}

// Paper 5.1: the success predictor, on the specialised policies.
void PrintSuccessPredictor(const std::vector<TrialRecord>& trials) {
  std::vector<TrialRecord> spec;
  for (const auto& t : trials) {
    if (t.policy == "specialised") spec.push_back(t);
  }
  if (spec.empty()) return;
  const SuccessPredictor sp = ComputeSuccessPredictor(spec);
  std::cout << fmt::format("\nsuccess predictor (paper 5.1: 0.782 / 0.095): P(|p|<=1 | neighbours) = {:.3f} (n={}), "
                           "P(|p|<=1 | not neighbours) = {:.3f} (n={})\n",
                           sp.p_centred_given_neighbours, sp.n_neighbours, sp.p_centred_given_not, sp.n_not);
}

// comparisons.csv: specialised vs the baselines, per k >= 2: is the
// difference significant?
void WriteComparisons(const std::vector<PerformanceProfile>& profiles, int K, const std::string& out) {
  std::string cmp = "k,baseline,r_special,r_baseline,r_p_value,sigma_special,sigma_baseline,sigma_ci_overlap,verdict\n";
  auto find = [&](const std::string& pol) -> const PerformanceProfile* {
    for (const auto& p : profiles) {
      if (p.policy == pol) return &p;
    }
    return nullptr;
  };
  if (const PerformanceProfile* s = find("specialised")) {
    std::cout << "\nspecialised vs baselines (k >= 2): better on r or sigma_c, significant at 95 %?\n";
    for (const std::string base : {"iterated-1", "theta-m", "theta-s", "pd"}) {
      const PerformanceProfile* b = find(base);
      if (!b) continue;
      for (int k = 2; k <= K; ++k) {
        const BudgetStats& x = s->budgets[static_cast<size_t>(k - 1)];
        const BudgetStats& y = b->budgets[static_cast<size_t>(k - 1)];
        if (x.trials == 0 || y.trials == 0) continue;
        const double pv = TwoProportionPValue(std::llround(x.success_rate * x.trials), x.trials,
                                              std::llround(y.success_rate * y.trials), y.trials);
        const bool overlap = !(x.sigma_c_ci_high < y.sigma_c_ci_low || y.sigma_c_ci_high < x.sigma_c_ci_low);
        std::string verdict;
        if (x.success_rate > y.success_rate && pv < 0.05) {
          verdict = "better r (significant)";
        } else if (x.sigma_c < y.sigma_c && !overlap) {
          verdict = "better sigma_c (significant)";
        } else if (x.success_rate > y.success_rate || x.sigma_c < y.sigma_c) {
          verdict = "better, not significant";
        } else {
          verdict = "not better";
        }
        cmp += fmt::format("{},{},{:.4f},{:.4f},{:.4g},{:.4f},{:.4f},{},{}\n", k, base, x.success_rate, y.success_rate, pv,
                           x.sigma_c, y.sigma_c, overlap ? 1 : 0, verdict);
        std::cout << fmt::format("  k={} vs {:<10}: r {:.3f} vs {:.3f} (p={:.3g}), sigma_c {:.2f} vs {:.2f} -> {}\n", k,
                                 base, x.success_rate, y.success_rate, pv, x.sigma_c, y.sigma_c, verdict);
      }
    }
  }
  WriteFileAtomic(out + "/comparisons.csv", cmp);
}

// Table 1: cycle durations by adjustment, from the whole path (executor, CAN,
// drive emulator), of the first policy.
void PrintCycleDurations(const std::vector<TrialRecord>& trials, const std::string& first_policy) {
  std::map<double, std::vector<double>> dur;
  for (const auto& t : trials) {
    if (t.policy != first_policy) continue;
    for (size_t i = 0; i < t.cycle_durations_s.size(); ++i) dur[t.cycle_actions_deg[i]].push_back(t.cycle_durations_s[i]);
  }
  std::cout << "\ncycle durations through executor, CAN and drive emulator (" << first_policy
            << " policy) beside the paper's Table 1:\n  delta  n      min    max   (paper min  max)\n";
  for (const auto& row : kPaperTable1) {
    auto it = dur.find(row.adjustment_deg);
    if (it == dur.end() || it->second.empty()) {
      std::cout << fmt::format("  {:>4g}   -      -      -     ({:.3f} {:.3f})\n", row.adjustment_deg, row.min_s, row.max_s);
      continue;
    }
    const auto [mn, mx] = std::minmax_element(it->second.begin(), it->second.end());
    std::cout << fmt::format("  {:>4g}  {:>5}  {:.3f}  {:.3f}  ({:.3f} {:.3f})\n", row.adjustment_deg, it->second.size(), *mn,
                             *mx, row.min_s, row.max_s);
  }
}

void RunEvaluate(EvalArgs& a) {
  if (a.opt.trials < 1 || a.opt.trials > 10'000'000) throw InputError("--trials", "must be in 1..10000000");
  if (!a.policies.empty()) a.opt.policies = SplitPolicies(a.policies);
  const std::string scenario_path = a.scenario.empty() ? DefaultScenarioPath() : a.scenario;
  Scenario scenario = LoadScenario(scenario_path, DefaultTextureDir());
  scenario.matcher = MatcherFlag(a.matcher, scenario.matcher);
  const LearnerState learner = LoadLearnerState(a.qtable);
  RequireMatcher(learner, scenario.matcher, a.qtable);
  const int K = learner.table.config().max_cycles;
  std::cerr << "[evaluate] " << a.qtable << ": " << learner.table.config().actions.Describe() << "\n";
  // Like `train --fresh`: a new profiles file replaces only a valid one, never
  // an unreadable one; LoadProfiles throws InputError naming it.
  if (std::filesystem::exists(a.out + "/profiles.yaml")) LoadProfiles(a.out + "/profiles.yaml");
  std::filesystem::create_directories(a.out);
  if (a.opt.budget != 0 && (a.opt.budget < 1 || a.opt.budget > K)) {
    throw InputError("--budget", fmt::format("must be in 1..{} (K of {}), got {}", K, a.qtable, a.opt.budget));
  }
  Baselines baselines;
  const bool needs_cal = std::any_of(a.opt.policies.begin(), a.opt.policies.end(),
                                     [](const std::string& p) { return p == "theta-m" || p == "theta-s" || p == "pd"; });
  if (needs_cal) baselines = EvaluationCalibration(a.calibration, a.out, scenario.matcher).baselines;
  Progress progress("evaluate", "trials");
  const EvaluationResult evaluated =
      EvaluateOnRig(scenario, learner.table, baselines, a.opt, "vergence", [&](int64_t d, int64_t t) { progress.Update(d, t); });
  const double wall = progress.elapsed_s();
  const std::vector<TrialRecord>& trials = evaluated.trials;
  const std::vector<PerformanceProfile>& profiles = evaluated.profiles;

  WriteTrialFiles(trials, a.opt.policies.front(), a.out);
  SaveProfiles(a.out + "/profiles.yaml", profiles);
  WriteSummary(trials, profiles, a.out);
  PrintSuccessPredictor(trials);
  WriteComparisons(profiles, K, a.out);
  PrintCycleDurations(trials, a.opt.policies.front());
  std::cout << fmt::format("\nevaluated {} trials ({} policies x {}{}) on {} threads in {:.1f} s -> {}\n", trials.size(),
                           a.opt.policies.size(), a.opt.trials,
                           a.opt.budget ? fmt::format(", budget {}", a.opt.budget) : std::string(), a.opt.threads, wall,
                           a.out);
}

Registrar reg_eval("evaluate", [](CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("evaluate", "Evaluate every policy on the same trials; write profiles and statistics (paper 5)");
  cmd->add_option("--scenario", a->scenario, "scenario YAML (default deploy/scenarios/default.yaml)");
  cmd->add_option("--qtable", a->qtable, "Q-table from verge train")->capture_default_str();
  AddMatcherOption(cmd, &a->matcher);
  cmd->add_option("--calibration", a->calibration,
                  "calibration.yaml from verge calibrate (default: out/calibrate/calibration.yaml, else OUT/calibration.yaml "
                  "of an earlier evaluation, else one made now and written there)");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--trials", a->opt.trials, "trials per policy (the paper: 8715)")->capture_default_str();
  cmd->add_option("--seed", a->opt.seed, "seed of the evaluation trials")->capture_default_str();
  cmd->add_option("--threads", a->opt.threads, "worker threads")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--policies", a->policies, "comma-separated subset of: specialised,iterated-1,shortcut-5,theta-m,theta-s,pd");
  cmd->add_option("--budget", a->opt.budget,
                  "evaluate at this budget only (every trial gets k cycles; shortcut-5: the length-K policy cut at k); "
                  "default: the protocol's random budgets 1..K");
  cmd->callback([a] { RunEvaluate(*a); });
});

struct ReportArgs {
  std::string train = "out/train", evaluate = "out/evaluate", out = "out/report";
};

Registrar reg_report("report", [](CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Write the reproduction figures (paper Figures 6-11) as PNG");
  cmd->add_option("--train", a->train, "folder of verge train")->capture_default_str();
  cmd->add_option("--evaluate", a->evaluate, "folder of verge evaluate")->capture_default_str();
  cmd->add_option("--out", a->out, "folder for the PNG figures")->capture_default_str();
  cmd->callback([a] {
    for (const auto& d : {a->train, a->evaluate}) {
      if (!std::filesystem::is_directory(d)) throw InputError(d, "no such folder (run verge train / verge evaluate first)");
    }
    // The script reads one folder: gather the CSVs (copies, the inputs stay).
    const std::string run = a->out + "/.inputs";
    std::filesystem::create_directories(run);
    for (const auto& [dir, files] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {a->train, {"learning_curve.csv", "policy.csv"}},
             {a->evaluate, {"trials.csv", "cycles.csv", "summary.csv"}}}) {
      for (const auto& f : files) {
        if (std::filesystem::exists(dir + "/" + f)) {
          std::filesystem::copy_file(dir + "/" + f, run + "/" + f, std::filesystem::copy_options::overwrite_existing);
        }
      }
    }
    RunPlotScript("report.py", {run, a->out});
  });
});

}  // namespace
}  // namespace verge::cli
