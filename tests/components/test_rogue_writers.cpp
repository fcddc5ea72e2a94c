// A second DDS participant on the (open, loopback) domain writes forged
// samples at a running vergence_component: grants from a participant that is
// not the pinned scheduler, revisions from another writer than the grant's,
// grants beyond the `grants:` limits. sim_head and vergence_component are
// child processes; the test's participant plays the scheduler ("scheduler",
// SchedulerPeer) and a second one ("rogue") the forger. Each test case is its
// own process with its own DDS domain and UDP ports (tests/components).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include "support/component_fixture.h"
#include "support/components.h"
#include "support/ports.h"
#include "support/test_domain.h"

namespace verge::testing {
namespace {

namespace fs = std::filesystem;

class RogueWriters : public ComponentFixture {
 protected:
  void SetUp() override {
    SetUpProcesses("verge_rogue");
    ASSERT_TRUE(EnsureLearnedFiles(COMPONENTS_LEARNED_DIR, (dir_ / "train.log").string())) << "training did not finish";
  }
  void TearDown() override {
    component_.reset();
    head_.reset();
    if (HasFailure()) {
      std::string text = Log();
      if (text.size() > 8000) text = text.substr(text.size() - 8000);
      std::cerr << "---- vergence.log ----\n" << text << "\n";
    }
    std::error_code ec;
    if (!HasFailure() || !std::getenv("VERGE_KEEP_TEST_LOGS")) fs::remove_all(dir_, ec);
  }

  // sim_head and vergence_component at `time_scale`, serving grants of
  // `grant_period_s` wall seconds; waits until the component serves `peer`.
  void Start(SchedulerPeer& peer, double time_scale, double grant_period_s = 0.7) {
    const std::string scale = std::to_string(time_scale);
    head_ = std::make_unique<ChildProcess>(std::vector<std::string>{Bin("sim_head"), "--bus", sim_bus_, "--domain",
                                                                    std::to_string(domain_), "--time-scale", scale},
                                           (dir_ / "sim_head.log").string());
    const std::string config = ComponentConfig((dir_ / "component.yaml").string(),
                                               std::string(VERGE_SOURCE_DIR) + "/deploy/axes", grant_period_s,
                                               time_scale);
    const std::string learned = COMPONENTS_LEARNED_DIR;
    component_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("vergence_component"), "--config", config, "--bus", comp_bus_, "--domain",
                                 std::to_string(domain_), "--task", task_, "--time-scale", scale, "--qtable",
                                 learned + "/qtable.yaml", "--profiles", learned + "/profiles.yaml", "--log-level",
                                 "debug"},
        (dir_ / "vergence.log").string());
    std::atomic<bool> profile{false};
    dds::Reader<dds::msg::PerformanceProfile> profiles(
        peer.participant(), {.on_sample = [&](const dds::msg::PerformanceProfile& p, const dds::SampleMeta&) {
          if (p.task().to_string() == task_) profile = true;
        }});
    ASSERT_TRUE(WaitUntil([&] { return profile.load() && peer.grants().matched_readers() >= 1; }, 150.0))
        << "the component never published its profiles / matched the grant writer";
    ASSERT_TRUE(component_->Running());
  }

