// Helpers of the DDS tests: a domain id of this test process, sample makers,
// and bounded waits.
#pragma once

#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "common/clock.h"
#include "dds/topics.h"

namespace verge::dds::testing {

// Each ctest case is its own process: a domain from its pid keeps concurrent
// tests apart (1..230; domains above 232 have no valid UDP ports).
inline int TestDomain() { return 1 + static_cast<int>(::getpid() % 230); }
// A task name no other test process uses, so that a rare domain collision
// cannot mix samples into the counts.
inline std::string TestTask(const std::string& base = "task") {
  return base + "-" + std::to_string(::getpid());
}

// Polls `done` every millisecond until it holds or `timeout_s` passed.
inline bool WaitUntil(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return done();
}

inline msg::PerformanceProfile MakeProfile(const std::string& task, const std::string& policy,
                                           const std::string& condition, int k_max) {
  msg::PerformanceProfile p;
  p.task(task);
  p.policy(policy);
  p.condition(condition);
  p.serving(policy == "specialised");
  p.computed_at_unix_s(UnixTimeNow());
  for (int k = 1; k <= k_max; ++k) {
    msg::BudgetStats b;
    b.k(static_cast<uint16_t>(k));
    b.success_rate(1.0 - 1.0 / (k + 1));
    b.success_ci_low(b.success_rate() - 0.05);
    b.success_ci_high(std::min(1.0, b.success_rate() + 0.05));
    b.sigma_c(2.0 / k);
    b.sigma_c_ci_low(1.5 / k);
    b.sigma_c_ci_high(2.5 / k);
    b.accuracy_hist_min_col(-2);
    b.accuracy_hist({1, 5, 20, 5, 1});
    b.cycle_mean_s(0.9);
    b.cycle_p50_s(0.85);
    b.cycle_p90_s(1.3);
    b.cycle_max_s(1.74);
    b.dropped_fraction(0.1);
    b.trials(100);
    p.budgets().push_back(b);
  }
  return p;
}

inline msg::CycleGrant MakeGrant(const std::string& task, uint64_t seq, uint32_t revision = 0, int cycles = 3) {
  msg::CycleGrant g;
  g.id().epoch(1000);
  g.id().seq(seq);
  g.revision(revision);
  g.task(task);
  g.cycles(static_cast<uint16_t>(cycles));
  const double now = UnixTimeNow();
  g.start_unix_s(now + 0.1);
  g.period_s(0.7);
  g.deadline_unix_s(now + 0.1 + 0.7 * cycles);
  g.issued_at_unix_s(now);
  return g;
}

inline msg::CycleRequest MakeRequest(const std::string& task) {
  msg::CycleRequest r;
  r.task(task);
  r.wanted_cycles(3);
  r.min_cycles(1);
  r.max_cycles(5);
  r.required_success_rate(0.8);
  r.weight(1.0);
  r.deadline_unix_s(0.0);
  r.sent_at_unix_s(UnixTimeNow());
  return r;
}

inline msg::TaskOutcome MakeOutcome(const std::string& task, uint64_t seq) {
  msg::TaskOutcome o;
  o.grant_id().epoch(1000);
  o.grant_id().seq(seq);
  o.task(task);
  o.cycles_executed(3);
  o.success(true);
  o.final_p_px(0.5);
  o.utility(0.9);
  o.finished_at_unix_s(UnixTimeNow());
  return o;
}

inline msg::VergenceTelemetry MakeTelemetry(const std::string& task) {
  msg::VergenceTelemetry t;
  t.task(task);
  t.p_col(3);
  t.p2_col(4);
  t.p_px(25.0);
  t.action_deg(1.0);
  t.vergence_deg(10.0);
  t.cycle_duration_s(0.8);
  t.drive_state(msg::DRIVE_IDLE);
  t.t_unix_s(UnixTimeNow());
  return t;
}

}  // namespace verge::dds::testing
