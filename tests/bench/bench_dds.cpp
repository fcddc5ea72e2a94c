// DDS figures (docs/BENCHMARKS.md): round trip of a small reliable
// message between two participants of one process on the loopback profile,
// and the one-way latency of a 0.5 MB StereoFrame (loaned, data-sharing).
//   build/bin/verge_bench --benchmark_filter=Dds
// Each benchmark uses its own domain (from the pid) and reports p50/p99.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "common/clock.h"
#include "dds/endpoint.h"
#include "support/test_domain.h"

namespace {

using namespace verge::dds;
using SteadyClock = std::chrono::steady_clock;

// The test domain of this process (tests/support), and the next ones.
int BenchDomain(int offset) { return 1 + (verge::testing::TestDomain() - 1 + offset) % 230; }

ParticipantOptions Options(const char* name, int domain) {
  if (!std::getenv("SKIP_DEFAULT_XML_FILE")) setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  ParticipantOptions options;
  options.domain_id = domain;
  options.name = name;
  return options;
}

void Report(benchmark::State& state, std::vector<double>& samples_us) {
  if (samples_us.empty()) return;
  std::sort(samples_us.begin(), samples_us.end());
  state.counters["p50_us"] = samples_us[samples_us.size() / 2];
  state.counters["p99_us"] = samples_us[std::min(samples_us.size() - 1, samples_us.size() * 99 / 100)];
  state.counters["max_us"] = samples_us.back();
}

// A grant goes scheduler -> component, the component answers with an outcome
// (both reliable, keep-all): the round trip of the scheduler's conversation.
void BM_DdsGrantOutcomeRoundTrip(benchmark::State& state) {
  const int domain = BenchDomain(0);
  Participant scheduler(Options("bench-scheduler", domain));
  Participant component(Options("bench-component", domain));
  Writer<msg::TaskOutcome> outcome_writer(component);
  Reader<msg::CycleGrant> grant_reader(component, {.on_sample = [&](const msg::CycleGrant& g, const SampleMeta&) {
    msg::TaskOutcome o;
    o.grant_id(g.id());
    o.task(g.task());
    o.finished_at_unix_s(verge::UnixTimeNow());
    outcome_writer.Write(o);
  }});
  std::mutex mutex;
  std::condition_variable cv;
  uint64_t answered = 0;
  Reader<msg::TaskOutcome> outcome_reader(scheduler, {.on_sample = [&](const msg::TaskOutcome& o, const SampleMeta&) {
    std::lock_guard lock(mutex);
    answered = o.grant_id().seq();
    cv.notify_all();
  }});
  Writer<msg::CycleGrant> grant_writer(scheduler);
  if (!grant_writer.WaitForReaders(1, 10) || !outcome_writer.WaitForReaders(1, 10)) {
    state.SkipWithError("no match");
    return;
  }
  std::vector<double> samples_us;
  uint64_t seq = 0;
  for (auto _ : state) {
    msg::CycleGrant g;
    g.id().epoch(1);
    g.id().seq(++seq);
    g.task("bench");
    g.cycles(1);
    g.period_s(0.7);
    const double now = verge::UnixTimeNow();
    g.start_unix_s(now);
    g.issued_at_unix_s(now);
    const auto t0 = SteadyClock::now();
    grant_writer.Write(g);
    std::unique_lock lock(mutex);
    if (!cv.wait_for(lock, std::chrono::seconds(2), [&] { return answered == seq; })) {
      state.SkipWithError("round trip timed out");
      return;
    }
    samples_us.push_back(std::chrono::duration<double, std::micro>(SteadyClock::now() - t0).count());
  }
  Report(state, samples_us);
}
BENCHMARK(BM_DdsGrantOutcomeRoundTrip)->Iterations(2000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// One StereoFrame written with a loaned sample (filling 0.5 MB included), to
// the reader's callback. Frames are sent one at a time, so the figure is
// latency, not throughput.
void BM_DdsStereoFrameLatency(benchmark::State& state) {
  const int domain = BenchDomain(1);
  Participant head(Options("bench-head", domain));
  Participant component(Options("bench-component", domain));
  std::mutex mutex;
  std::condition_variable cv;
  uint64_t received = 0;
  SteadyClock::time_point received_at;
  // Alike the outcome round trip above on purpose: each benchmark's timed exchange in full.
  Reader<msg::StereoFrame> reader(component, {.on_sample = [&](const msg::StereoFrame& f, const SampleMeta&) {
    std::lock_guard lock(mutex);
    received = f.sequence_number();
    received_at = SteadyClock::now();
    cv.notify_all();
  }});
  Writer<msg::StereoFrame> writer(head);
  if (!writer.WaitForReaders(1, 10) || !reader.WaitForWriters(1, 10)) {
    state.SkipWithError("no match");
    return;
  }
  std::vector<double> samples_us;
  uint64_t seq = 0;
  for (auto _ : state) {
    ++seq;
    const auto t0 = SteadyClock::now();
    writer.WriteLoaned([&](msg::StereoFrame& f) {
      const double now = verge::UnixTimeNow();
      f.sequence_number(seq);
      f.left_exposure_unix_s(now);
      f.right_exposure_unix_s(now);
      f.width(msg::kFrameWidth);
      f.height(msg::kFrameHeight);
      std::fill(f.left().begin(), f.left().end(), static_cast<uint8_t>(seq));
      std::fill(f.right().begin(), f.right().end(), static_cast<uint8_t>(seq + 1));
    });
    std::unique_lock lock(mutex);
    if (!cv.wait_for(lock, std::chrono::milliseconds(500), [&] { return received == seq; })) {
      continue;  // best effort: a lost frame counts as no sample
    }
    samples_us.push_back(std::chrono::duration<double, std::micro>(received_at - t0).count());
  }
  state.counters["lost"] = static_cast<double>(state.iterations() - samples_us.size());
  Report(state, samples_us);
}
BENCHMARK(BM_DdsStereoFrameLatency)->Iterations(300)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