  std::string Log() const {
    std::ifstream in(dir_ / "vergence.log");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  size_t Count(const std::string& needle) const {
    const std::string text = Log();
    size_t n = 0;
    for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
    return n;
  }
  std::vector<dds::msg::TaskOutcome> AwaitOutcome(SchedulerPeer& peer, uint64_t seq, double timeout_s = 30.0) {
    WaitUntil([&] { return !peer.OutcomesOf(seq).empty(); }, timeout_s);
    return peer.OutcomesOf(seq);
  }
  // The `rejected=N` of the component's last line after a SIGTERM.
  int StopAndCountRejected() {
    const int status = component_->Stop(SIGTERM, 10.0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
    const std::string text = Log();
    const size_t at = text.rfind(" rejected=");
    return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + 10);
  }

  std::unique_ptr<ChildProcess> head_, component_;
};

// Forged grants from a second participant are neither executed nor
// answered; neither a forged revocation (another participant, or another
// writer of the scheduler's participant) touches a real grant under way.
TEST_F(RogueWriters, GrantsAndRevisionsFromAnotherParticipantOrWriterAreRefused) {
  SchedulerPeer peer(domain_);
  Start(peer, 4.0);
  dds::Participant rogue(dds::ParticipantOptions{.domain_id = domain_, .name = "rogue"});
  dds::Writer<dds::msg::CycleGrant> forged(rogue);
  ASSERT_TRUE(forged.WaitForReaders(1, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the component's side of the match
  // A 1000-cycle grant and an ordinary one, both forged.
  ASSERT_TRUE(forged.Write(SchedulerPeer::MakeGrant(task_, 50, 1000)));
  ASSERT_TRUE(forged.Write(SchedulerPeer::MakeGrant(task_, 51, 2)));
  ASSERT_TRUE(WaitUntil([&] { return Count("not the scheduler participant") >= 2; }, 10.0));
  // A fixed wait: a refused grant leaves no later sample to wait for (2 s: a
  // grant that ran would have sent telemetry within its first 0.7 s tick).
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_TRUE(peer.TelemetryOf(50).empty()) << "a forged grant moved the axis";
  EXPECT_TRUE(peer.TelemetryOf(51).empty()) << "a forged grant moved the axis";
  EXPECT_TRUE(peer.OutcomesOf(50).empty());
  EXPECT_TRUE(peer.OutcomesOf(51).empty());

  // A real grant of 5 cycles; copies of it as revision 1 with 0 cycles, from
  // the rogue and from a second writer of the scheduler's own participant.
  dds::Writer<dds::msg::CycleGrant> second_writer(peer.participant());
  ASSERT_TRUE(second_writer.WaitForReaders(1, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto real = SchedulerPeer::MakeGrant(task_, 52, 5);
  ASSERT_TRUE(peer.grants().Write(real));
  ASSERT_TRUE(WaitUntil([&] { return !peer.TelemetryOf(52).empty(); }, 30.0));
  auto revoke = real;
  revoke.revision(1);
  revoke.cycles(0);
  revoke.issued_at_unix_s(UnixTimeNow());
  ASSERT_TRUE(forged.Write(revoke));
  ASSERT_TRUE(second_writer.Write(revoke));
  const auto outs = AwaitOutcome(peer, 52);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].revision(), 0u) << "a forged revision was applied";
  EXPECT_EQ(outs[0].cycles_executed() + outs[0].cycles_dropped(), 5) << "failure: " << outs[0].failure().to_string();
  EXPECT_GE(Count("(its first revision's)"), 1u) << "no foreign-writer rejection";
  EXPECT_GE(StopAndCountRejected(), 4);  // 50, 51, and the two revocations
}

// Grants of the scheduler beyond the `grants:` limits are refused with one
// outcome each (nothing executed, no success, utility 0, the key named); the
// task keeps serving the grants within them.
TEST_F(RogueWriters, GrantsBeyondTheLimitsAreRefusedWithAnOutcomeNamingTheKey) {
  SchedulerPeer peer(domain_);
  Start(peer, 4.0);
  struct Case {
    uint64_t seq;
    dds::msg::CycleGrant grant;
    std::string key;
  };
  std::vector<Case> cases;
  auto frozen = SchedulerPeer::MakeGrant(task_, 60, 1, 30.0);  // in Validate()'s range, no deadline
  cases.push_back({60, frozen, "grants.period_tolerance"});
  cases.push_back({61, SchedulerPeer::MakeGrant(task_, 61, 1000), "grants.max_duration_s"});  // 700 s
  auto ahead = SchedulerPeer::MakeGrant(task_, 62, 1);
  ahead.start_unix_s(UnixTimeNow() + 3600);
  cases.push_back({62, ahead, "grants.max_start_ahead_s"});
  for (const auto& c : cases) ASSERT_TRUE(peer.grants().Write(c.grant));
  for (const auto& c : cases) {
    const auto outs = AwaitOutcome(peer, c.seq);
    ASSERT_EQ(outs.size(), 1u) << c.key;
    EXPECT_EQ(outs[0].cycles_executed(), 0) << c.key;
    EXPECT_EQ(outs[0].cycles_returned(), c.grant.cycles()) << c.key;
    EXPECT_FALSE(outs[0].success()) << c.key;
    EXPECT_EQ(outs[0].utility(), 0.0) << c.key;
    EXPECT_NE(outs[0].failure().to_string().find(c.key), std::string::npos) << outs[0].failure().to_string();
    EXPECT_TRUE(peer.TelemetryOf(c.seq).empty()) << c.key;
  }
  // Not frozen: the next grant runs at once.
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, 63, 2)));
  const auto ok = AwaitOutcome(peer, 63, 15.0);
  ASSERT_EQ(ok.size(), 1u) << "the task did not serve the next grant";
  EXPECT_EQ(ok[0].cycles_executed() + ok[0].cycles_dropped(), 2);
  // The queue: 16 grants starting in 50 s wait; the 17th is refused.
  for (uint64_t seq = 100; seq < 117; ++seq) {
    auto later = SchedulerPeer::MakeGrant(task_, seq, 1);
    later.start_unix_s(UnixTimeNow() + 50);
    ASSERT_TRUE(peer.grants().Write(later));
  }
  const auto full = AwaitOutcome(peer, 116);
  ASSERT_EQ(full.size(), 1u);
  EXPECT_NE(full[0].failure().to_string().find("grants.max_pending: 16 grants already waiting"), std::string::npos)
      << full[0].failure().to_string();
  EXPECT_TRUE(peer.OutcomesOf(100).empty());
  EXPECT_GE(StopAndCountRejected(), 4);
  // Shutting down, the waiting grants got their outcomes too.
  EXPECT_TRUE(WaitUntil([&] { return peer.OutcomesOf(100).size() == 1; }, 5.0));
}

