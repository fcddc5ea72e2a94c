// The allocation policies and their registry. To add a policy: write a class
// deriving from AllocationPolicy (its Decide says how many cycles each task
// gets; AllocationPolicy::Allocate orders the grants) and add one line to
// kPolicies below.
#include <algorithm>
#include <numeric>

#include "common/error.h"
#include "scheduler/allocation.h"

namespace verge::sched {
namespace {

// Exact: the multiple-choice knapsack by dynamic programming.
class ExactPolicy final : public AllocationPolicy {
 public:
  std::string name() const override { return "exact"; }
  Allocation Decide(const AllocationProblem& p) const override { return SolveExact(p, InputOrder(p), false); }
};

// Greedy by marginal utility; optimal when every curve is concave.
class GreedyPolicy final : public AllocationPolicy {
 public:
  std::string name() const override { return "greedy"; }
  Allocation Decide(const AllocationProblem& p) const override {
    std::vector<int> start;
    for (const auto& t : p.tasks) start.push_back(t.min_k);
    return SolveGreedy(p, std::move(start));
  }
};

// Equal share: H / N slots each (water-filling past tasks that need fewer).
class EqualSharePolicy final : public AllocationPolicy {
 public:
  std::string name() const override { return "equal_share"; }
  Allocation Decide(const AllocationProblem& p) const override {
    const size_t n = p.tasks.size();
    std::vector<int> k(n);
    int left = p.horizon_slots;
    // Alike RequirementFirstPolicy's start on purpose, but not the same: here a
    // task's min_k only as far as slots are left, there every min_k.
    for (size_t i = 0; i < n; ++i) {
      k[i] = std::min(p.tasks[i].min_k, std::max(left, 0));
      left -= k[i];
    }
    while (left > 0) {
      std::vector<size_t> open;
      for (size_t i = 0; i < n; ++i)
        if (k[i] < p.tasks[i].max_k()) open.push_back(i);
      if (open.empty()) break;
      const int share = std::max(1, left / static_cast<int>(open.size()));
      for (size_t i : open) {
        const int add = std::min({share, p.tasks[i].max_k() - k[i], left});
        k[i] += add;
        left -= add;
        if (left == 0) break;
      }
    }
    return FinishAllocation(p, std::move(k), InputOrder(p));
  }
};

// Requirement-first: the least k meeting each required success rate (the
// cheapest requirements first, so that as many as fit are met), then the
// remaining slots by marginal utility.
class RequirementFirstPolicy final : public AllocationPolicy {
 public:
  std::string name() const override { return "requirement_first"; }
  Allocation Decide(const AllocationProblem& p) const override {
    const size_t n = p.tasks.size();
    std::vector<int> k(n);
    int left = p.horizon_slots;
    // Every min_k, whatever is left (EqualSharePolicy's start is clamped).
    for (size_t i = 0; i < n; ++i) {
      k[i] = p.tasks[i].min_k;
      left -= k[i];
    }
    std::vector<std::pair<int, size_t>> needs;  // (extra slots, task)
    for (size_t i = 0; i < n; ++i) {
      const int need = p.tasks[i].MinCyclesForRequirement();
      if (need >= 0) needs.emplace_back(need - k[i], i);
    }
    std::stable_sort(needs.begin(), needs.end());
    for (const auto& [extra, i] : needs) {
      if (extra > left) break;
      k[i] += extra;
      left -= extra;
    }
    return SolveGreedy(p, std::move(k));
  }
};

// Deadline-aware: grants run earliest deadline first, and the exact DP plans
// k_i so that every grant with cycles ends by its deadline.
class DeadlinePolicy final : public AllocationPolicy {
 public:
  std::string name() const override { return "deadline"; }
  Allocation Decide(const AllocationProblem& p) const override {
    return SolveExact(p, EarliestDeadlineOrder(p), true);
  }
};

struct PolicyEntry {
  const char* name;
  const char* summary;
  std::unique_ptr<AllocationPolicy> (*make)();
};

template <typename P>
std::unique_ptr<AllocationPolicy> Make() {
  return std::make_unique<P>();
}

const PolicyEntry kPolicies[] = {
    {"exact", "dynamic programming over the multiple-choice knapsack (optimal)", &Make<ExactPolicy>},
    {"greedy", "one slot at a time to the largest marginal utility", &Make<GreedyPolicy>},
    {"equal_share", "H / N slots to every task", &Make<EqualSharePolicy>},
    {"requirement_first", "least k meeting each requirement, then marginal utility", &Make<RequirementFirstPolicy>},
    {"deadline", "earliest deadline first; exact DP with every grant ending by its deadline", &Make<DeadlinePolicy>},
};

}  // namespace

std::vector<std::string> PolicyNames() {
  std::vector<std::string> names;
  for (const auto& e : kPolicies) names.emplace_back(e.name);
  return names;
}

std::string PolicySummary(const std::string& name) {
  for (const auto& e : kPolicies)
    if (name == e.name) return e.summary;
  return "";
}

std::unique_ptr<AllocationPolicy> MakePolicy(const std::string& name, const std::string& where) {
  for (const auto& e : kPolicies)
    if (name == e.name) return e.make();
  std::string known;
  for (const auto& e : kPolicies) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw InputError(where, "unknown policy '" + name + "' (known: " + known + ")");
}

}  // namespace verge::sched
