// SchedulerCore: grants and revisions, re-planning, rejections, calibration,
// conditional profiles.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/error.h"
#include "scheduler/scheduler_core.h"
#include "scheduler/synthetic_task.h"

// Designated initialisers name only the fields a test sets.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace verge::sched {
namespace {

PerformanceProfile Profile(const std::string& task, std::vector<double> r, const std::string& condition = "") {
  PerformanceProfile p;
  p.task = task;
  p.policy = "specialised";
  p.condition = condition;
  p.serving = condition.empty();
  for (size_t i = 0; i < r.size(); ++i) {
    BudgetStats b;
    b.k = int(i) + 1;
    b.success_rate = b.success_ci_low = b.success_ci_high = r[i];
    p.budgets.push_back(b);
  }
  return p;
}

SchedulerConfig Config(int H = 10) {
  SchedulerConfig c;
  c.horizon_slots = H;
  c.period_s = 1.0;
  c.max_k = 16;
  c.calibration_min_outcomes = 50;
  c.calibration_margin = 0.1;
  return c;
}

const CycleGrant* Find(const std::vector<CycleGrant>& gs, const std::string& task) {
  const CycleGrant* out = nullptr;
  for (const auto& g : gs)
    if (g.task == task) out = &g;
  return out;
}

const std::vector<double> kConcave = {0.3, 0.5, 0.65, 0.75, 0.82, 0.87, 0.9, 0.92};

TEST(SchedulerCore, IssuesSequentialGrantsWithinTheFrame) {
  SchedulerCore core(Config());
  ASSERT_TRUE(core.OnProfile(Profile("a", kConcave), 0).accepted);
  ASSERT_TRUE(core.OnProfile(Profile("b", kConcave), 0).accepted);
  core.OnTime(0.0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 2u);
  int total = 0;
  for (const auto& g : gs) {
    EXPECT_EQ(g.revision, 0u);
    EXPECT_EQ(g.id.epoch, 1u);
    EXPECT_DOUBLE_EQ(g.deadline_s, g.start_s + g.cycles * 1.0);
    total += g.cycles;
  }
  EXPECT_EQ(total, 10);
  EXPECT_NE(gs[0].id, gs[1].id);
  EXPECT_DOUBLE_EQ(gs[1].start_s, gs[0].deadline_s);  // back to back
  EXPECT_EQ(core.next_frame_start_s(), 10.0);
  core.OnTime(10.0);
  const auto next = core.TakeGrants();
  ASSERT_EQ(next.size(), 2u);
  EXPECT_GT(next[0].id.sequence, gs[1].id.sequence);
  EXPECT_EQ(next[0].frame, 1u);
}

TEST(SchedulerCore, ShorteningARunningGrantIsALaterRevisionOfTheSameGrant) {
  SchedulerCore core(Config());
  ASSERT_TRUE(core.OnProfile(Profile("a", kConcave), 0).accepted);
  core.OnTime(0.0);
  const auto first = core.TakeGrants();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].cycles, 8);  // all of its K
  // At t = 2.5 a heavier task joins: a's running grant is cut, b gets the rest.
  ASSERT_TRUE(core.OnProfile(Profile("b", {0.6, 0.9, 0.95}), 2.5).accepted);
  ASSERT_TRUE(core.OnRequest({.task = "b", .weight = 5.0}, 2.5).accepted);
  const auto rev = core.TakeGrants();
  const CycleGrant* a = Find(rev, "a");
  const CycleGrant* b = Find(rev, "b");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->id, first[0].id);
  EXPECT_GT(a->revision, 0u);
  EXPECT_LT(a->cycles, 8);
  EXPECT_GE(a->cycles, 3);  // cycles 0..2 are under way or done
  EXPECT_DOUBLE_EQ(a->start_s, 0.0);
  EXPECT_EQ(b->cycles, 3);
  EXPECT_GE(b->start_s, 3.0);
  EXPECT_GE(core.current_frame()->shortened, 1);
}

