// Allocation policies: exact == brute force, the greedy gap, requirements.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "common/error.h"
#include "scheduler/allocation.h"
#include "scheduler/random_problems.h"

namespace verge::sched {
namespace {

using testing::RandomTask;
using testing::Shape;

struct Best {
  int met = -1;
  double utility = -std::numeric_limits<double>::infinity();
};

// Enumerates every k vector; lexicographic (reachable requirements met, utility).
Best BruteForce(const AllocationProblem& p, bool respect_deadlines) {
  const size_t n = p.tasks.size();
  const std::vector<int> order = respect_deadlines ? EarliestDeadlineOrder(p) : InputOrder(p);
  std::vector<int> k(n);
  for (size_t i = 0; i < n; ++i) k[i] = p.tasks[i].min_k;
  Best best;
  while (true) {
    int used = 0;
    for (int x : k) used += x;
    bool ok = used <= p.horizon_slots;
    if (ok && respect_deadlines) {
      int slot = 0;
      for (int i : order) {
        const auto& t = p.tasks[static_cast<size_t>(i)];
        slot += k[static_cast<size_t>(i)];
        if (k[static_cast<size_t>(i)] > t.min_k && t.deadline_slot >= 0 && slot > t.deadline_slot) ok = false;
      }
    }
    if (ok) {
      int met = 0;
      double u = 0;
      for (size_t i = 0; i < n; ++i) {
        const auto& t = p.tasks[i];
        u += t.weighted(k[i]);
        if (t.required_success && t.MinCyclesForRequirement() >= 0 &&
            t.success[static_cast<size_t>(k[i])] >= *t.required_success)
          ++met;
      }
      if (met > best.met || (met == best.met && u > best.utility)) best = {met, u};
    }
    size_t i = 0;
    while (i < n && ++k[i] > p.tasks[i].max_k()) {
      k[i] = p.tasks[i].min_k;
      ++i;
    }
    if (i == n) break;
  }
  return best;
}

TaskDemand Demand(const std::string& name, std::vector<double> curve) {
  TaskDemand t;
  t.name = name;
  t.utility = curve;
  t.success = std::move(curve);
  return t;
}

int CountMet(const AllocationProblem& p, const Allocation& a) {
  int met = 0;
  for (size_t i = 0; i < p.tasks.size(); ++i) {
    const auto& t = p.tasks[i];
    if (t.required_success && t.success[static_cast<size_t>(a.cycles[i])] >= *t.required_success) ++met;
  }
  return met;
}

AllocationProblem RandomSmallProblem(std::mt19937_64& rng, Shape shape, bool extras) {
  std::uniform_int_distribution<int> n_dist(1, 4), k_dist(0, 4), h_dist(0, 10);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  AllocationProblem p;
  p.horizon_slots = h_dist(rng);
  const int n = n_dist(rng);
  for (int i = 0; i < n; ++i) {
    TaskDemand t = RandomTask(rng, k_dist(rng), shape);
    t.name = "t" + std::to_string(i);
    if (extras) {
      if (u(rng) < 0.4) t.required_success = u(rng) * 0.8;
      if (u(rng) < 0.4) t.deadline_slot = std::uniform_int_distribution<int>(0, 8)(rng);
      if (i == 0 && u(rng) < 0.2 && t.max_k() > 0 && p.horizon_slots > 0) {
        t.min_k = 1;
        t.pinned_first = true;
      }
    }
    p.tasks.push_back(std::move(t));
  }
  return p;
}

TEST(ExactPolicy, EqualsBruteForceOn1000RandomSmallInstances) {
  std::mt19937_64 rng(7);
  auto exact = MakePolicy("exact");
  auto deadline = MakePolicy("deadline");
  for (int trial = 0; trial < 1000; ++trial) {
    const AllocationProblem p = RandomSmallProblem(rng, Shape::kAny, true);
    CheckProblem(p);
    for (bool dl : {false, true}) {
      const Allocation a = (dl ? deadline : exact)->Allocate(p);
      const Best b = BruteForce(p, dl);
      ASSERT_LE(a.used_slots(), p.horizon_slots) << "trial " << trial;
      ASSERT_NEAR(a.predicted_utility, b.utility, 1e-9) << "trial " << trial << " deadlines " << dl;
      int reachable_met = 0;
      for (size_t i = 0; i < p.tasks.size(); ++i) {
        const auto& t = p.tasks[i];
        if (t.required_success && t.MinCyclesForRequirement() >= 0 &&
            t.success[static_cast<size_t>(a.cycles[i])] >= *t.required_success)
          ++reachable_met;
      }
      ASSERT_EQ(reachable_met, b.met) << "trial " << trial;
      if (dl) {
        for (int i : a.deadline_misses) ASSERT_EQ(a.cycles[static_cast<size_t>(i)], p.tasks[static_cast<size_t>(i)].min_k);
      }
    }
  }
}

TEST(GreedyPolicy, GapMeasuredOnRandomAndZeroOnConcave) {
  std::mt19937_64 rng(11);
  auto exact = MakePolicy("exact");
  auto greedy = MakePolicy("greedy");
  double gap_sum = 0, gap_max = 0;
  int gap_count = 0;
  const int kTrials = 1000;
  for (int trial = 0; trial < kTrials; ++trial) {
    const AllocationProblem p = RandomSmallProblem(rng, Shape::kAny, false);
    const double e = exact->Allocate(p).predicted_utility;
    const double g = greedy->Allocate(p).predicted_utility;
    ASSERT_LE(g, e + 1e-9);
    const double rel = e > 0 ? (e - g) / e : 0.0;
    gap_sum += rel;
    gap_max = std::max(gap_max, rel);
    if (rel > 1e-9) ++gap_count;
  }
  std::cout << "greedy gap on " << kTrials << " random instances: mean " << 100 * gap_sum / kTrials << " %, max "
            << 100 * gap_max << " %, instances with a gap " << gap_count << "\n";
  ::testing::Test::RecordProperty("greedy_gap_mean_percent", std::to_string(100 * gap_sum / kTrials));
  ::testing::Test::RecordProperty("greedy_gap_max_percent", std::to_string(100 * gap_max));
  EXPECT_GT(gap_count, 0) << "random non-concave curves should show a gap";

  double concave_max = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const AllocationProblem p = RandomSmallProblem(rng, Shape::kConcave, false);
    const double e = exact->Allocate(p).predicted_utility;
    const double g = greedy->Allocate(p).predicted_utility;
    concave_max = std::max(concave_max, e - g);
  }
  std::cout << "greedy gap on " << kTrials << " concave instances: max " << concave_max << "\n";
  EXPECT_LT(concave_max, 1e-9);
}

TEST(RequirementFirstPolicy, MeetsEveryRequirementWhenFeasible) {
  std::mt19937_64 rng(13);
  auto rf = MakePolicy("requirement_first");
  auto exact = MakePolicy("exact");
  int feasible_cases = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    AllocationProblem p = RandomSmallProblem(rng, Shape::kAny, true);
    int need_total = 0, required = 0;
    bool reachable = true;
    for (auto& t : p.tasks) {
      need_total += t.min_k;
      if (!t.required_success) continue;
      ++required;
      const int need = t.MinCyclesForRequirement();
      if (need < 0) reachable = false;
      else need_total += need - t.min_k;
    }
    const Allocation a = rf->Allocate(p);
    ASSERT_LE(a.used_slots(), p.horizon_slots);
    if (!reachable || need_total > p.horizon_slots) {
      EXPECT_FALSE(a.unmet.empty() && !reachable) << "an unreachable requirement must be reported";
      continue;
    }
    ++feasible_cases;
    EXPECT_TRUE(a.unmet.empty()) << "trial " << trial;
    EXPECT_EQ(CountMet(p, a), required);
    EXPECT_TRUE(exact->Allocate(p).unmet.empty()) << "trial " << trial;
  }
  EXPECT_GT(feasible_cases, 300);
}

