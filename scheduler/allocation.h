// The allocation problem of one scheduling frame (paper sections 1, 3, 6).
//
// A frame offers H cycle slots (one slot per perception-action cycle period).
// Task i has a utility curve U_i(k), k = 0..K_i, a weight w_i, optionally a
// required success rate and a deadline. An allocation picks k_i for every
// task to maximise  sum_i w_i U_i(k_i)  subject to  sum_i k_i <= H, meeting
// requirements where they can be met and saying which could not. Grants run
// one after another on the one schedulable resource (the host computer,
// paper section 3), so an allocation also fixes the order and start slot of
// each grant within the frame.
//
// Policies implement AllocationPolicy and are chosen by name (MakePolicy).
// Adding one is one class and one line in the table in policies.cpp. A
// policy decides HOW MANY cycles each task gets (Decide); one shared step,
// OrderGrants, then orders the grants so that as many deadlines as possible
// are met. The utility of an allocation, sum_i w_i U_i(k_i), does not depend
// on the order, so the step never changes it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace verge::sched {

struct TaskDemand {
  std::string name;
  // utility[k] and success[k] for k = 0..K (same size, K >= 0).
  std::vector<double> utility;
  std::vector<double> success;
  double weight = 1.0;
  std::optional<double> required_success;  // met iff success[k_i] >= this
  // The grant must end at or before this slot (relative to the window start);
  // -1: no deadline. Only the deadline-aware policy plans with it; all
  // policies report misses.
  int deadline_slot = -1;
  // Least k the task can be given (a running grant's cycles already under
  // way can only be shortened to this). Such a task is pinned first in order.
  int min_k = 0;
  bool pinned_first = false;

  int max_k() const { return static_cast<int>(utility.size()) - 1; }
  double weighted(int k) const { return weight * utility[static_cast<size_t>(k)]; }
  // The least k >= min_k with success[k] >= required_success; -1 if none
  // (or no requirement).
  int MinCyclesForRequirement() const;
};

struct AllocationProblem {
  int horizon_slots = 0;  // H
  std::vector<TaskDemand> tasks;
};

struct UnmetRequirement {
  int task = -1;
  std::string reason;  // "unreachable: ..." or "capacity: ..."
};

struct Allocation {
  std::vector<int> cycles;      // k_i, by task index
  std::vector<int> start_slot;  // start of task i's grant (window-relative); -1 if k_i = 0
  std::vector<int> order;       // task indices in the order their grants run
  double predicted_utility = 0.0;  // sum_i w_i U_i(k_i)
  std::vector<UnmetRequirement> unmet;
  std::vector<int> deadline_misses;  // tasks whose grant ends after its deadline slot
  int used_slots() const;
};

// Fills start slots, predicted utility, unmet requirements and deadline misses
// of `cycles` run in `order` (every task index once).
Allocation FinishAllocation(const AllocationProblem& p, std::vector<int> cycles, std::vector<int> order);
// Pinned tasks first, then the input order.
std::vector<int> InputOrder(const AllocationProblem& p);
// Pinned tasks first, then by deadline (earliest first, none last), stable.
std::vector<int> EarliestDeadlineOrder(const AllocationProblem& p);
// The order of a fixed allocation `cycles` that meets the most deadlines
// (Moore-Hodgson, 1968: the fewest late jobs on one resource). Pinned tasks
// first, in `preferred` order; then the grants with a deadline that can be
// met, earliest deadline first (EDF: their start slots follow); then those
// that cannot, by deadline; then every other task in `preferred` order.
// Schedule the deadline tasks by EDF; whenever one ends after its deadline,
// move the longest of those scheduled so far to the late ones. If some order
// meets every deadline, this is the EDF order. O(N log N).
std::vector<int> DeadlineOrder(const AllocationProblem& p, const std::vector<int>& cycles,
                               const std::vector<int>& preferred);
// The ordering step of every policy: `decided` with its cycles unchanged and
// its grants in DeadlineOrder (its own order breaking ties). Never more
// deadline misses than `decided`, the same predicted utility.
Allocation OrderGrants(const AllocationProblem& p, const Allocation& decided);

// Throws std::invalid_argument when the problem is malformed (sizes, NaNs,
// min_k > K, sum of min_k > H); the scheduler core validates its inputs before building one.
void CheckProblem(const AllocationProblem& p);

class AllocationPolicy {
 public:
  virtual ~AllocationPolicy() = default;
  virtual std::string name() const = 0;
  // The policy's own decision: k_i for every task, in the policy's order.
  // Precondition: CheckProblem(p) passes. Never exceeds H slots.
  virtual Allocation Decide(const AllocationProblem& p) const = 0;
  // What the scheduler runs: OrderGrants(p, Decide(p)).
  Allocation Allocate(const AllocationProblem& p) const { return OrderGrants(p, Decide(p)); }
};

// Names of the registered policies, in registration order.
std::vector<std::string> PolicyNames();
// One-line description of a registered policy.
std::string PolicySummary(const std::string& name);
// Throws InputError naming `where` on an unknown name, listing the known ones.
std::unique_ptr<AllocationPolicy> MakePolicy(const std::string& name, const std::string& where = "policy");

// The exact solver shared by the exact and deadline-aware policies: dynamic
// programming over the multiple-choice knapsack, tasks taken in `order`,
// maximising lexicographically (number of reachable requirements met,
// weighted utility). With `respect_deadlines` a task's grant may only end
// after its deadline slot if it gets no cycles (beyond its min_k). Cost
// O(N * H * K) time, O(N * H) bytes.
Allocation SolveExact(const AllocationProblem& p, const std::vector<int>& order, bool respect_deadlines);

// Greedy by marginal utility from `start` (size N, each >= min_k): one slot at
// a time to the task with the largest w_i (U_i(k+1) - U_i(k)) > 0.
Allocation SolveGreedy(const AllocationProblem& p, std::vector<int> start);

}  // namespace verge::sched