TEST(SchedulerCore, LostTaskIsWithdrawnAndItsCyclesGoToTheOthers) {
  SchedulerCore core(Config(12));
  for (const char* t : {"a", "b", "c"}) core.OnProfile(Profile(t, kConcave), 0);
  core.OnTime(0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 3u);
  const CycleGrant b0 = *Find(gs, "b");
  const CycleGrant c0 = *Find(gs, "c");
  EXPECT_EQ(Find(gs, "a")->start_s, 0.0);  // a runs first
  core.OnLivelinessLost("b", 0.5);
  const auto rev = core.TakeGrants();
  const CycleGrant* b = Find(rev, "b");
  const CycleGrant* c = Find(rev, "c");
  ASSERT_TRUE(b && c);
  EXPECT_EQ(b->id, b0.id);
  EXPECT_EQ(b->cycles, 0);  // withdrawn
  EXPECT_EQ(c->id, c0.id);
  EXPECT_GT(c->revision, 0u);
  EXPECT_GT(c->cycles, c0.cycles);  // c takes b's cycles in this frame
  EXPECT_LT(c->start_s, c0.start_s);
  core.OnTime(12);
  const auto next = core.TakeGrants();
  EXPECT_EQ(Find(next, "b"), nullptr);
  EXPECT_EQ(core.live_tasks(), (std::vector<std::string>{"a", "c"}));
  core.OnProfile(Profile("b", kConcave), 13);  // back
  EXPECT_EQ(core.live_tasks().size(), 3u);
}

TEST(SchedulerCore, RejectsBadProfilesRequestsAndOutcomesWithReasonsAndKeepsServing) {
  SchedulerCore core(Config());
  ASSERT_TRUE(core.OnProfile(Profile("good", kConcave), 0).accepted);
  auto nan = Profile("nan", kConcave);
  nan.budgets[2].success_rate = std::numeric_limits<double>::quiet_NaN();
  const Verdict v1 = core.OnProfile(nan, 0);
  EXPECT_FALSE(v1.accepted);
  EXPECT_NE(v1.reason.find("NaN"), std::string::npos) << v1.reason;
  const Verdict v2 = core.OnProfile(Profile("long", std::vector<double>(17, 0.5)), 0);  // K = 17 > max_k 16
  EXPECT_FALSE(v2.accepted);
  EXPECT_NE(v2.reason.find("budgets"), std::string::npos) << v2.reason;
  auto gap = Profile("gap", kConcave);
  gap.budgets[1].k = 5;
  EXPECT_FALSE(core.OnProfile(gap, 0).accepted);

  const Verdict r1 = core.OnRequest({.task = "ghost"}, 0);
  EXPECT_FALSE(r1.accepted);
  EXPECT_NE(r1.reason.find("unknown task"), std::string::npos);
  const Verdict r2 = core.OnRequest({.task = "good", .max_k = -5}, 0);
  EXPECT_FALSE(r2.accepted);
  EXPECT_NE(r2.reason.find("max_k -5"), std::string::npos);
  EXPECT_FALSE(core.OnRequest({.task = "good", .max_k = 1000000}, 0).accepted);
  EXPECT_FALSE(core.OnRequest({.task = "good", .required_success = std::nan("")}, 0).accepted);
  EXPECT_FALSE(core.OnRequest({.task = "good", .weight = -1}, 0).accepted);

  core.OnTime(0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 1u);  // only the good task is planned
  EXPECT_EQ(gs[0].task, "good");
  EXPECT_FALSE(core.OnOutcome({.task = "good", .grant = {1, 999}, .cycles_executed = 1}, 1).accepted);
  EXPECT_FALSE(core.OnOutcome({.task = "good", .grant = gs[0].id, .cycles_executed = -1}, 1).accepted);
  EXPECT_FALSE(core.OnOutcome({.task = "good", .grant = gs[0].id, .cycles_executed = gs[0].cycles + 1}, 1).accepted);
  EXPECT_FALSE(core.OnOutcome({.task = "nan", .grant = gs[0].id, .cycles_executed = 1}, 1).accepted);
  EXPECT_TRUE(core.OnOutcome({.task = "good", .grant = gs[0].id, .cycles_executed = gs[0].cycles, .success = true}, 9).accepted);
  EXPECT_FALSE(core.OnOutcome({.task = "good", .grant = gs[0].id, .cycles_executed = 1}, 9).accepted);  // twice
  EXPECT_EQ(core.rejections().size(), 13u);
  for (const auto& r : core.rejections()) EXPECT_FALSE(r.reason.empty());
  core.OnTime(10);
  EXPECT_EQ(core.TakeGrants().size(), 1u);  // still serving
}