TEST(Allocation, ReportsWhichRequirementsCannotBeMet) {
  AllocationProblem p;
  p.horizon_slots = 3;
  TaskDemand a = Demand("a", {0, .5, .7, .8});
  a.required_success = 0.75;
  TaskDemand b = Demand("b", {0, .3, .6, .9});
  b.required_success = 0.95;
  p.tasks = {a, b};
  for (const auto& name : PolicyNames()) {
    const Allocation x = MakePolicy(name)->Allocate(p);
    bool saw_b = false;
    for (const auto& u : x.unmet) {
      if (u.task == 1) {
        saw_b = true;
        EXPECT_NE(u.reason.find("unreachable"), std::string::npos) << u.reason;
      }
    }
    EXPECT_TRUE(saw_b) << name;
  }
  const Allocation e = MakePolicy("exact")->Allocate(p);
  EXPECT_EQ(e.cycles[0], 3);  // a's requirement fits, b's cannot be met at all
}

// Calls check(name, policy, problem) on `trials` random small problems (with
// requirements, deadlines and running grants) for every registered policy.
template <typename Check>
void ForEveryPolicyOnRandomProblems(uint64_t seed, int trials, Check check) {
  std::mt19937_64 rng(seed);
  for (const auto& name : PolicyNames()) {
    auto pol = MakePolicy(name);
    for (int trial = 0; trial < trials; ++trial) check(name, *pol, RandomSmallProblem(rng, Shape::kAny, true));
  }
}

TEST(Allocation, NoPolicyExceedsTheHorizon) {
  ForEveryPolicyOnRandomProblems(17, 300, [](const std::string& name, const AllocationPolicy& pol,
                                             const AllocationProblem& p) {
    const Allocation a = pol.Allocate(p);
    ASSERT_LE(a.used_slots(), p.horizon_slots) << name;
    for (size_t i = 0; i < p.tasks.size(); ++i) {
      ASSERT_GE(a.cycles[i], p.tasks[i].min_k) << name;
      ASSERT_LE(a.cycles[i], p.tasks[i].max_k()) << name;
    }
  });
}

