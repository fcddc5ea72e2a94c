// Random allocation problems for the scheduler tests and benchmark.
#pragma once

#include <algorithm>
#include <random>

#include "scheduler/allocation.h"

namespace verge::sched::testing {

enum class Shape { kAny, kConcave };

// A task with K cycles: success rises with k (random increments; concave if
// asked: decreasing increments), utility = success.
inline TaskDemand RandomTask(std::mt19937_64& rng, int K, Shape shape) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> inc(static_cast<size_t>(K));
  for (auto& x : inc) x = u(rng) * (u(rng) < 0.2 ? 0.0 : 1.0);
  if (shape == Shape::kConcave) std::sort(inc.begin(), inc.end(), std::greater<>());
  double total = 0;
  for (double x : inc) total += x;
  const double scale = total > 0 ? (0.5 + 0.5 * u(rng)) / total : 0.0;
  TaskDemand t;
  t.utility.push_back(0.0);
  for (double x : inc) t.utility.push_back(t.utility.back() + x * scale);
  t.success = t.utility;
  t.weight = 0.5 + 1.5 * u(rng);
  return t;
}

}  // namespace verge::sched::testing
