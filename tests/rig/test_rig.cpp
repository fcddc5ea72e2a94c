// The learning path end to end on the in-process rig: frames -> foveal match
// -> policy -> CiA 402 set-points on the in-memory CAN bus -> drive emulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.h"
#include "common/checksummed_file.h"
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
  uint64_t setpoints = 0;  // each trial has its own bus and axis
  for (int i = 0; i < 20; ++i) {
    rig.BeginTrial(TrialSeed(1, i));
    const uint64_t before = rig.axis().counters().setpoints;  // the set-up moves
    const BudgetOutcome out = rig.RunBudget(3, pd);
    setpoints += rig.axis().counters().setpoints - before;
    EXPECT_EQ(out.executed + out.dropped + out.invalid, static_cast<int>(out.cycles.size()));
    ASSERT_TRUE(out.final_valid);
    const auto truth = rig.last_truth();
    ASSERT_TRUE(truth.has_value());
    converged += std::abs(truth->vergence_error_deg) < 0.3;
  }
  EXPECT_GE(converged, 17);
  EXPECT_GT(setpoints, 20u);  // the budgets' moves really went over the bus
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


// A table trained by the paper's Trainer for `trials` trials (seed 11) on `rig`.
LearnerState Trained(SimRig& rig, const LearningConfig& cfg, int64_t trials) {
  LearnerState state{QTable(cfg)};
  TrainOptions opt;
  opt.trials = trials;
  opt.seed = 11;
  Trainer(rig, state, opt).Run();
  return state;
}

TEST(Rig, ShortTrainingHalvesTheErrorOfARandomPolicy) {
  const Scenario sc = ProceduralScenario(false);
  SimRig rig(sc, TestRig(7));
  LearningConfig cfg;
  cfg.max_cycles = 2;
  cfg.shaping_trials_per_length = 500;
  LearnerState state = Trained(rig, cfg, 1500);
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
  LearnerState state = Trained(rig, cfg, 600);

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

// Under both update rules (the Monte Carlo rule draws its exploring tick
// from the same saved generator).
class RigResume : public ::testing::TestWithParam<LearningConfig::Update> {};

TEST_P(RigResume, CheckpointResumesExactlyWhereItStopped) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("verge_rig_ckpt_" + ToString(GetParam()) + ".yaml")).string();
  const Scenario sc = ProceduralScenario(false);
  SimRig rig(sc, TestRig(8));
  LearningConfig cfg;
  cfg.update = GetParam();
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
  // Every trial's world derives from its seed alone, so the resumed run
  // learned exactly what one uninterrupted run of 80 trials (on another rig) learns.
  SimRig other(sc, TestRig(9));
  LearnerState straight{QTable(cfg)};
  opt.checkpoint_path.clear();
  Trainer(other, straight, opt).Run();
  EXPECT_EQ(straight.table.raw_q(), loaded.table.raw_q());
  EXPECT_EQ(straight.table.raw_visits_sa(), loaded.table.raw_visits_sa());
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Rig, RigResume,
                         ::testing::Values(LearningConfig::Update::kQLearning, LearningConfig::Update::kMonteCarlo),
                         [](const auto& info) { return ToString(info.param); });

// The evaluator's worker threads (one rig each): every policy gets its
// trials, in order, with the budgets of one thread (the records themselves
// are compared by the next test). Also the TSan test of those threads
// (tools/sanitize.sh thread).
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

// The rows of trials.csv of one policy, in their order.
std::string RowsOf(const std::string& csv, const std::string& policy) {
  std::string out;
  size_t at = csv.find('\n') + 1;  // past the header
  while (at < csv.size()) {
    const size_t end = csv.find('\n', at);
    const std::string row = csv.substr(at, end - at + 1);
    if (row.compare(0, policy.size() + 1, policy + ",") == 0) out += row;
    at = end + 1;
  }
  return out;
}

