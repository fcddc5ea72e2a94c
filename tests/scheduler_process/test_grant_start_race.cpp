// The start-up grant race (docs/RELIABILITY.md, "Faults: processes"):
// the real scheduler process, and in this process task-like peers, one at a
// time, each a new DDS participant that creates its grant reader and
// publishes its first profile. The grant topic is volatile, so a grant the
// scheduler writes before its grant writer matched the peer's reader never
// arrives. The scheduler must grant a task only once that match is known
// (scheduler/grant_reader_gate.h): every grant and revision it sends to a
// task (seen by an observer participant that matched long before) must reach
// the task's own reader.
//
// Two kinds of round, alternating:
//  - together: the reader is created and the profile written at once, as the
//    vergence component and anytime tasks do (the race seen in the fault tests);
//  - reader late: the profile first; the reader only once the scheduler has
//    shown it has the profile (it granted, or it logged that the task waits
//    for its grant reader). Without the gate the grant is written before the
//    reader exists and is lost in every round that gets one at once.
//
// VERGE_SCHEDULER_BIN=<path> runs another scheduler executable (e.g. one
// built without the gate, to see the test fail).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "dds/dds_test_util.h"
#include "dds/endpoint.h"
#include "support/child_process.h"
#include "support/test_domain.h"
#include "support/wait.h"

namespace verge::sched {
namespace {

namespace fs = std::filesystem;
using testing::ChildProcess;
using testing::WaitUntil;

constexpr double kTimeScale = 10.0;
constexpr int kHorizon = 40;  // 40 slots x 0.7 s clock: a frame lasts 2.8 s wall
constexpr double kFrameWallS = kHorizon * 0.7 / kTimeScale;
constexpr int kRoundsPerKind = 12;

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// (sequence, revision) of the grants of one task, thread-safe.
class GrantSet {
 public:
  using Key = std::pair<uint64_t, uint32_t>;
  void Add(const dds::msg::CycleGrant& g) {
    std::lock_guard lock(mutex_);
    if (keys_.empty()) first_s_ = Now();
    keys_.insert({g.id().seq(), g.revision()});
  }
  std::set<Key> keys() const {
    std::lock_guard lock(mutex_);
    return keys_;
  }
  double first_s() const {
    std::lock_guard lock(mutex_);
    return first_s_;
  }

 private:
  mutable std::mutex mutex_;
  std::set<Key> keys_;
  double first_s_ = 0;
};

std::string Describe(const std::set<GrantSet::Key>& keys) {
  std::string s;
  for (const auto& [seq, rev] : keys) s += (s.empty() ? "" : " ") + std::to_string(seq) + "r" + std::to_string(rev);
  return s.empty() ? "none" : s;
}

struct SchedulerUnderTest {
  fs::path dir;
  int domain = testing::TestDomain();
  std::unique_ptr<ChildProcess> process;

