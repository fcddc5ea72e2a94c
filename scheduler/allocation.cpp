#include "scheduler/allocation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace verge::sched {

int TaskDemand::MinCyclesForRequirement() const {
  if (!required_success) return -1;
  for (int k = min_k; k <= max_k(); ++k) {
    if (success[static_cast<size_t>(k)] >= *required_success) return k;
  }
  return -1;
}

int Allocation::used_slots() const { return std::accumulate(cycles.begin(), cycles.end(), 0); }

void CheckProblem(const AllocationProblem& p) {
  if (p.horizon_slots < 0) throw std::invalid_argument("allocation: negative horizon");
  int forced = 0;
  for (const auto& t : p.tasks) forced += t.min_k;
  if (forced > p.horizon_slots) throw std::invalid_argument("allocation: the tasks' min_k exceed the horizon");
  for (const auto& t : p.tasks) {
    if (t.utility.empty() || t.utility.size() != t.success.size())
      throw std::invalid_argument("allocation: task '" + t.name + "' has utility/success of different sizes");
    if (t.max_k() > 65535) throw std::invalid_argument("allocation: task '" + t.name + "' has K > 65535");
    if (t.min_k < 0 || t.min_k > t.max_k())
      throw std::invalid_argument("allocation: task '" + t.name + "' has min_k outside 0..K");
    if (!std::isfinite(t.weight)) throw std::invalid_argument("allocation: task '" + t.name + "' weight not finite");
    for (size_t k = 0; k < t.utility.size(); ++k) {
      if (!std::isfinite(t.utility[k]) || !std::isfinite(t.success[k]))
        throw std::invalid_argument("allocation: task '" + t.name + "' has a non-finite utility or success");
    }
  }
}

std::vector<int> InputOrder(const AllocationProblem& p) {
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(p.tasks.size()); ++i)
    if (p.tasks[static_cast<size_t>(i)].pinned_first) order.push_back(i);
  for (int i = 0; i < static_cast<int>(p.tasks.size()); ++i)
    if (!p.tasks[static_cast<size_t>(i)].pinned_first) order.push_back(i);
  return order;
}