TEST(DeadlinePolicy, RunsEarliestDeadlineFirstAndMeetsDeadlines) {
  AllocationProblem p;
  p.horizon_slots = 6;
  TaskDemand late = Demand("late", {0, .4, .6, .7});
  TaskDemand soon = Demand("soon", {0, .5, .8, .9});
  soon.deadline_slot = 2;
  p.tasks = {late, soon};
  const Allocation exact = MakePolicy("exact")->Allocate(p);
  EXPECT_EQ(exact.cycles[1], 3);                          // 3 cycles cannot end by slot 2 in any order
  EXPECT_EQ(exact.deadline_misses, std::vector<int>{1});
  const Allocation d = MakePolicy("deadline")->Allocate(p);
  EXPECT_TRUE(d.deadline_misses.empty());
  EXPECT_EQ(d.order.front(), 1);
  EXPECT_EQ(d.cycles[1], 2);
  EXPECT_EQ(d.start_slot[0], 2);
}

// The fewest deadline misses of `cycles` over every order with the pinned tasks first.
size_t FewestMisses(const AllocationProblem& p, const std::vector<int>& cycles) {
  std::vector<int> pinned, free;
  for (int i = 0; i < static_cast<int>(p.tasks.size()); ++i)
    (p.tasks[static_cast<size_t>(i)].pinned_first ? pinned : free).push_back(i);
  size_t best = p.tasks.size() + 1;
  std::sort(free.begin(), free.end());
  do {
    std::vector<int> order = pinned;
    order.insert(order.end(), free.begin(), free.end());
    best = std::min(best, FinishAllocation(p, cycles, order).deadline_misses.size());
  } while (std::next_permutation(free.begin(), free.end()));
  return best;
}

TEST(OrderGrants, MeetsTheMostDeadlinesOfAFixedAllocation) {
  std::mt19937_64 rng(23);
  int instances_with_misses = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    AllocationProblem p = RandomSmallProblem(rng, Shape::kAny, true);
    // Tight deadlines, so that not every order meets them all.
    for (auto& t : p.tasks)
      if (t.deadline_slot >= 0) t.deadline_slot = std::uniform_int_distribution<int>(0, 5)(rng);
    // Any allocation that fits: random cycles within min_k..K, trimmed to H.
    std::vector<int> cycles(p.tasks.size());
    int left = p.horizon_slots;
    for (size_t i = 0; i < p.tasks.size(); ++i) left -= (cycles[i] = p.tasks[i].min_k);
    for (size_t i = 0; i < p.tasks.size(); ++i) {
      const int add = std::min(left, std::uniform_int_distribution<int>(0, p.tasks[i].max_k() - cycles[i])(rng));
      cycles[i] += add;
      left -= add;
    }
    const Allocation decided = FinishAllocation(p, cycles, InputOrder(p));
    const Allocation ordered = OrderGrants(p, decided);
    ASSERT_EQ(ordered.cycles, cycles) << "trial " << trial;
    ASSERT_NEAR(ordered.predicted_utility, decided.predicted_utility, 1e-12) << "trial " << trial;
    for (size_t pos = 0; pos < ordered.order.size(); ++pos) {  // pinned grants still run first
      if (p.tasks[static_cast<size_t>(ordered.order[pos])].pinned_first) {
        ASSERT_EQ(pos, 0u) << "trial " << trial;
      }
    }
    ASSERT_EQ(ordered.deadline_misses.size(), FewestMisses(p, cycles)) << "trial " << trial;
    if (FewestMisses(p, cycles) > 0) ++instances_with_misses;
  }
  EXPECT_GT(instances_with_misses, 100);  // the instances include ones where not every deadline can be met
}

TEST(OrderGrants, EveryPolicyKeepsItsCyclesAndUtilityAndMissesNoMoreDeadlines) {
  ForEveryPolicyOnRandomProblems(29, 500, [](const std::string& name, const AllocationPolicy& pol,
                                             const AllocationProblem& p) {
    const Allocation decided = pol.Decide(p);
    const Allocation a = pol.Allocate(p);
    ASSERT_EQ(a.cycles, decided.cycles) << name;
    ASSERT_NEAR(a.predicted_utility, decided.predicted_utility, 1e-12) << name;
    ASSERT_LE(a.deadline_misses.size(), decided.deadline_misses.size()) << name;
    ASSERT_EQ(a.deadline_misses.size(), FewestMisses(p, a.cycles)) << name;
  });
}

// Alike common/test_yaml_util.cpp's cases on purpose: the thrown InputError's message, read in the catch.
TEST(PolicyRegistry, UnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    MakePolicy("fastest", "exp.yaml: policies[2]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exp.yaml: policies[2]"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("requirement_first"), std::string::npos);
  }
  EXPECT_EQ(PolicyNames().size(), 5u);
}

}  // namespace
}  // namespace verge::sched