  SchedulerUnderTest() {
    dir = fs::temp_directory_path() / ("verge_grant_race_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "scheduler.yaml") << "scheduler: {horizon_slots: " << kHorizon
                                          << ", period_s: 0.7, policy: exact, max_k: 16}\n"
                                             "first_frame_s: 1.0\ngrant_reader_report_s: 0.3\n";
    const char* bin = std::getenv("VERGE_SCHEDULER_BIN");
    process = std::make_unique<ChildProcess>(
        std::vector<std::string>{bin && *bin ? bin : std::string(VERGE_BINARY_DIR) + "/bin/scheduler", "--config",
                                 (dir / "scheduler.yaml").string(), "--domain", std::to_string(domain),
                                 "--time-scale", std::to_string(kTimeScale), "--duration", "110"},
        (dir / "scheduler.log").string(), std::vector<std::string>{"SKIP_DEFAULT_XML_FILE=1", "VERGE_LOG=info"});
  }
  ~SchedulerUnderTest() {
    process->Kill();
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }
  std::string Log() const { return process->Log(); }
  std::string Tail() const {
    std::string log = Log();
    if (log.size() > 6000) log = "..." + log.substr(log.size() - 6000);
    return "scheduler log (" + (dir / "scheduler.log").string() + "):\n" + log;
  }
};

TEST(SchedulerGrantRace, EveryGrantToATaskThatJustStartedReachesItsGrantReader) {
  SchedulerUnderTest scheduler;
  dds::ParticipantOptions po;
  po.domain_id = scheduler.domain;
  po.name = "observer";
  dds::Participant observer_participant(po);
  std::mutex observed_mutex;
  std::map<std::string, GrantSet> observed;  // by task; nodes are stable
  dds::Reader<dds::msg::CycleGrant> observer(
      observer_participant, {.on_sample = [&](const dds::msg::CycleGrant& g, const dds::SampleMeta&) {
        std::lock_guard lock(observed_mutex);
        observed[g.task().to_string()].Add(g);
      }});
  ASSERT_TRUE(observer.WaitForWriters(1, 15.0)) << scheduler.Tail();
  auto observed_of = [&](const std::string& task) {
    std::lock_guard lock(observed_mutex);
    const auto it = observed.find(task);
    return it == observed.end() ? std::set<GrantSet::Key>{} : it->second.keys();
  };

  struct Kind {
    const char* name;
    std::vector<double> first_grant_s;  // profile written -> first grant at the task's reader
    int rounds_with_loss = 0;
    int waits_reported = 0;
  };
  Kind kinds[2] = {{"together", {}, 0, 0}, {"reader late", {}, 0, 0}};
  const double t_start = Now();
  for (int round = 0; round < 2 * kRoundsPerKind; ++round) {
    Kind& kind = kinds[round % 2];
    const bool reader_late = round % 2 == 1;
    const std::string task = dds::testing::TestTask("race") + "-" + std::to_string(round);
    po.name = "race-peer";
    auto participant = std::make_unique<dds::Participant>(po);
    GrantSet received;
    auto make_reader = [&] {
      return std::make_unique<dds::Reader<dds::msg::CycleGrant>>(
          *participant, dds::Reader<dds::msg::CycleGrant>::Options{
                            .on_sample = [&](const dds::msg::CycleGrant& g, const dds::SampleMeta&) {
                              if (g.task().to_string() == task) received.Add(g);
                            }});
    };
    std::unique_ptr<dds::Reader<dds::msg::CycleGrant>> reader;
    if (!reader_late) reader = make_reader();
    auto profiles = std::make_unique<dds::Writer<dds::msg::PerformanceProfile>>(*participant);
    const double t_profile = Now();
    ASSERT_TRUE(profiles->Write(dds::testing::MakeProfile(task, "specialised", "", 3)));
    if (reader_late) {
      const std::string report = "msg=\"no grant reader\" task=" + task + " ";
      bool reported = false;
      ASSERT_TRUE(WaitUntil([&] {
        if (!observed_of(task).empty()) return true;
        reported = scheduler.Log().find(report) != std::string::npos;
        return reported;
      }, 2 * kFrameWallS + 3.0, 10)) << "round " << round << ": the scheduler neither granted " << task
                                     << " nor reported its wait\n" << scheduler.Tail();
      if (reported) ++kind.waits_reported;
      reader = make_reader();
    }
    // The task's first grant arrives (at once, or at the next frame if this one is full) ...
    const bool granted = WaitUntil([&] { return !received.keys().empty(); }, 2 * kFrameWallS + 2.0);
    // ... and so does every grant and revision the scheduler sent it.
    const bool all = WaitUntil([&] {
      const auto got = received.keys();
      const auto sent = observed_of(task);
      return granted && std::includes(got.begin(), got.end(), sent.begin(), sent.end());
    }, 1.0);
    if (granted) kind.first_grant_s.push_back(received.first_s() - t_profile);
    if (!granted || !all) ++kind.rounds_with_loss;
    EXPECT_TRUE(granted && all) << "round " << round << " (" << kind.name << "): scheduler sent "
                                << Describe(observed_of(task)) << ", the task received " << Describe(received.keys());
    reader.reset();
    profiles.reset();
    participant.reset();
  }

  for (Kind& kind : kinds) {
    auto& v = kind.first_grant_s;
    std::sort(v.begin(), v.end());
    std::cout << kind.name << ": " << kRoundsPerKind << " rounds, " << kind.rounds_with_loss
              << " with a lost grant; profile -> first grant at the task";
    if (!v.empty()) std::cout << " min " << v.front() << " s, median " << v[v.size() / 2] << " s, max " << v.back() << " s";
    std::cout << "; waits reported " << kind.waits_reported << "\n";
    EXPECT_EQ(kind.rounds_with_loss, 0) << kind.name;
  }
  std::cout << "wall time " << Now() - t_start << " s\n";
  // The reader-late rounds were held back and said so (the bound of 0.3 s).
  EXPECT_EQ(kinds[1].waits_reported, kRoundsPerKind) << scheduler.Tail();
  EXPECT_TRUE(scheduler.process->Running()) << scheduler.Tail();
}

}  // namespace
}  // namespace verge::sched
