// A task process for the liveliness test: joins the domain, publishes one
// performance profile, prints "ready" and waits until it is killed (or until
// 30 s passed, so that a forgotten peer never lingers).
//   dds_test_peer DOMAIN TASK
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "common/clock.h"
#include "dds/endpoint.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: dds_test_peer DOMAIN TASK\n");
    return 2;
  }
  using namespace verge::dds;
  ParticipantOptions options;
  options.domain_id = std::atoi(argv[1]);
  options.name = std::string("peer-") + argv[2];
  Participant participant(options);
  Writer<msg::PerformanceProfile> writer(participant);
  msg::PerformanceProfile profile;
  profile.task(argv[2]);
  profile.policy("specialised");
  profile.serving(true);
  profile.computed_at_unix_s(verge::UnixTimeNow());
  profile.column_px(8.0);
  msg::BudgetStats budget;
  budget.k(1);
  budget.success_rate(0.5);
  budget.success_ci_low(0.4);
  budget.success_ci_high(0.6);
  budget.accuracy_bin_cols(1.0);
  profile.budgets().push_back(budget);
  if (!writer.Write(profile)) return 1;
  std::printf("ready\n");
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::seconds(30));
  return 0;
}