TEST(SchedulerCore, FlagsATaskWhoseProfileDisagreesWithItsOutcomes) {
  SchedulerConfig cfg = Config(16);
  SchedulerCore core(cfg);
  core.OnProfile(Profile("honest", {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}), 0);
  core.OnProfile(Profile("boaster", {0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9}), 0);
  std::mt19937_64 rng(3);
  std::bernoulli_distribution coin(0.5);
  for (int f = 0; f < 120; ++f) {
    const double t = f * 16.0;
    core.OnTime(t);
    for (const auto& g : core.TakeGrants()) {
      if (g.cycles == 0) continue;
      ASSERT_TRUE(core.OnOutcome({.task = g.task, .grant = g.id, .cycles_executed = g.cycles, .success = coin(rng)}, t + 15).accepted);
    }
  }
  EXPECT_TRUE(core.calibration().flagged("boaster"));
  EXPECT_FALSE(core.calibration().flagged("honest"));
  EXPECT_GT(core.calibration().worst_error("boaster"), 0.3);
  const auto entries = core.calibration().entries("boaster");
  ASSERT_FALSE(entries.empty());
  EXPECT_NEAR(entries.front().predicted_rate(), 0.9, 1e-9);
  EXPECT_NEAR(entries.front().observed_rate(), 0.5, 0.1);
}

TEST(SchedulerCore, PrefersAConditionalProfileYoungerThanOneFrame) {
  SchedulerCore core(Config(10));
  core.OnProfile(Profile("v", {0.2, 0.4, 0.6}), 0);
  core.OnProfile(Profile("v", {0.9, 0.95, 0.97}, "pbin=0,nb=1"), 0);
  EXPECT_EQ(core.PlanningProfile("v", 5.0)->condition, "pbin=0,nb=1");
  EXPECT_EQ(core.PlanningProfile("v", 10.5)->condition, "");  // older than a frame (10 s)
  core.OnTime(0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 1u);
  EXPECT_EQ(gs[0].profile_condition, "pbin=0,nb=1");
  EXPECT_NEAR(gs[0].predicted_success, 0.97, 1e-12);
  SchedulerConfig off = Config(10);
  off.use_conditional_profiles = false;
  SchedulerCore plain(off);
  plain.OnProfile(Profile("v", {0.2, 0.4, 0.6}), 0);
  plain.OnProfile(Profile("v", {0.9, 0.95, 0.97}, "pbin=0,nb=1"), 0);
  EXPECT_EQ(plain.PlanningProfile("v", 1.0)->condition, "");
}

TEST(SchedulerCore, ReportsEachFrameWithPredictedAndRealisedUtility) {
  SchedulerCore core(Config(10));
  std::vector<FrameRecord> frames;
  core.SetFrameSink([&](const FrameRecord& f) { frames.push_back(f); });
  core.OnProfile(Profile("a", kConcave), 0);
  core.OnRequest({.task = "a", .weight = 2.0, .required_success = 0.95}, 0);
  core.OnTime(0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 1u);
  core.OnOutcome({.task = "a", .grant = gs[0].id, .cycles_executed = gs[0].cycles, .success = true}, 8);
  core.OnTime(10);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0].predicted_utility, 2.0 * 0.92, 1e-12);
  EXPECT_NEAR(frames[0].realised_utility, 2.0, 1e-12);
  EXPECT_EQ(frames[0].requirements, 1);
  EXPECT_EQ(frames[0].requirements_met, 0);  // 0.95 is beyond the profile
  ASSERT_EQ(frames[0].tasks.size(), 1u);
  EXPECT_NE(frames[0].tasks[0].unmet_reason.find("unreachable"), std::string::npos);
  EXPECT_EQ(frames[0].decision_us.size(), 1u);  // the request came before the frame: one plan
}

