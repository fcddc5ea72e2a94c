#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numeric>

#include "common/error.h"
#include "learning/learned_policy.h"
#include "learning/q_learning.h"
#include "vergence/baseline_policies.h"
#include "vergence/policy.h"

namespace verge {
namespace {

TEST(QLearning, AlphaOneOverKMakesQTheMeanOfRewards) {
  QTable t{LearningConfig{}};
  const QState s = t.MakeState(3.0, true, 0, 0);
  std::vector<double> rewards{-1, -4, -2.5, -7, -0.5, -3};
  for (double r : rewards) t.Update(s, 2, r, std::nullopt);
  const double mean = std::accumulate(rewards.begin(), rewards.end(), 0.0) / rewards.size();
  EXPECT_NEAR(t.q(s, 2), mean, 1e-12);
  EXPECT_EQ(t.visits(s, 2), rewards.size());
  EXPECT_EQ(t.q(s, 1), 0.0);
}

// The terminal reward is -|p_px| of the final match, or with RewardTruth
// -|true offset|; an invalid final frame, or a truth the simulator does not
// know, updates nothing.
TEST(LearningPolicy, TerminalRewardIsTheMeasuredMatchOrTheTruth) {
  QTable t{LearningConfig{}};
  Explorer e(t, 3);
  LearningPolicy policy(t, e);
  Observation first;
  first.p_px = 12.0;
  first.reliable = true;
  first.budget = 1;
  Observation final_obs = first;
  final_obs.p_px = -2.5;
  const QState s = t.MakeState(first.p_px, true, 0, 0);
  auto run = [&](bool valid) {
    policy.BeginTrial(1);
    policy.Adjustment(first);
    policy.EndTrial(final_obs, valid);
  };
  run(true);
  EXPECT_DOUBLE_EQ(policy.last_reward(), -2.5);
  std::optional<double> truth = 0.75;
  policy.RewardTruth([&] { return truth; });
  run(true);
  EXPECT_DOUBLE_EQ(policy.last_reward(), -0.75);
  uint32_t visits = 0;
  for (int a = 0; a < t.num_actions(); ++a) visits += t.visits(s, a);
  EXPECT_EQ(visits, 2u);
  run(false);
  EXPECT_TRUE(std::isnan(policy.last_reward()));
  truth.reset();
  run(true);
  EXPECT_TRUE(std::isnan(policy.last_reward()));
  visits = 0;
  for (int a = 0; a < t.num_actions(); ++a) visits += t.visits(s, a);
  EXPECT_EQ(visits, 2u) << "an unknown final offset updated the table";
}

// Monte Carlo control with one exploring cycle: over many trials of budget 3,
// the exploring tick is each of the three about equally often; the cycles
// before it are greedy and not updated; the exploring cycle and the greedy
// ones after it are updated towards the trial's own terminal reward (never
// towards max Q of the next state); an invalid final frame updates nothing.
TEST(LearningPolicy, MonteCarloExploresOneTickAndUpdatesTowardsTheTrialsReward) {
  LearningConfig c = LearningConfigForActions("gain", 620, "test");
  c.update = LearningConfig::Update::kMonteCarlo;
  c.exploration = LearningConfig::Exploration::kEpsilonGreedy;
  c.epsilon = 1.0;  // the exploring cycle always draws at random: its action tells it apart
  QTable t{c};
  // A known greedy action everywhere: action 4 has the best (only) estimate.
  for (int s_r = 0; s_r < 3; ++s_r) {
    for (double p : {12.0, 6.0, 3.0}) t.Update(t.MakeState(p, true, s_r, 0), 4, -100.0, std::nullopt);
  }
  Explorer e(t, 11);
  LearningPolicy policy(t, e);
  auto obs = [](double p, int s_r) {
    Observation o;
    o.p_px = p;
    o.reliable = true;
    o.s_r = s_r;
    o.budget = 3;
    return o;
  };
  std::map<int, int> explored_at;  // tick -> trials
  const double px[3] = {12.0, 6.0, 3.0};
  const QState s0 = t.MakeState(px[0], true, 2, 0);
  for (int trial = 0; trial < 600; ++trial) {
    const uint32_t before0 = t.visits(s0, 4);
    policy.BeginTrial(3);
    int first_other = -1;
    for (int tick = 0; tick < 3; ++tick) {
      const double m = policy.Adjustment(obs(px[tick], 2 - tick));
      const double greedy = t.config().actions.Magnitude(4, px[tick]);
      if (first_other < 0 && std::abs(m - greedy) > 1e-12) first_other = tick;
    }
    policy.EndTrial(obs(-200.0, 0), true);  // worse than every estimate: action 4 stays greedy
    if (first_other >= 0) ++explored_at[first_other];
    if (first_other > 0) {
      EXPECT_EQ(t.visits(s0, 4), before0) << "a greedy cycle before the exploring one was updated";
    }
  }
  // Ticks are drawn uniformly (600 trials, 5 of 6 draws differ from the greedy action).
  for (int tick = 0; tick < 3; ++tick) EXPECT_GT(explored_at[tick], 120) << "tick " << tick;
  // Every explored action of the first tick holds exactly the mean of its
  // trials' terminal rewards (-200), where a bootstrapped target would have
  // taken max Q of the next state (> -200: action 4 there started at -100).
  int checked = 0;
  for (int a = 0; a < t.num_actions(); ++a) {
    if (a == 4 || t.visits(s0, a) == 0) continue;
    EXPECT_DOUBLE_EQ(t.q(s0, a), -200.0) << "action " << a;
    ++checked;
  }
  EXPECT_GE(checked, 4);
  // An invalid final frame updates nothing.
  const auto visits = t.raw_visits_sa();
  policy.BeginTrial(3);
  for (int tick = 0; tick < 3; ++tick) policy.Adjustment(obs(px[tick], 2 - tick));
  policy.EndTrial(obs(0.0, 0), false);
  EXPECT_EQ(t.raw_visits_sa(), visits);
}

TEST(QLearning, MinimumAlphaWeightsRecentRewards) {
  LearningConfig c;
  c.min_alpha = 0.5;
  QTable t{c};
  const QState s = t.MakeState(3.0, true, 0, 0);
  for (int i = 0; i < 20; ++i) t.Update(s, 0, -10, std::nullopt);
  t.Update(s, 0, 0, std::nullopt);
  EXPECT_NEAR(t.q(s, 0), -5.0, 1e-9);  // plain 1/k would give -10*20/21
}

TEST(QLearning, NonTerminalTargetIsMaxOfNextState) {
  QTable t{LearningConfig{}};
  const QState last = t.MakeState(1.0, true, 0, 1);
  t.Update(last, 0, -3, std::nullopt);
  t.Update(last, 1, -1, std::nullopt);  // max over actions is -1 (others still 0!)
  // Untouched actions are 0, so the max is 0: make all visited.
  for (int a = 2; a < t.num_actions(); ++a) t.Update(last, a, -5, std::nullopt);
  const QState first = t.MakeState(10.0, false, 1, 0);
  t.Update(first, 4, 0.0, last);
  EXPECT_NEAR(t.q(first, 4), -1.0, 1e-12);
}

TEST(QLearning, StateQuantisationAndSymmetry) {
  QTable t{LearningConfig{}};
  const auto& q = t.config().quantizer;
  EXPECT_EQ(q.Bin(0.0), 0);
  EXPECT_EQ(q.Bin(0.74), 0);
  EXPECT_EQ(q.Bin(0.75), 1);
  EXPECT_EQ(q.Bin(1000.0), q.bins() - 1);
  // |p|: the sign does not change the state (the paper's symmetry).
  EXPECT_EQ(t.StateIndex(t.MakeState(-5, true, 2, 0)), t.StateIndex(t.MakeState(5, true, 2, 0)));
  EXPECT_NE(t.StateIndex(t.MakeState(5, false, 2, 0)), t.StateIndex(t.MakeState(5, true, 2, 0)));
  EXPECT_NE(t.StateIndex(t.MakeState(5, true, 1, 0)), t.StateIndex(t.MakeState(5, true, 2, 0)));
  EXPECT_EQ(AdjustmentDirection(-0.1), -1);
  EXPECT_EQ(AdjustmentDirection(0.0), +1);
}

TEST(QLearning, ExecutedCyclesVariableSplitsStates) {
  LearningConfig c;
  c.state_has_executed = true;
  QTable t{c};
  EXPECT_NE(t.StateIndex(t.MakeState(5, true, 1, 0)), t.StateIndex(t.MakeState(5, true, 1, 2)));
  QTable plain{LearningConfig{}};
  EXPECT_EQ(t.num_states(), plain.num_states() * 5);
}

TEST(Shaping, ThousandTrialsOfEachLengthThenRandom) {
  ShapingSchedule sched(5, 1000);
  std::mt19937_64 rng(1);
  for (int64_t i = 0; i < 5000; ++i) ASSERT_EQ(sched.LengthOf(i, rng), i / 1000 + 1) << i;
  std::map<int, int> counts;
  for (int64_t i = 5000; i < 9667; ++i) counts[sched.LengthOf(i, rng)]++;
  ASSERT_EQ(counts.size(), 5u);
  for (auto [len, n] : counts) {
    EXPECT_GE(len, 1);
    EXPECT_LE(len, 5);
    EXPECT_NEAR(n, 4667 / 5.0, 150);
  }
}

TEST(Softmax, TemperatureFollowsThePaperAndAnneals) {
  QTable t{LearningConfig{}};
  const QState s = t.MakeState(8, false, 0, 0);
  Explorer e(t, 7);
  EXPECT_DOUBLE_EQ(e.Temperature(s), 1000.0);
  for (int i = 0; i < 100; ++i) t.CountStateVisit(s);
  EXPECT_NEAR(e.Temperature(s), 1000.0 * std::pow(0.99, 100), 1e-9);
}

// The greedy action is the best of the tried ones: an untried action's
// initial 0 is no estimate (rewards are <= 0), and it must not enter the
// bootstrapped target either.
TEST(QLearning, GreedyAndMaxQIgnoreUntriedActions) {
  QTable t{LearningConfig{}};
  const QState last = t.MakeState(1.0, true, 0, 1);
  EXPECT_EQ(t.GreedyAction(last), 0);  // nothing tried: all 0, the first
  t.Update(last, 2, -3, std::nullopt);
  t.Update(last, 4, -1, std::nullopt);
  EXPECT_EQ(t.GreedyAction(last), 4);
  EXPECT_DOUBLE_EQ(t.MaxQ(last), -1.0);
  const QState first = t.MakeState(10.0, false, 1, 0);
  t.Update(first, 1, 0.0, last);
  EXPECT_NEAR(t.q(first, 1), -1.0, 1e-12);  // not 0, the untried actions' initial value
}

TEST(Softmax, UniformWhenHotGreedyWhenCold) {
  QTable t{LearningConfig{}};
  const QState s = t.MakeState(8, false, 0, 0);
  for (int a = 0; a < t.num_actions(); ++a) t.Update(s, a, -10.0 + a, std::nullopt);  // best: last
  Explorer e(t, 11);
  std::vector<int> hot(t.num_actions());
  for (int i = 0; i < 6000; ++i) hot[e.Select(s)]++;
  for (int n : hot) EXPECT_NEAR(n, 1000, 150);  // tau = 1000 >> Q spread: about uniform
  for (int i = 0; i < 2000; ++i) t.CountStateVisit(s);  // tau = 1000 * 0.99^2000 ~ 2e-6
  for (int i = 0; i < 200; ++i) EXPECT_EQ(e.Select(s), t.num_actions() - 1);
}

TEST(EpsilonGreedy, TenPercentRandom) {
  LearningConfig c;
  c.exploration = LearningConfig::Exploration::kEpsilonGreedy;
  QTable t{c};
  const QState s = t.MakeState(8, false, 0, 0);
  for (int a = 0; a < t.num_actions(); ++a) t.Update(s, a, -10.0 + a, std::nullopt);
  Explorer e(t, 3);
  int greedy = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) greedy += e.Select(s) == t.num_actions() - 1;
  // 90 % greedy plus the 1/6 of random picks that hit the greedy action.
  EXPECT_NEAR(greedy / double(n), 0.9 + 0.1 / 6, 0.01);
}

TEST(ActionSet, PaperStepsAreFixedWhateverP) {
  const ActionSet a = ActionSet::Paper();
  EXPECT_EQ(a.name(), "paper");
  EXPECT_EQ(a.values, (std::vector<double>{0.1, 0.2, 0.5, 1, 2, 5}));
  for (double p : {0.0, 0.3, 7.0, 60.0}) {
    for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(a.Magnitude(i, p), a.values[static_cast<size_t>(i)]);
  }
}

TEST(ActionSet, GainsScaleTheGeometricInverseMap) {
  const double f = 620.0;
  const ActionSet a = ActionSet::Gains(f);
  EXPECT_EQ(a.name(), "gain");
  EXPECT_EQ(a.values, (std::vector<double>{0, 0.25, 0.5, 0.75, 1, 1.25}));
  // g * 2 atan(|p| / f) in degrees, symmetric in p.
  for (double p : {0.0, 0.2, 3.5, -3.5, 40.0}) {
    for (int i = 0; i < 6; ++i) {
      const double want = a.values[static_cast<size_t>(i)] * 2.0 * std::atan(std::abs(p) / f) * 180.0 / M_PI;
      EXPECT_NEAR(a.Magnitude(i, p), want, 1e-12) << "p " << p << " action " << i;
    }
  }
  // Gain 1 at p = f tan(1 deg) px is a 2 deg vergence change; gain 0 holds.
  EXPECT_NEAR(a.Magnitude(4, f * std::tan(M_PI / 180.0)), 2.0, 1e-12);
  EXPECT_EQ(a.Magnitude(0, 30.0), 0.0);
  // One cycle can now answer an error of 3.5 deg with 3.5 deg (the paper's steps: 2 or 5).
  EXPECT_NEAR(a.Magnitude(4, f * std::tan(1.75 * M_PI / 180.0)), 3.5, 1e-12);
}

TEST(ActionSet, GainsOnThetaMScaleTheCalibratedTable) {
  // A Theta_m with an offset at small |p| (the drive's play), given unsorted.
  const std::vector<std::pair<double, double>> table{{10.0, 2.5}, {0.0, 0.0}, {0.4, 0.25}, {2.0, 0.6}};
  const ActionSet gain = ActionSet::Gains(620);
  const ActionSet a = WithActionMap(gain, "theta_m", table, "--action-map");
  EXPECT_EQ(a.name(), "gain");
  EXPECT_EQ(a.map_name(), "theta_m");
  EXPECT_EQ(a.values, gain.values);
  EXPECT_NE(a.Describe().find("Theta_m"), std::string::npos) << a.Describe();
  // g * Theta_m(|p|), Theta_m interpolated as the theta-m baseline does.
  const ThetaTablePolicy theta_m("theta-m", table);
  for (double p : {0.0, 0.2, 0.4, 1.3, -1.3, 7.0, 15.0}) {
    for (int i = 0; i < 6; ++i) {
      EXPECT_DOUBLE_EQ(a.Magnitude(i, p), a.values[static_cast<size_t>(i)] * theta_m.Lookup(p)) << p << " " << i;
    }
  }
  // By hand: proportional below the first point, linear between, last slope beyond.
  EXPECT_DOUBLE_EQ(a.Magnitude(4, 0.2), 0.125);
  EXPECT_DOUBLE_EQ(a.Magnitude(4, 1.3), 0.25 + 0.35 * 0.9 / 1.6);
  EXPECT_DOUBLE_EQ(a.Magnitude(2, -1.3), 0.5 * (0.25 + 0.35 * 0.9 / 1.6));
  EXPECT_DOUBLE_EQ(a.Magnitude(4, 15.0), 2.5 + 1.9 / 8.0 * 5.0);
  EXPECT_EQ(a.Magnitude(0, 7.0), 0.0);
  // Not the geometric map: Theta_m carries the offset 2 atan(|p|/f) cannot.
  EXPECT_GT(a.Magnitude(4, 0.4), 2 * gain.Magnitude(4, 0.4));
  LearningConfig c = LearningConfigForActions("gain", 620, "t");
  c.actions = a;
  EXPECT_NO_THROW(c.Validate("t"));
}

TEST(ActionSet, ActionMapByNameRefusesBadInput) {
  const std::vector<std::pair<double, double>> table{{0.0, 0.0}, {1.0, 0.3}};
  const ActionSet gain = ActionSet::Gains(620);
  EXPECT_EQ(WithActionMap(gain, "geometric", {}, "--action-map"), gain);
  auto refused = [](const std::function<void()>& f, const std::string& needle) {
    try {
      f();
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--action-map"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused([&] { WithActionMap(gain, "theta_s", table, "--action-map"); }, "'geometric' or 'theta_m', got 'theta_s'");
  refused([&] { WithActionMap(ActionSet::Paper(), "theta_m", table, "--action-map"); }, "gain action set");
  refused([&] { WithActionMap(gain, "theta_m", {}, "--action-map"); }, "at least one point");
  // An invalid table does not make a valid configuration.
  LearningConfig c = LearningConfigForActions("gain", 620, "t");
  c.actions = ActionSet::GainsOnThetaM({{0.0, 0.0}, {1.0, -0.3}});
  EXPECT_THROW(c.Validate("t"), InputError);
  c.actions.map_table = {{1.0, 0.3}, {0.0, 0.0}};  // unsorted
  EXPECT_THROW(c.Validate("t"), InputError);
}

TEST(ActionSet, ByNameAndItsQuantiser) {
  EXPECT_EQ(LearningConfigForActions("paper", 620, "t").actions, ActionSet::Paper());
  EXPECT_EQ(LearningConfigForActions("paper", 620, "t").quantizer.edges_px, PQuantizer::Default().edges_px);
  const LearningConfig g = LearningConfigForActions("gain", 620, "t");
  EXPECT_EQ(g.actions, ActionSet::Gains(620));
  EXPECT_EQ(g.quantizer.edges_px,
            (std::vector<double>{0, 0.25, 0.5, 0.75, 1.5, 2.5, 4, 6, 9, 13, 18, 25, 34, 46}));
  EXPECT_EQ(g.quantizer.Bin(0.3), 1);
  try {
    LearningConfigForActions("finer", 620, "--actions");
    ADD_FAILURE() << "accepted an unknown action set";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--actions"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'finer'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LearningConfigForActions("gain", 0, "t"), InputError);  // the map needs f > 0
}

TEST(LearningConfig, InvalidConfigurationsAreRejected) {
  LearningConfig c;
  c.max_cycles = 0;
  EXPECT_ANY_THROW(QTable{c});
  c = LearningConfig{};
  c.actions.values = {0.1, -1};
  EXPECT_ANY_THROW(QTable{c});
  c = LearningConfig{};
  c.actions = ActionSet::Gains(620);
  c.actions.values = {0, -0.5};
  EXPECT_ANY_THROW(QTable{c});
  c = LearningConfig{};
  c.quantizer.edges_px = {0, 2, 1};
  EXPECT_ANY_THROW(QTable{c});
}

}  // namespace
}  // namespace verge