// SIGTERM while a grant with a long period is under way: the grant ends at
// once (not at its next tick, 5 s away) with its outcome, and the process
// exits with status 0 within a second.
TEST_F(RogueWriters, SigtermEndsAGrantUnderWayAndExitsWithinASecond) {
  SchedulerPeer peer(domain_);
  Start(peer, 4.0, /*grant_period_s=*/5.0);
  ASSERT_TRUE(peer.grants().Write(SchedulerPeer::MakeGrant(task_, 70, 3, 5.0)));
  // Cycle 0 runs at once; the next tick is 5 s away (its telemetry comes then).
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_TRUE(peer.OutcomesOf(70).empty()) << "the grant is not under way";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = component_->Stop(SIGTERM, 3.0);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(component_->needed_sigkill());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  // A sanitizer tree runs everything about 3 times slower (tests/CMakeLists.txt,
  // VERGE_TEST_TIME_FACTOR): the second is the Release build's bound.
  EXPECT_LT(wall_s, 1.0 * VERGE_TEST_TIME_FACTOR) << "exit took " << wall_s << " s";
  std::cerr << "SIGTERM to exit: " << wall_s << " s wall\n";
  ASSERT_TRUE(WaitUntil([&] { return !peer.OutcomesOf(70).empty(); }, 2.0)) << "no outcome";
  const auto outs = peer.OutcomesOf(70);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_LT(outs[0].cycles_executed() + outs[0].cycles_dropped(), 3);
  EXPECT_EQ(outs[0].failure().to_string(), "component shutting down");
}

}  // namespace
}  // namespace verge::testing