TEST(SyntheticTask, OutcomesFollowTheProfile) {
  const YAML::Node n = YAML::Load("{profile: {shape: concave, r_max: 0.9, rate: 0.5, max_k: 6, sigma_c: 2}}");
  SyntheticTask t = SyntheticTask::FromYaml(n, "test", "syn", "");
  std::mt19937_64 rng(5);
  for (int k : {1, 3, 6}) {
    int s = 0;
    const int n_draws = 20000;
    for (int i = 0; i < n_draws; ++i) s += t.Execute(k, rng).success;
    const double r = t.overall_profile().success_rate(k);
    EXPECT_NEAR(double(s) / n_draws, r, 4 * std::sqrt(r * (1 - r) / n_draws)) << "k " << k;
  }
  EXPECT_NEAR(t.overall_profile().success_rate(2), 0.9 * (1 - std::exp(-1.0)), 1e-12);
}

TEST(SyntheticTask, StateDependentOverallProfileIsTheMixture) {
  const YAML::Node n = YAML::Load(R"({states: [
      {condition: near, probability: 0.25, profile: {shape: table, success: [0.9, 0.95]}},
      {condition: far, probability: 0.75, profile: {shape: table, success: [0.1, 0.5]}}]})");
  SyntheticTask t = SyntheticTask::FromYaml(n, "test", "syn", "");
  EXPECT_TRUE(t.state_dependent());
  EXPECT_NEAR(t.overall_profile().success_rate(1), 0.25 * 0.9 + 0.75 * 0.1, 1e-12);
  EXPECT_NEAR(t.overall_profile().success_rate(2), 0.25 * 0.95 + 0.75 * 0.5, 1e-12);
  EXPECT_TRUE(t.overall_profile().serving);
  EXPECT_FALSE(t.conditional_profile().condition.empty());
  EXPECT_EQ(t.conditional_profile().policy, t.overall_profile().policy);
}

TEST(SyntheticTask, BadShapeNamesTheKey) {
  const YAML::Node n = YAML::Load("{profile: {shape: wavy}}");
  try {
    SyntheticTask::FromYaml(n, "exp.yaml: tasks[1]", "x", "");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exp.yaml: tasks[1]: profile"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wavy"), std::string::npos);
  }
}

TEST(Utility, ExpressionOfRateAndAccuracy) {
  const UtilityFunction u = UtilityFunction::Expression("0.7*r + 0.3*acc - 0.01*k", "t");
  EXPECT_NEAR(u.Eval(0.5, 0.2, 3), 0.35 + 0.06 - 0.03, 1e-12);
  EXPECT_NEAR(UtilityFunction::Expression("max(r, acc)^2", "t").Eval(0.5, 0.7, 1), 0.49, 1e-12);
  EXPECT_NEAR(UtilityFunction::Expression("-(r - 1) / 2", "t").Eval(0.5, 0, 1), 0.25, 1e-12);
  EXPECT_THROW(UtilityFunction::Expression("r + speed", "t"), InputError);
  EXPECT_THROW(UtilityFunction::Expression("r +", "t"), InputError);
  EXPECT_THROW(UtilityFunction::Expression("(r", "t"), InputError);
  BudgetStats b;
  b.success_rate = 0.8;
  b.accuracy_hist_min_bin = -1;
  b.accuracy_hist = {1, 2, 1};  // |p| = 1, 0, 1
  EXPECT_NEAR(UtilityFunction::Accuracy().Expected(b, 1), 0.8 * (0.25 * 0.5 + 0.5 * 1 + 0.25 * 0.5), 1e-12);
  EXPECT_THROW(UtilityFunction::Expression("log(k)", "t"), InputError);  // U(0) = log(0)
  const YAML::Node bad = YAML::Load("{kind: expression, expression: 'r * q'}");
  try {
    UtilityFunction::FromYaml(bad, "exp.yaml: utility");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exp.yaml: utility: expression"), std::string::npos) << e.what();
  }
}

