// The learning path end to end on the in-process rig: frames -> foveal match
// -> policy -> CiA 402 set-points on the in-memory CAN bus -> drive emulator.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "common/atomic_file.h"
#include "common/error.h"
#include "learning/learned_policy.h"
#include "profiles/statistics.h"
#include "rig/calibrator.h"
#include "rig/evaluator.h"
#include "rig/sim_rig.h"
#include "rig/trainer.h"
#include "sim/camera_timing.h"

namespace verge {
namespace {

RigConfig TestRig(uint64_t seed = 1) {
  RigConfig rc;
  rc.vergence_axis = DefaultRigAxis();
  rc.seed = seed;
  return rc;
}

// Uniformly random actions of the paper's set, in the direction of sign(p).
struct RandomPolicy : VergencePolicy {
  explicit RandomPolicy(uint64_t seed) : rng(seed) {}
  std::string name() const override { return "random"; }
  double Adjustment(const Observation& o) override {
    static const double kActs[] = {0.1, 0.2, 0.5, 1, 2, 5};
    return AdjustmentDirection(o.p_px) * kActs[std::uniform_int_distribution<int>(0, 5)(rng)];
  }
  std::mt19937_64 rng;
};

TEST(Rig, TrialsAreReproducibleFromTheirSeed) {
  const Scenario sc = ProceduralScenario(true);
  SimRig a(sc, TestRig(3)), b(sc, TestRig(4));
  for (int i = 0; i < 5; ++i) {
    const TrialSetup x = a.BeginTrial(TrialSeed(9, i)), y = b.BeginTrial(TrialSeed(9, i));
    EXPECT_EQ(x.scene_class, y.scene_class);
    EXPECT_DOUBLE_EQ(x.distance_m, y.distance_m);
    EXPECT_DOUBLE_EQ(x.start_vergence_deg, y.start_vergence_deg);
  }
}

TEST(Rig, ABudgetRunsThroughTheCanStackAndConverges) {
  SimRig rig(ProceduralScenario(false), TestRig());
  PdPolicy pd(1.0, 0.0, rig.head().camera().focal_px);
  int converged = 0;
  for (int i = 0; i < 20; ++i) {
    rig.BeginTrial(TrialSeed(1, i));
    const BudgetOutcome out = rig.RunBudget(3, pd);
    EXPECT_EQ(out.executed + out.dropped + out.invalid, static_cast<int>(out.cycles.size()));
    ASSERT_TRUE(out.final_valid);
    const auto truth = rig.last_truth();
    ASSERT_TRUE(truth.has_value());
    converged += std::abs(truth->vergence_error_deg) < 0.3;
  }
  EXPECT_GE(converged, 17);
  EXPECT_GT(rig.axis().counters().setpoints, 20u);  // the moves really went over the bus
}

TEST(Rig, WholePathCycleDurationsMatchTable1Minima) {
  SimRig rig(ProceduralScenario(false), TestRig(5));
  RandomPolicy pol(2);
  std::map<double, std::vector<double>> dur;
  for (int i = 0; i < 400; ++i) {
    rig.BeginTrial(TrialSeed(2, i));
    const BudgetOutcome out = rig.RunBudget(5, pol);
    for (const auto& c : out.cycles) {
      if (c.valid && c.duration_s > 0) dur[std::round(std::abs(c.adjustment_deg) * 10) / 10].push_back(c.duration_s);
    }
  }
  for (const auto& row : kPaperTable1) {
    const auto& v = dur[row.adjustment_deg];
    ASSERT_GT(v.size(), 50u) << row.adjustment_deg;
    const double mn = *std::min_element(v.begin(), v.end());
    EXPECT_NEAR(mn, row.min_s, 0.05 * row.min_s) << "adjustment " << row.adjustment_deg;
  }
}

TEST(Rig, ShortTrainingHalvesTheErrorOfARandomPolicy) {
  const Scenario sc = ProceduralScenario(false);
  SimRig rig(sc, TestRig(7));
  LearningConfig cfg;
  cfg.max_cycles = 2;
  cfg.shaping_trials_per_length = 500;
  LearnerState state{QTable(cfg)};
  TrainOptions opt;
  opt.trials = 1500;
  opt.seed = 11;
  Trainer(rig, state, opt).Run();
  EXPECT_EQ(state.trials_done, 1500);

  GreedyQPolicy greedy(state.table, GreedyQPolicy::Mode::kSpecialised, 0, "specialised");
  RandomPolicy random(5);
  double sum_greedy = 0, sum_random = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const int budget = 1 + i % 2;
    const TrialRecord g = RunTrial(rig, greedy, "specialised", budget, TrialSeed(99, i));
    const TrialRecord r = RunTrial(rig, random, "random", budget, TrialSeed(99, i));
    sum_greedy += std::abs(g.final_p_px);
    sum_random += std::abs(r.final_p_px);
  }
  EXPECT_LT(sum_greedy / n, 0.5 * sum_random / n) << "greedy " << sum_greedy / n << " px, random " << sum_random / n;
}

// An action of `actions` in the direction of sign(p): always `fixed`, or uniformly random if fixed < 0.
struct ActionSetPolicy : VergencePolicy {
  ActionSetPolicy(ActionSet a, int fixed_action, uint64_t seed) : actions(std::move(a)), fixed(fixed_action), rng(seed) {}
  std::string name() const override { return "action-set"; }
  double Adjustment(const Observation& o) override {
    const int n = static_cast<int>(actions.values.size());
    const int a = fixed >= 0 ? fixed : std::uniform_int_distribution<int>(0, n - 1)(rng);
    return AdjustmentDirection(o.p_px) * actions.Magnitude(a, o.p_px);
  }
  ActionSet actions;
  int fixed;
  std::mt19937_64 rng;
};

TEST(Rig, ShortTrainingWithGainActionsBeatsHoldingAndRandomGains) {
  const Scenario sc = ProceduralScenario(false);
  SimRig rig(sc, TestRig(7));
  LearningConfig cfg = LearningConfigForActions("gain", rig.head().camera().focal_px, "test");
  cfg.max_cycles = 1;
  cfg.shaping_trials_per_length = 600;
  LearnerState state{QTable(cfg)};
  TrainOptions opt;
  opt.trials = 600;
  opt.seed = 11;
  Trainer(rig, state, opt).Run();

  GreedyQPolicy greedy(state.table, GreedyQPolicy::Mode::kSpecialised, 0, "specialised");
  ActionSetPolicy hold(cfg.actions, 0, 1), random(cfg.actions, -1, 5);
  std::vector<double> g, h, r;
  for (int i = 0; i < 150; ++i) {
    const uint64_t seed = TrialSeed(99, i);
    g.push_back(std::abs(RunTrial(rig, greedy, "specialised", 1, seed).final_p_px));
    h.push_back(std::abs(RunTrial(rig, hold, "hold", 1, seed).final_p_px));
    r.push_back(std::abs(RunTrial(rig, random, "random", 1, seed).final_p_px));
  }
  const double mg = Quantile(g, 0.5), mh = Quantile(h, 0.5), mr = Quantile(r, 0.5);
  EXPECT_LT(mg, 0.5 * mr) << "median final |p|: greedy " << mg << " px, random gains " << mr << " px, hold " << mh;
  EXPECT_LT(mg, 0.2 * mh) << "median final |p|: greedy " << mg << " px, hold " << mh << " px";
  // Away from the centre, with one cycle, the learned policy trusts a reliable
  // measurement: gain >= 0.75 in every well-visited reliable bin from 4 px out.
  const PQuantizer& q = cfg.quantizer;
  for (int b = q.Bin(4.0); b < q.bins(); ++b) {
    const QState s{b, true, 0, 0};
    if (state.table.state_visits(s) < 30) continue;
    EXPECT_GE(cfg.actions.values[static_cast<size_t>(state.table.GreedyAction(s))], 0.75) << q.Label(b);
  }
}

TEST(Rig, CheckpointResumesExactlyWhereItStopped) {
  const std::string path = (std::filesystem::temp_directory_path() / "verge_rig_ckpt.yaml").string();
  const Scenario sc = ProceduralScenario(false);
  SimRig rig(sc, TestRig(8));
  LearningConfig cfg;
  cfg.max_cycles = 2;
  cfg.shaping_trials_per_length = 20;
  LearnerState state{QTable(cfg)};
  TrainOptions opt;
  opt.trials = 60;
  opt.seed = 3;
  opt.checkpoint_path = path;
  opt.checkpoint_every = 30;
  Trainer(rig, state, opt).Run();
  LearnerState loaded = LoadLearnerState(path);
  EXPECT_EQ(loaded.trials_done, 60);
  EXPECT_EQ(loaded.table.raw_visits_sa(), state.table.raw_visits_sa());
  opt.trials = 80;
  Trainer(rig, loaded, opt).Run();  // resumes at trial 60
  EXPECT_EQ(loaded.trials_done, 80);
  uint64_t updates = 0;
  for (auto v : loaded.table.raw_visits_sa()) updates += v;
  EXPECT_GT(updates, 80u);
  std::filesystem::remove(path);
}

// The evaluator's worker threads (one rig each): every policy gets its
// trials, in order, with the budgets of one thread (the records themselves
// depend on each rig's history, so they are not compared). Also the TSan test
// of those threads (tools/sanitize.sh thread).
TEST(Evaluator, ThreadsRunEveryPolicyOnTheSameBudgets) {
  const Scenario sc = ProceduralScenario(false);
  Evaluator ev(sc, TestRig(7), nullptr, Baselines{}, 3);
  EvalOptions one;
  one.trials = 8;
  one.threads = 1;
  one.policies = {"pd", "pd"};
  EvalOptions two = one;
  two.threads = 2;
  std::atomic<int64_t> reported{0};
  const auto a = ev.Run(one);
  const auto b = ev.Run(two, [&](int64_t done, int64_t total) { reported = std::max<int64_t>(reported, done); });
  ASSERT_EQ(a.size(), 16u);
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(reported.load(), 16);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].policy, b[i].policy) << i;
    EXPECT_EQ(a[i].budget, b[i].budget) << i;
    EXPECT_EQ(b[i].budget, EvalBudget(one.seed, static_cast<int64_t>(i % 8), 3)) << i;
    EXPECT_LE(b[i].executed + b[i].dropped, b[i].budget) << i;
  }
}

