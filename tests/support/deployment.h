// What the multi-process deployment tests (tests/scheduler_process,
// tests/reliability) set up and check alike: a fresh directory per test, the
// scheduler's configuration, and the SIGKILL of an anytime task noticed by
// the scheduler's liveliness lease.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <string>

#include "support/child_process.h"
#include "support/wait.h"

namespace verge::testing {

// An empty directory `<temp>/<name>` (whatever an earlier run left there is removed).
inline std::filesystem::path FreshTestDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The scheduler's configuration of these tests: `horizon` slots of 0.7 s, the
// exact policy, the first frame after 1 s and 1 s of grace for requests.
inline void WriteSchedulerConfig(const std::filesystem::path& file, int horizon) {
  std::ofstream(file) << "scheduler: {horizon_slots: " << horizon
                      << ", period_s: 0.7, policy: exact, max_k: 16}\n"
                         "first_frame_s: 1.0\nrequest_grace_s: 1.0\n";
}

// SIGKILLs `victim` (the anytime task `task`) and expects the scheduler to log
// the task's liveliness lost within 3 s (the lease is 1.5 s + an
// announcement); `*last_planned` becomes the last frame the scheduler planned
// before that line (N). `diagnostics` is printed when the loss is not noticed.
inline void KillAndExpectLossNoticed(ChildProcess& victim, const ChildProcess& scheduler, const std::string& task,
                                     const std::function<std::string()>& diagnostics, uint64_t* last_planned) {
  const auto killed_at = std::chrono::steady_clock::now();
  victim.Kill();
  const std::string lost = "msg=\"liveliness lost\" task=" + task;
  ASSERT_TRUE(WaitUntil([&] { return scheduler.Log().find(lost) != std::string::npos; }, 5.0)) << diagnostics();
  const double noticed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_LT(noticed_s, 3.0);
  std::cout << "killed task noticed after " << noticed_s << " s (wall)\n";

  const std::string log = scheduler.Log();
  const std::string upto = log.substr(0, log.find(lost));
  const std::regex plan_re("plan frame=(\\d+)");
  uint64_t n = 0;
  for (auto it = std::sregex_iterator(upto.begin(), upto.end(), plan_re); it != std::sregex_iterator(); ++it)
    n = std::max<uint64_t>(n, std::stoull((*it)[1]));
  *last_planned = n;
}

}  // namespace verge::testing