// A trial is a pure function of (policy, budget, trial seed): trials.csv is
// the same byte for byte with 1 or 2 threads, and each policy's rows are the
// same whatever the order of the policies (which decides which rig, on which
// thread, runs a trial, and after which other trials).
TEST(Evaluator, TrialsCsvIsTheSameWhateverTheThreadsAndThePolicyOrder) {
  const Scenario sc = ProceduralScenario(true);
  LearningConfig cfg;
  cfg.max_cycles = 3;
  const QTable table(cfg);
  Baselines b;
  b.theta_m = {{0, 0}, {10, 1}, {40, 5}};
  Evaluator ev(sc, TestRig(7), &table, b, 3);
  EvalOptions one;
  one.trials = 12;
  one.threads = 1;
  one.policies = {"pd", "theta-m", "shortcut-5"};
  EvalOptions two = one;
  two.threads = 2;
  EvalOptions reordered = two;
  reordered.policies = {"shortcut-5", "theta-m", "pd"};
  const std::string a = TrialsCsv(ev.Run(one)), c = TrialsCsv(ev.Run(two)), d = TrialsCsv(ev.Run(reordered));
  EXPECT_EQ(a, c) << "1 thread against 2 threads";
  for (const std::string p : {"pd", "theta-m", "shortcut-5"}) {
    ASSERT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 3 * 12);
    EXPECT_FALSE(RowsOf(a, p).empty()) << p;
    EXPECT_EQ(RowsOf(a, p), RowsOf(d, p)) << p << ": policies in another order";
  }
}

// --budget K: every trial of every policy has budget K; shortcut-5 then runs
// on the same worlds as the others (cut at K), and each record names its world.
TEST(Evaluator, OneBudgetRunsEveryTrialAtThatBudgetOnTheSameWorlds) {
  const Scenario sc = ProceduralScenario(true);
  LearningConfig cfg;
  cfg.max_cycles = 3;
  const QTable table(cfg);
  Evaluator ev(sc, TestRig(7), &table, Baselines{}, 3);
  EvalOptions o;
  o.trials = 6;
  o.budget = 2;
  o.policies = {"pd", "shortcut-5"};
  const auto r = ev.Run(o);
  ASSERT_EQ(r.size(), 12u);
  SimRig rig(sc, TestRig(1));
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(r[i].budget, 2) << i;
    EXPECT_EQ(r[i].trial, static_cast<int64_t>(i % 6)) << i;
    EXPECT_EQ(r[i].seed, TrialSeed(o.seed, r[i].trial)) << i;
    const TrialSetup s = rig.BeginTrial(r[i].seed);
    EXPECT_EQ(r[i].scene_class, s.scene_class) << i;
    EXPECT_EQ(r[i].texture_index, s.texture_index) << i;
    EXPECT_DOUBLE_EQ(r[i].distance_m, s.distance_m) << i;
    EXPECT_DOUBLE_EQ(r[i].start_error_deg, s.start_error_deg) << i;
  }
  for (int bad : {-1, 4}) {
    o.budget = bad;
    EXPECT_THROW(ev.Run(o), InputError) << bad;
  }
}