TEST(Scenario, BadFilesAreRefusedWithTheKey) {
  auto bad = [](const std::string& yaml, const std::string& needle) {
    try {
      ParseScenario(yaml, "s.yaml", ".", ".");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  bad("classes: []\n", "classes");
  bad("classes:\n  - {class: marble, share: 1}\n", "marble");
  bad("classes:\n  - {class: natural, share: -1}\n", "share");
  bad("distance_m: [-1, 2]\nclasses:\n  - {class: natural, share: 1}\n", "distance_m");
  bad("typo: 1\nclasses:\n  - {class: natural, share: 1}\n", "typo");
  bad("classes:\n  - {class: photo, share: 1, photos: [missing.jpg]}\n", "missing.jpg");
  bad("start_vergence: sideways\nclasses:\n  - {class: natural, share: 1}\n", "start_vergence");
  bad("drive: {backlash_deg: -1}\nclasses:\n  - {class: natural, share: 1}\n", "backlash_deg");
  bad("drive: {gain_err: 0.1}\nclasses:\n  - {class: natural, share: 1}\n", "gain_err");
  bad("fixation_spread_deg: 40\nclasses:\n  - {class: natural, share: 1}\n", "fixation_spread_deg");
  const Scenario ok = ParseScenario("classes:\n  - {class: natural, share: 3}\n  - {class: periodic, share: 1}\n", "s.yaml", ".", ".");
  EXPECT_NEAR(ok.hard_share(), 0.25, 1e-12);
  // The drive imperfection defaults to the geared head's (docs/SIMULATOR.md); keys override it.
  EXPECT_GT(ok.drive.backlash_deg, 0);
  EXPECT_GT(ok.drive.gain_error_sd, 0);
  const Scenario exact = ParseScenario(
      "start_vergence: fixation\nfixation_spread_deg: 5\ndrive: {backlash_deg: 0, gain_error_sd: 0}\nclasses:\n  - {class: natural, share: 1}\n",
      "s.yaml", ".", ".");
  EXPECT_EQ(exact.drive.backlash_deg, 0);
  EXPECT_EQ(exact.drive.gain_error_sd, 0);
  EXPECT_EQ(exact.start_vergence, StartVergence::kFixation);
  EXPECT_EQ(exact.fixation_spread_deg, 5);
}

TEST(Scenario, DefaultMixIsAtLeast30PercentHard) {
  const Scenario s = LoadScenario(std::string(VERGE_SOURCE_DIR) + "/deploy/scenarios/hard.yaml", ".");
  EXPECT_NEAR(s.hard_share(), 1.0, 1e-12);
  // The default scenario names photographs; check its shares without them.
  std::string text = ReadFile(std::string(VERGE_SOURCE_DIR) + "/deploy/scenarios/default.yaml");
  const size_t at = text.find(", photos: [");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find(']', at) - at + 1);
  text.replace(text.find("class: photo"), 12, "class: natural");
  const Scenario d = ParseScenario(text, "default.yaml", ".", ".");
  EXPECT_GE(d.hard_share(), 0.30);
}

TEST(Calibration, TablesAreMonotoneAndTheFileRoundTrips) {
  Calibration cal;
  cal.delta_deg = {0, 1, 2, 3};
  cal.p_samples = {{0, 0.1, -0.1}, {5, 5.5, 4.5, 6}, {10, 11, 9, 12}, {16, 17, 15, 15.5}};
  BuildThetaTables(cal, 0.9);
  ASSERT_GE(cal.baselines.theta_m.size(), 3u);
  for (size_t i = 1; i < cal.baselines.theta_m.size(); ++i) {
    EXPECT_GT(cal.baselines.theta_m[i].first, cal.baselines.theta_m[i - 1].first);
  }
  // Theta_s is the conservative one: less adjustment for the same p.
  ThetaTablePolicy m("m", cal.baselines.theta_m), s("s", cal.baselines.theta_s);
  EXPECT_LT(s.Lookup(10), m.Lookup(10));
  const std::string path = (std::filesystem::temp_directory_path() / "verge_cal.yaml").string();
  SaveCalibration(path, cal);
  const Calibration back = LoadCalibration(path);
  EXPECT_EQ(back.baselines.theta_m.size(), cal.baselines.theta_m.size());
  std::string bytes = ReadFile(path);
  bytes[bytes.size() / 2] ^= 1;
  WriteFileAtomic(path, bytes);
  EXPECT_THROW(LoadCalibration(path), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace verge

namespace verge {
namespace {

TEST(Profiles, ConditionalProfilesPerStartingStateFromTheSameTrials) {
  std::vector<TrialRecord> trials;
  for (int i = 0; i < 400; ++i) {
    TrialRecord t;
    t.policy = "specialised";
    t.budget = 1 + i % 2;
    t.final_valid = true;
    t.start_p_bin = (i % 4 == 0) ? 9 : 1;  // far from the fovea in a quarter of the trials
    t.start_neighbours = true;
    t.success = t.start_p_bin == 1 || i % 8 == 0;  // starting far succeeds less often
    trials.push_back(t);
  }
  const auto profiles = ProfilesFromTrials(trials, "vergence", 2, 1.0);
  const PerformanceProfile* overall = nullptr;
  const PerformanceProfile* near = nullptr;
  const PerformanceProfile* far = nullptr;
  for (const auto& p : profiles) {
    if (p.condition.empty()) overall = &p;
    if (p.condition == ConditionLabel(1, true)) near = &p;
    if (p.condition == ConditionLabel(9, true)) far = &p;
  }
  ASSERT_TRUE(overall && near && far);
  EXPECT_TRUE(near->serving);
  EXPECT_EQ(near->max_k(), 2);
  EXPECT_DOUBLE_EQ(near->success_rate(1), 1.0);
  EXPECT_DOUBLE_EQ(far->success_rate(1), 0.5);
  EXPECT_GT(overall->success_rate(1), far->success_rate(1));
  EXPECT_EQ(near->budgets[0].trials + far->budgets[0].trials, overall->budgets[0].trials);
}

}  // namespace
}  // namespace verge
