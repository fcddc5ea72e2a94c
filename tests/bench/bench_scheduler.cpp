// Decision latency of the allocation policies: the exact policy
// must decide a frame within 50 us for 20 tasks, K = 10, H = 100, and within
// 10 ms for 200 tasks, K = 20, H = 1000. Figures: docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <random>

#include "scheduler/allocation.h"
#include "scheduler/random_problems.h"

namespace {

verge::sched::AllocationProblem Problem(int n, int K, int H) {
  std::mt19937_64 rng(42);
  verge::sched::AllocationProblem p;
  p.horizon_slots = H;
  for (int i = 0; i < n; ++i) {
    auto t = verge::sched::testing::RandomTask(rng, K, verge::sched::testing::Shape::kAny);
    t.name = "t" + std::to_string(i);
    if (i % 4 == 0) t.required_success = 0.3;
    p.tasks.push_back(std::move(t));
  }
  return p;
}

void BM_Policy(benchmark::State& state, const char* policy) {
  const auto p = Problem(int(state.range(0)), int(state.range(1)), int(state.range(2)));
  const auto pol = verge::sched::MakePolicy(policy);
  for (auto _ : state) benchmark::DoNotOptimize(pol->Allocate(p));
  state.SetLabel(std::string(policy) + " N/K/H");
}

}  // namespace

BENCHMARK_CAPTURE(BM_Policy, exact, "exact")->Args({20, 10, 100})->Args({200, 20, 1000})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Policy, deadline, "deadline")->Args({20, 10, 100})->Args({200, 20, 1000})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Policy, greedy, "greedy")->Args({20, 10, 100})->Args({200, 20, 1000})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Policy, requirement_first, "requirement_first")->Args({20, 10, 100})->Args({200, 20, 1000})->Unit(benchmark::kMicrosecond);