std::vector<int> EarliestDeadlineOrder(const AllocationProblem& p) {
  std::vector<int> order = InputOrder(p);
  auto key = [&](int i) {
    const auto& t = p.tasks[static_cast<size_t>(i)];
    return std::make_pair(t.pinned_first ? 0 : 1, t.deadline_slot < 0 ? std::numeric_limits<int>::max() : t.deadline_slot);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  return order;
}

std::vector<int> DeadlineOrder(const AllocationProblem& p, const std::vector<int>& cycles,
                               const std::vector<int>& preferred) {
  const size_t n = p.tasks.size();
  std::vector<int> rank(n, 0);  // position in `preferred`: breaks ties
  for (size_t pos = 0; pos < preferred.size(); ++pos) rank[static_cast<size_t>(preferred[pos])] = static_cast<int>(pos);
  std::vector<int> order, jobs, rest;
  int slot = 0;  // the pinned grants run first, from slot 0
  for (int i : preferred) {
    const auto& t = p.tasks[static_cast<size_t>(i)];
    const int k = cycles[static_cast<size_t>(i)];
    if (t.pinned_first) {
      order.push_back(i);
      slot += k;
    } else if (k > 0 && t.deadline_slot >= 0) {
      jobs.push_back(i);
    } else {
      rest.push_back(i);
    }
  }
  auto earlier = [&](int a, int b) {
    const int da = p.tasks[static_cast<size_t>(a)].deadline_slot, db = p.tasks[static_cast<size_t>(b)].deadline_slot;
    return da != db ? da < db : rank[static_cast<size_t>(a)] < rank[static_cast<size_t>(b)];
  };
  std::sort(jobs.begin(), jobs.end(), earlier);
  std::vector<int> on_time, late;
  for (int j : jobs) {
    on_time.push_back(j);
    slot += cycles[static_cast<size_t>(j)];
    if (slot <= p.tasks[static_cast<size_t>(j)].deadline_slot) continue;
    // The longest grant so far goes late (ties: the later deadline): the
    // rest then end earliest, which is what keeps the most on time.
    auto longest = on_time.begin();
    for (auto it = on_time.begin(); it != on_time.end(); ++it)
      if (cycles[static_cast<size_t>(*it)] >= cycles[static_cast<size_t>(*longest)]) longest = it;
    slot -= cycles[static_cast<size_t>(*longest)];
    late.push_back(*longest);
    on_time.erase(longest);
  }
  std::sort(late.begin(), late.end(), earlier);
  order.insert(order.end(), on_time.begin(), on_time.end());
  order.insert(order.end(), late.begin(), late.end());
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

Allocation OrderGrants(const AllocationProblem& p, const Allocation& decided) {
  return FinishAllocation(p, decided.cycles, DeadlineOrder(p, decided.cycles, decided.order));
}

Allocation FinishAllocation(const AllocationProblem& p, std::vector<int> cycles, std::vector<int> order) {
  Allocation a;
  const size_t n = p.tasks.size();
  a.cycles = std::move(cycles);
  a.order = std::move(order);
  a.start_slot.assign(n, -1);
  int slot = 0;
  for (int i : a.order) {
    const auto& t = p.tasks[static_cast<size_t>(i)];
    const int k = a.cycles[static_cast<size_t>(i)];
    a.predicted_utility += t.weighted(k);
    if (k > 0) {
      a.start_slot[static_cast<size_t>(i)] = slot;
      slot += k;
      if (t.deadline_slot >= 0 && slot > t.deadline_slot) a.deadline_misses.push_back(i);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const auto& t = p.tasks[i];
    if (!t.required_success) continue;
    const int k = a.cycles[i];
    if (t.success[static_cast<size_t>(k)] >= *t.required_success) continue;
    const int need = t.MinCyclesForRequirement();
    UnmetRequirement u;
    u.task = static_cast<int>(i);
    if (need < 0) {
      u.reason = fmt::format("unreachable: required success {:.3f} > best r {:.3f} at k <= {}", *t.required_success,
                             *std::max_element(t.success.begin(), t.success.end()), t.max_k());
    } else {
      u.reason = fmt::format("capacity: needs k = {} for r >= {:.3f}, got k = {}", need, *t.required_success, k);
    }
    a.unmet.push_back(std::move(u));
  }
  return a;
}

Allocation SolveExact(const AllocationProblem& p, const std::vector<int>& order, bool respect_deadlines) {
  const int H = p.horizon_slots;
  const size_t n = p.tasks.size();
  const size_t width = static_cast<size_t>(H) + 1;
  constexpr double kNone = -std::numeric_limits<double>::infinity();

  // A met requirement is worth more than any utility difference, so the
  // optimum first meets as many reachable requirements as fit, then
  // maximises utility (one DP, no second pass).
  double span = 1.0;
  for (const auto& t : p.tasks) {
    double lo = t.weighted(t.min_k), hi = lo;
    for (int k = t.min_k; k <= t.max_k(); ++k) {
      lo = std::min(lo, t.weighted(k));
      hi = std::max(hi, t.weighted(k));
    }
    span += hi - lo;
  }
  const double bonus = 2.0 * span;

  // dp[j]: best value with exactly j slots used by the tasks taken so far.
  std::vector<double> dp(width, kNone), next(width);
  dp[0] = 0.0;
  std::vector<uint16_t> choice(n * width, 0);
  std::vector<double> value;
  for (size_t step = 0; step < order.size(); ++step) {
    const auto& t = p.tasks[static_cast<size_t>(order[step])];
    const int need = t.MinCyclesForRequirement();
    const int kmax = std::min(t.max_k(), H);
    value.assign(static_cast<size_t>(kmax) + 1, 0.0);
    for (int k = 0; k <= kmax; ++k) value[static_cast<size_t>(k)] = t.weighted(k) + (need >= 0 && k >= need ? bonus : 0.0);
    // With deadlines, a grant of k > min_k cycles may end at slot j only if
    // j <= deadline (the tasks run in `order`, so j is where it ends).
    const int jmax_late = (respect_deadlines && t.deadline_slot >= 0) ? std::min(H, t.deadline_slot) : H;
    std::fill(next.begin(), next.end(), kNone);
    uint16_t* ch = choice.data() + static_cast<size_t>(step) * width;
    for (int k = t.min_k; k <= kmax; ++k) {
      const double v = value[static_cast<size_t>(k)];
      const int jlim = (k > t.min_k) ? jmax_late : H;
      const double* src = dp.data();
      for (int j = k; j <= jlim; ++j) {
        const double cand = src[j - k] + v;
        if (cand > next[static_cast<size_t>(j)]) {
          next[static_cast<size_t>(j)] = cand;
          ch[j] = static_cast<uint16_t>(k);
        }
      }
    }
    dp.swap(next);
  }
  int best_j = 0;
  for (int j = 1; j <= H; ++j)
    if (dp[static_cast<size_t>(j)] > dp[static_cast<size_t>(best_j)]) best_j = j;
  std::vector<int> cycles(n, 0);
  int j = best_j;
  for (size_t step = order.size(); step-- > 0;) {
    const int k = choice[step * width + static_cast<size_t>(j)];
    cycles[static_cast<size_t>(order[step])] = k;
    j -= k;
  }
  return FinishAllocation(p, std::move(cycles), order);
}

Allocation SolveGreedy(const AllocationProblem& p, std::vector<int> k) {
  int left = p.horizon_slots - std::accumulate(k.begin(), k.end(), 0);
  using Item = std::pair<double, int>;  // (marginal gain, -task) : ties go to the earlier task
  std::priority_queue<Item> heap;
  auto push = [&](int i) {
    const auto& t = p.tasks[static_cast<size_t>(i)];
    const int ki = k[static_cast<size_t>(i)];
    if (ki < t.max_k()) heap.emplace(t.weighted(ki + 1) - t.weighted(ki), -i);
  };
  for (int i = 0; i < static_cast<int>(p.tasks.size()); ++i) push(i);
  while (left > 0 && !heap.empty()) {
    const auto [gain, neg_i] = heap.top();
    heap.pop();
    if (!(gain > 0.0)) break;
    ++k[static_cast<size_t>(-neg_i)];
    --left;
    push(-neg_i);
  }
  return FinishAllocation(p, std::move(k), InputOrder(p));
}

}  // namespace verge::sched