// One rule scores an outcome and, in expectation over the profile, a budget:
// the mean realised utility of outcomes drawn from a profile is its U(k),
// for linear and non-linear expressions alike.
TEST(Utility, ThePlannedUtilityIsTheMeanRealisedUtilityOfTheProfilesOutcomes) {
  const YAML::Node n = YAML::Load("{profile: {shape: concave, r_max: 0.9, rate: 0.5, max_k: 4, sigma_c: 2}}");
  const SyntheticTask t = SyntheticTask::FromYaml(n, "test", "syn", "");
  const std::vector<UtilityFunction> rules = {UtilityFunction(), UtilityFunction::Accuracy(),
                                              UtilityFunction::Expression("0.7*r + 0.3*acc - 0.01*k", "t"),
                                              UtilityFunction::Expression("sqrt(acc) + 0.1*r*k", "t")};
  for (const UtilityFunction& u : rules) {
    const std::vector<double> curve = u.Curve(t.overall_profile());
    std::mt19937_64 rng(3);
    for (int k = 1; k <= 4; ++k) {
      const int draws = 40000;
      double sum = 0, sum2 = 0;
      for (int i = 0; i < draws; ++i) {
        const SyntheticOutcome o = t.Execute(k, rng);
        const double x = u.Realised(o.success, o.final_p_cols, o.cycles_executed);
        sum += x;
        sum2 += x * x;
      }
      const double mean = sum / draws, sd = std::sqrt(std::max(0.0, sum2 / draws - mean * mean));
      EXPECT_NEAR(mean, curve[static_cast<size_t>(k)], 4 * sd / std::sqrt(double(draws)) + 1e-12)
          << u.Describe() << " k " << k;
    }
  }
  // The accuracy rule values what a cycle buys beyond success: the same r,
  // a sharper accuracy histogram, more utility.
  PerformanceProfile p = Profile("v", {0.9, 0.9});
  p.budgets[0].accuracy_hist_min_bin = -1;
  p.budgets[0].accuracy_hist = {30, 40, 30};  // |p| = 1 in 60 %
  p.budgets[1].accuracy_hist_min_bin = 0;
  p.budgets[1].accuracy_hist = {100};         // |p| = 0
  const std::vector<double> acc = UtilityFunction::Accuracy().Curve(p);
  EXPECT_NEAR(acc[1], 0.9 * (0.6 * 0.5 + 0.4), 1e-12);
  EXPECT_NEAR(acc[2], 0.9, 1e-12);
  EXPECT_EQ(UtilityFunction().Curve(p)[1], UtilityFunction().Curve(p)[2]);  // success alone sees no gain
  // Bins of one pixel (1/8 column): the same counts now say |p| <= 1 px,
  // which a whole-column histogram could not tell from |p| = 0.
  p.budgets[0].accuracy_bin_cols = 0.125;
  const double a1 = 1.0 / (1.0 + 0.125);
  EXPECT_NEAR(UtilityFunction::Accuracy().Curve(p)[1], 0.9 * (0.6 * a1 + 0.4), 1e-12);
}

// Outcomes carry the final p in pixels; the core turns them into the task's
// own columns by its profile's column_px (the fixed matcher's 16 px, the
// dense one's 8), and 8 px for a task it has no profile of.
TEST(SchedulerCore, OutcomePixelsBecomeTheTasksOwnColumns) {
  SchedulerCore core(Config(10));
  PerformanceProfile fixed = Profile("fixed_task", {0.5, 0.6});
  fixed.column_px = 16;
  ASSERT_TRUE(core.OnProfile(fixed, 0).accepted);
  ASSERT_TRUE(core.OnProfile(Profile("dense_task", {0.5, 0.6}), 0).accepted);
  EXPECT_DOUBLE_EQ(core.ColumnsOf("fixed_task", 24.0, 0), 1.5);
  EXPECT_DOUBLE_EQ(core.ColumnsOf("dense_task", 24.0, 0), 3.0);
  EXPECT_DOUBLE_EQ(core.ColumnsOf("unknown", -4.0, 0), -0.5);
}