// Expects ParseScenario to refuse `yaml` with an InputError whose text holds `needle`.
void ExpectRefused(const std::string& yaml, const std::string& needle, const std::string& texture_dir = ".") {
  try {
    ParseScenario(yaml, "s.yaml", texture_dir, ".");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Scenario, BadFilesAreRefusedWithTheKey) {
  auto bad = [](const std::string& yaml, const std::string& needle) { ExpectRefused(yaml, needle); };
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
  // Exact values instead of a range: one of them per trial, each drawn.
  bad("start_error_deg: {values: []}\nclasses:\n  - {class: natural, share: 1}\n", "start_error_deg");
  bad("start_error_deg: {values: [1, x]}\nclasses:\n  - {class: natural, share: 1}\n", "start_error_deg");
  bad("start_error_deg: {values: [1, 40]}\nclasses:\n  - {class: natural, share: 1}\n", "start_error_deg");
  bad("start_error_deg: {value: [1]}\nclasses:\n  - {class: natural, share: 1}\n", "value");
  bad("distance_m: {values: [1, 0.01]}\nclasses:\n  - {class: natural, share: 1}\n", "distance_m");
  bad("distance_m: [1, 2, 3]\nclasses:\n  - {class: natural, share: 1}\n", "distance_m");
  const Scenario listed = ParseScenario(
      "distance_m: {values: [0.5, 2]}\nstart_error_deg: {values: [-4, -1, 1, 4]}\nclasses:\n  - {class: natural, share: 1}\n",
      "s.yaml", ".", ".");
  EXPECT_EQ(listed.distance_min_m, 0.5);
  EXPECT_EQ(listed.distance_max_m, 2);
  std::mt19937_64 rng(3);
  std::map<double, int> errors, distances;
  for (int i = 0; i < 400; ++i) ++errors[listed.DrawStartError(rng)], ++distances[listed.DrawDistance(rng)];
  EXPECT_EQ(errors.size(), 4u);
  for (const double e : {-4.0, -1.0, 1.0, 4.0}) EXPECT_GT(errors[e], 60) << e;
  EXPECT_EQ(distances.size(), 2u);
  EXPECT_GT(distances[0.5], 150);
  // A range stays a range.
  const Scenario ranged = ParseScenario("start_error_deg: [-8, 8]\nclasses:\n  - {class: natural, share: 1}\n", "s.yaml", ".", ".");
  EXPECT_TRUE(ranged.start_error_values_deg.empty());
  EXPECT_EQ(ranged.start_error_min_deg, -8);
}

// `matcher:` selects the rig's matcher (default dense); a bad value names the key.
TEST(Scenario, MatcherKeyReachesTheRig) {
  try {
    ParseScenario("matcher: sparse\nclasses:\n  - {class: natural, share: 1}\n", "s.yaml", ".", ".");
    ADD_FAILURE() << "accepted matcher: sparse";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "s.yaml: matcher");
    EXPECT_NE(e.problem().find("fixed or dense"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ParseScenario("classes:\n  - {class: natural, share: 1}\n", "s.yaml", ".", ".").matcher, MatcherKind::kDense);
  const Scenario fixed = ParseScenario("matcher: fixed\nclasses:\n  - {class: natural, share: 1}\n", "s.yaml", ".", ".");
  EXPECT_EQ(fixed.matcher, MatcherKind::kFixed);
  const SimRig rig(fixed, TestRig());
  EXPECT_EQ(rig.matcher().config().matcher, MatcherKind::kFixed);
}

TEST(Scenario, TheDepthClassesRefuseBadKeysNamingThem) {
  auto bad = [](const std::string& cls, const std::string& needle) {
    ExpectRefused("classes:\n  - {" + cls + "}\n", needle, "/nonexistent-texture-dir");
  };
  bad("class: clutter, share: 1, wobble: 2", "unknown key 'wobble'");
  bad("class: clutter, share: 1, surfaces: [5, 2]", "surfaces");
  bad("class: clutter, share: 1, surfaces: [1.5, 3]", "surfaces");
  bad("class: clutter, share: 1, surfaces: [0, 1e30]", "surfaces");
  bad("class: clutter, share: 1, wall_distance_m: [-1, 4]", "wall_distance_m");
  bad("class: clutter, share: 1, surface_distance_m: [3, 1]", "surface_distance_m");
  bad("class: clutter, share: 1, surface_spread_deg: 90", "surface_spread_deg");
  bad("class: clutter, share: 1, photo_share: 1.5", "photo_share");
  bad("class: clutter, share: 1, scene_file: x.yaml", "unknown key 'scene_file'");
  bad("class: clutter, share: 1, photos: [missing.jpg]", "missing.jpg");
  bad("class: real_depth, share: 1, photos: [a.jpg]", "unknown key 'photos'");
  bad("class: real_depth, share: 1, window_px: [1]", "window_px");
  bad("class: real_depth, share: 1, disparity_scale: 0", "disparity_scale");
  bad("class: real_depth, share: 1, photo_focal_px: -5", "photo_focal_px");
  bad("class: real_depth, share: 1, disparity: nothere.png", "aloeL.jpg");  // the first file read is missing
  // The depth classes' keys belong to them only.
  bad("class: natural, share: 1, surfaces: [1, 2]", "unknown key 'surfaces'");
  bad("class: photo, share: 1, left: aloeL.jpg", "unknown key 'left'");
  // A clutter class without photographs needs no files.
  const Scenario ok = ParseScenario("classes:\n  - {class: clutter, share: 1, surfaces: [0, 3]}\n", "s.yaml",
                                    "/nonexistent-texture-dir", ".");
  ASSERT_TRUE(ok.classes[0].clutter);
  EXPECT_EQ(ok.classes[0].clutter->surfaces_max, 3);
  EXPECT_FALSE(ok.classes[0].hard);
}

// The shares of a committed scenario file's classes, read from the YAML
// itself (its photographs need not be installed), and the share of the
// paper's noise classes (IsHardClass, what Scenario::hard_share() counts).
std::map<std::string, double> Shares(const std::string& file, double* hard) {
  const YAML::Node doc = YAML::LoadFile(std::string(VERGE_SOURCE_DIR) + "/deploy/scenarios/" + file);
  std::map<std::string, double> shares;
  double total = 0;
  for (const auto& c : doc["classes"]) {
    shares[c["class"].as<std::string>()] += c["share"].as<double>();
    total += c["share"].as<double>();
  }
  *hard = 0;
  for (auto& [name, share] : shares) {
    share /= total;
    if (IsHardClass(name)) *hard += share;
  }
  return shares;
}

TEST(Scenario, DefaultMixIsAtLeast30PercentHardAndHasDepth) {
  const Scenario s = LoadScenario(std::string(VERGE_SOURCE_DIR) + "/deploy/scenarios/hard.yaml", ".");
  EXPECT_NEAR(s.hard_share(), 1.0, 1e-12);
  double hard = 0;
  auto d = Shares("default.yaml", &hard);
  EXPECT_GE(hard, 0.30);
  for (const char* c : {"natural", "photo", "clutter", "real_depth", "low_contrast", "periodic", "moving"})
    EXPECT_GT(d[c], 0.0) << c;
  // The paper's lab: clutter-dominated, the noise classes present.
  auto p = Shares("paper.yaml", &hard);
  EXPECT_GE(hard, 0.30);
  for (const auto& [name, share] : p) {
    if (name == "clutter") continue;
    EXPECT_GT(p.at("clutter"), share) << name;
  }
  for (const char* c : {"low_contrast", "periodic", "moving"}) EXPECT_GT(p[c], 0.0) << c;
}

TEST(Rig, DepthClassTrialsAreReproducibleAndStartFromTheFirstSurfaceOnTheAxis) {
  Scenario sc = ParseScenario("seed: 2\nclasses:\n  - {class: clutter, share: 1, surfaces: [2, 6]}\n", "s.yaml", ".", ".");
  sc.textures_per_class = 2;  // the generator's defaults, fewer textures to make
  SimRig a(sc, TestRig(3)), b(sc, TestRig(4));
  std::set<double> distances;
  for (int i = 0; i < 6; ++i) {
    const TrialSetup x = a.BeginTrial(TrialSeed(9, i)), y = b.BeginTrial(TrialSeed(9, i));
    EXPECT_DOUBLE_EQ(x.distance_m, y.distance_m);
    EXPECT_DOUBLE_EQ(x.start_vergence_deg, y.start_vergence_deg);
    ASSERT_EQ(a.scene().planes.size(), b.scene().planes.size());
    EXPECT_EQ(a.scene().planes.back().centre_m, b.scene().planes.back().centre_m);
    // The trial's distance is the first surface on the gaze axis.
    EXPECT_NEAR(a.scene().GazePoint(HeadPose{})->norm(), x.distance_m, 1e-12);
    distances.insert(x.distance_m);
    // The first frame's truth is the commanded start error (within the drive's play).
    PdPolicy pd(0.0, 0.0, a.head().camera().focal_px);
    a.RunBudget(1, pd);
    ASSERT_TRUE(a.last_truth());
    EXPECT_NEAR(a.last_truth()->vergence_error_deg, x.start_error_deg, 0.5) << i;
  }
  EXPECT_EQ(distances.size(), 6u);  // the geometry is redrawn per trial
}

TEST(Rig, RealDepthTrialsRunOnTheRig) {
  const std::string dir = DefaultTextureDir();
  if (!std::filesystem::exists(dir + "/aloeGT.png")) GTEST_SKIP() << "aloeGT.png not in " << dir << " (tools/setup.sh)";
  const Scenario sc = ParseScenario("classes:\n  - {class: real_depth, share: 1}\n", "s.yaml", dir, ".");
  SimRig rig(sc, TestRig(5));
  for (int i = 0; i < 4; ++i) {
    const TrialSetup t = rig.BeginTrial(TrialSeed(11, i));
    EXPECT_EQ(t.scene_class, "real_depth");
    ASSERT_TRUE(rig.scene().depth_photo);
    PdPolicy pd(0.0, 0.0, rig.head().camera().focal_px);
    rig.RunBudget(1, pd);
    ASSERT_TRUE(rig.last_truth());
    EXPECT_NEAR(rig.last_truth()->distance_m, t.distance_m, 1e-9);
    EXPECT_NEAR(rig.last_truth()->vergence_error_deg, t.start_error_deg, 0.5) << i;
  }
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

TEST(Calibration, TheFileRecordsItsMatcherAndAMismatchIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("verge_calm_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "calibration.yaml").string();
  Calibration cal;
  cal.baselines.theta_m = {{0, 0}, {0.5, 0.25}, {6, 1.5}};
  cal.baselines.theta_s = {{0, 0}, {0.5, 0.2}, {6, 1.2}};
  cal.matcher = MatcherKind::kFixed;
  SaveCalibration(path, cal);
  EXPECT_NE(ReadFile(path).find("matcher: fixed\n"), std::string::npos);
  EXPECT_EQ(LoadCalibration(path).matcher, MatcherKind::kFixed);
  EXPECT_EQ(LoadCalibrationFor(path, "", MatcherKind::kFixed, "--calibration").baselines.theta_m, cal.baselines.theta_m);
  // Alike learning/test_qtable_file.cpp's action-set check on purpose: each refusal's message, named part by part.
  try {
    LoadCalibrationFor(path, "", MatcherKind::kDense, "--calibration");
    ADD_FAILURE() << "a fixed-matcher calibration was accepted for the dense matcher";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("'fixed'"), std::string::npos) << m;
    EXPECT_NE(m.find("'dense'"), std::string::npos) << m;
  }
  // A file written before the key existed is a dense calibration.
  std::string body = ReadFile(path);
  body = body.substr(0, body.rfind("crc32:"));
  body = body.substr(body.find('\n') + 1);
  body = body.substr(body.find('\n') + 1);
  body.erase(body.find("matcher: fixed\n"), std::string("matcher: fixed\n").size());
  WriteChecksummedYaml(path, "verge-calibration", kCalibrationFileVersion, body);
  EXPECT_EQ(LoadCalibration(path).matcher, MatcherKind::kDense);
  // Nothing given and no default file: the flag is named, with what to do.
  const std::string absent = (dir / "none.yaml").string();
  try {
    LoadCalibrationFor("", absent, MatcherKind::kDense, "--calibration");
    ADD_FAILURE() << "no calibration was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--calibration"), std::string::npos) << m;
    EXPECT_NE(m.find("verge calibrate"), std::string::npos) << m;
  }
  try {
    LoadCalibrationFor(absent, "", MatcherKind::kDense, "--calibration");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(absent), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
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