// A grant that executed no cycle achieves U(0), whatever it reports; the
// realised utility scores the final p as it is (no rounding to a column).
TEST(Utility, AnOutcomeWithNoCycleExecutedAchievesUZero) {
  for (const UtilityFunction& u : {UtilityFunction(), UtilityFunction::Accuracy(),
                                   UtilityFunction::Expression("0.5 + 0.5*acc - 0.1*k", "t")}) {
    EXPECT_EQ(u.Realised(true, 0.0, 0), u.Eval(0, 0, 0)) << u.Describe();
    for (const double p_cols : {0.0, 0.3, -0.7, 1.0}) {
      EXPECT_DOUBLE_EQ(u.Realised(true, p_cols, 2), u.Eval(1.0, 1.0 / (1.0 + std::abs(p_cols)), 2)) << u.Describe();
    }
  }
  SchedulerCore core(Config(10));
  std::vector<FrameRecord> frames;
  core.SetFrameSink([&](const FrameRecord& f) { frames.push_back(f); });
  core.OnProfile(Profile("a", kConcave), 0);
  core.OnTime(0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 1u);
  ASSERT_TRUE(core.OnOutcome({.task = "a", .grant = gs[0].id, .cycles_executed = 0, .success = true}, 8).accepted);
  core.OnTime(10);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_TRUE(frames[0].tasks[0].realised.has_value());
  EXPECT_EQ(*frames[0].tasks[0].realised, 0.0);
  EXPECT_EQ(frames[0].realised_utility, 0.0);
}

// A grant whose outcome never arrives is a miss once its end plus the grace
// has passed (the process sets outcome_grace_s), in the frame's
// deadline_misses and outcomes_missing; an outcome in time is none.
TEST(SchedulerCore, AMissingOutcomeCountsAsADeadlineMiss) {
  SchedulerConfig c = Config(10);
  c.outcome_grace_s = 0.5;
  SchedulerCore core(c);
  std::vector<FrameRecord> frames;
  core.SetFrameSink([&](const FrameRecord& f) { frames.push_back(f); });
  core.OnProfile(Profile("a", kConcave), 0);
  core.OnProfile(Profile("b", kConcave), 0);
  core.OnTime(0);
  const auto gs = core.TakeGrants();
  ASSERT_EQ(gs.size(), 2u);
  const CycleGrant& a = *Find(gs, "a");
  const CycleGrant& b = *Find(gs, "b");
  ASSERT_TRUE(core.OnOutcome({.task = "a", .grant = a.id, .cycles_executed = a.cycles, .success = true}, a.deadline_s).accepted);
  core.CheckOutcomes(b.deadline_s + 0.4);  // within the grace
  EXPECT_EQ(core.outcomes_missing(), 0);
  core.CheckOutcomes(b.deadline_s + 0.6);
  EXPECT_EQ(core.outcomes_missing(), 1);
  core.CheckOutcomes(b.deadline_s + 0.7);  // counted once
  EXPECT_EQ(core.outcomes_missing(), 1);
  core.OnTime(10);
  core.OnTime(20);
  core.OnTime(30);  // frame 0 is two frames old: reported without b's outcome
  ASSERT_GE(frames.size(), 1u);
  EXPECT_EQ(frames[0].frame, 0u);
  EXPECT_EQ(frames[0].outcomes, 1);
  EXPECT_EQ(frames[0].outcomes_missing, 1);
  EXPECT_EQ(frames[0].deadline_misses, 1);
}

TEST(SchedulerCore, OffOnAVirtualClockUnlessAGraceIsSet) {
  SchedulerCore core(Config(10));  // outcome_grace_s < 0
  std::vector<FrameRecord> frames;
  core.SetFrameSink([&](const FrameRecord& f) { frames.push_back(f); });
  core.OnProfile(Profile("a", kConcave), 0);
  core.OnTime(0);
  ASSERT_EQ(core.TakeGrants().size(), 1u);
  for (double t : {10.0, 20.0, 30.0}) core.OnTime(t);
  ASSERT_GE(frames.size(), 1u);
  EXPECT_EQ(frames[0].deadline_misses, 0);
  EXPECT_EQ(core.outcomes_missing(), 0);
}

// The scheduler process's gating (SchedulerConfig::require_grant_reader): a
// task is planned only while its grant reader is known to be matched.
const std::vector<double> kShort = {0.5, 0.67, 0.75, 0.8, 0.83};
SchedulerConfig GatedConfig() {
  SchedulerConfig c = Config();
  c.require_grant_reader = true;
  return c;
}

TEST(SchedulerCoreGrantReader, NoGrantBeforeTheReaderMatchedThenAGrantAtOnce) {
  SchedulerCore core(GatedConfig());
  core.OnTime(0.0);
  ASSERT_TRUE(core.OnProfile(Profile("a", kShort), 0.5).accepted);
  EXPECT_TRUE(core.TakeGrants().empty());  // alive, but no reader yet
  EXPECT_EQ(core.live_tasks(), std::vector<std::string>{"a"});
  // Its requests are judged all the same.
  EXPECT_TRUE(core.OnRequest({.task = "a", .weight = 2.0}, 0.6).accepted);
  EXPECT_FALSE(core.OnRequest({.task = "a", .max_k = 500}, 0.6).accepted);
  EXPECT_TRUE(core.TakeGrants().empty());
  core.SetGrantReader("a", true, 0.7);
  const auto gs = core.TakeGrants();
  const CycleGrant* a = Find(gs, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_GT(a->cycles, 0);
  EXPECT_GE(a->start_s, 1.0);  // the next slot
  core.SetGrantReader("a", true, 0.8);  // no change, no revision
  EXPECT_TRUE(core.TakeGrants().empty());
}

TEST(SchedulerCoreGrantReader, LostReaderWithdrawsTheGrantAndTheTaskWaitsForTheNextMatch) {
  SchedulerCore core(GatedConfig());
  for (const char* t : {"a", "b"}) {
    ASSERT_TRUE(core.OnProfile(Profile(t, kShort), 0).accepted);
    core.SetGrantReader(t, true, 0);
  }
  core.OnTime(0.0);
  const auto first = core.TakeGrants();
  const CycleGrant* b0 = Find(first, "b");
  ASSERT_TRUE(Find(first, "a") && b0);
  ASSERT_GT(b0->start_s, 0.5);  // b runs second: not started at 0.5
  core.SetGrantReader("b", false, 0.5);
  const auto rev = core.TakeGrants();
  const CycleGrant* b = Find(rev, "b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->id, b0->id);
  EXPECT_EQ(b->cycles, 0);  // withdrawn
  EXPECT_EQ(core.live_tasks().size(), 2u);  // still alive: only unreachable
  core.OnTime(10.0);
  const auto next = core.TakeGrants();
  EXPECT_EQ(Find(next, "b"), nullptr);
  ASSERT_NE(Find(next, "a"), nullptr);
  core.SetGrantReader("b", true, 10.5);
  const auto back = core.TakeGrants();
  ASSERT_NE(Find(back, "b"), nullptr);
  EXPECT_GT(Find(back, "b")->cycles, 0);
}

TEST(SchedulerCoreGrantReader, WithoutTheOptionEveryLiveTaskIsPlanned) {
  SchedulerCore core(Config());  // require_grant_reader off
  ASSERT_TRUE(core.OnProfile(Profile("a", kShort), 0).accepted);
  core.OnTime(0.0);
  EXPECT_NE(Find(core.TakeGrants(), "a"), nullptr);
}

}  // namespace
}  // namespace verge::sched
