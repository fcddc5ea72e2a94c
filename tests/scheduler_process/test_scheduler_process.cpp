// Multi-process tests of the scheduler: the scheduler and anytime
// task processes on a private DDS domain, time-scaled (clock x 5: a frame of
// 10 slots x 0.7 s takes 1.4 s of wall time). Every child is SIGKILLed at the
// end of its test, pass or fail (ChildProcess), and dies with the test process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "common/clock.h"
#include "dds/dds_test_util.h"
#include "dds/endpoint.h"
#include "scheduler/frame_log.h"
#include "support/child_process.h"
#include "support/deployment.h"
#include "support/frame_plans.h"
#include "support/paths.h"
#include "support/test_domain.h"
#include "support/wait.h"

namespace verge::sched {
namespace {

// Alike test_full_deployment.cpp and reliability/faults_harness.h on purpose: each file
// names what it uses, and its time scale and horizon are those its header states.
namespace fs = std::filesystem;
using testing::Bin;
using testing::ChildProcess;
using testing::WaitUntil;

constexpr double kTimeScale = 5.0;
constexpr int kHorizon = 10;

std::string Config(const std::string& name) { return std::string(VERGE_SOURCE_DIR) + "/deploy/config/" + name; }

struct Deployment {
  fs::path dir;
  int domain = 0;
  std::string pid_suffix;
  std::string task_a, task_b;
  std::unique_ptr<ChildProcess> scheduler, a, b;

  explicit Deployment(const std::string& test) {
    domain = testing::TestDomain();
    pid_suffix = std::to_string(::getpid());
    dir = testing::FreshTestDir("verge_schedp_" + test + "_" + pid_suffix);
    task_a = "concave-" + pid_suffix;
    task_b = "table-" + pid_suffix;
    testing::WriteSchedulerConfig(dir / "scheduler.yaml", kHorizon);
  }
  ~Deployment() {
    // Kill everything first, then tidy up (logs stay when a test failed).
    for (auto* c : {scheduler.get(), a.get(), b.get()})
      if (c) c->Kill();
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }
  std::string csv() const { return (dir / "frames.csv").string(); }

  void Start(int frames) {
    const std::string d = std::to_string(domain), scale = std::to_string(kTimeScale);
    const std::vector<std::string> env{"SKIP_DEFAULT_XML_FILE=1", "VERGE_LOG=info"};
    scheduler = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("scheduler"), "--config", (dir / "scheduler.yaml").string(), "--domain", d,
                                 "--time-scale", scale, "--frames", std::to_string(frames), "--csv", csv(),
                                 "--duration", "50"},
        (dir / "scheduler.log").string(), env);
    a = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("anytime_task"), "--config", Config("anytime_concave.yaml"), "--task", task_a,
                                 "--domain", d, "--time-scale", scale, "--duration", "50"},
        (dir / "a.log").string(), env);
    b = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("anytime_task"), "--config", Config("anytime_table.yaml"), "--task", task_b,
                                 "--domain", d, "--time-scale", scale, "--duration", "50"},
        (dir / "b.log").string(), env);
  }

  std::vector<FrameRecord> Frames() const {
    if (!fs::exists(csv())) return {};
    return ReadFrameLog(csv());
  }
  std::string Diagnostics() const {
    std::string s = "scheduler log (" + (dir / "scheduler.log").string() + "):\n";
    std::string log = scheduler ? scheduler->Log() : "";
    if (log.size() > 6000) log = "..." + log.substr(log.size() - 6000);
    return s + log;
  }
};


// Frames in which both tasks had cycles and every outcome came back.
int FramesServingBoth(const std::vector<FrameRecord>& frames, const std::string& a, const std::string& b,
                      uint64_t from_frame = 0) {
  int n = 0;
  for (const auto& f : frames) {
    if (f.frame < from_frame) continue;
    const TaskPlan* pa = PlanOf(f, a);
    const TaskPlan* pb = PlanOf(f, b);
    if (pa && pb && pa->cycles > 0 && pb->cycles > 0 && pa->realised && pb->realised) ++n;
  }
  return n;
}

TEST(SchedulerProcess, ServesTwoTasksAndGivesAKilledTasksCyclesToTheOther) {
  Deployment dep("kill");
  dep.Start(/*frames=*/14);

  // Every task receives grants and its outcomes come back.
  ASSERT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b) >= 2; }, 20.0))
      << dep.Diagnostics();
  const auto before = dep.Frames();
  // A's share while both are served (a frame planned before B was
  // discovered gives A every cycle, which says nothing about sharing).
  int a_before = 0;
  for (const auto& f : before) {
    EXPECT_LE(CyclesOf(f, dep.task_a) + CyclesOf(f, dep.task_b), kHorizon);
    if (!FramesServingBoth({f}, dep.task_a, dep.task_b)) continue;
    EXPECT_EQ(f.outcomes, f.grants) << "frame " << f.frame;
    a_before = std::max(a_before, CyclesOf(f, dep.task_a));
  }
  ASSERT_LT(a_before, kHorizon) << "task B must hold some of the cycles before it is killed";

  // SIGKILL task B: noticed within the liveliness lease (1.5 s + announcement).
  uint64_t n = 0;  // the frame planned last before the loss was noticed
  ASSERT_NO_FATAL_FAILURE(testing::KillAndExpectLossNoticed(*dep.b, *dep.scheduler, dep.task_b,
                                                            [&] { return dep.Diagnostics(); }, &n));
  // Frame N + 1 gives B's cycles to A.
  ASSERT_TRUE(WaitUntil([&] {
    for (const auto& f : dep.Frames())
      if (f.frame == n + 1) return true;
    return false;
  }, 10.0)) << dep.Diagnostics();
  for (const auto& f : dep.Frames()) {
    if (f.frame != n + 1) continue;
    EXPECT_EQ(CyclesOf(f, dep.task_b), 0) << "frame " << f.frame;
    EXPECT_EQ(CyclesOf(f, dep.task_a), kHorizon) << "frame " << f.frame << ": A had " << a_before << " before";
    EXPECT_GT(CyclesOf(f, dep.task_a), a_before);
    EXPECT_EQ(f.outcomes, f.grants) << "frame " << f.frame;
  }

  // Clean shutdown on SIGTERM.
  dep.scheduler->Signal(SIGTERM);
  dep.a->Signal(SIGTERM);
  const auto s = dep.scheduler->Wait(5.0);
  const auto a = dep.a->Wait(5.0);
  ASSERT_TRUE(s.has_value()) << "scheduler did not stop on SIGTERM";
  ASSERT_TRUE(a.has_value()) << "anytime_task did not stop on SIGTERM";
  EXPECT_TRUE(WIFEXITED(*s) && WEXITSTATUS(*s) == 0) << dep.Diagnostics();
  EXPECT_TRUE(WIFEXITED(*a) && WEXITSTATUS(*a) == 0) << dep.a->Log();
  EXPECT_NE(dep.scheduler->Log().find("msg=stop frames="), std::string::npos);
}

// Bad profiles, requests and outcomes from a raw participant are rejected
// with a logged reason naming what was wrong; the two real tasks keep being
// served. Each bad sample has its own task name: profiles and requests are
// keep-last-1 per instance, so two bad samples of one instance could merge.
TEST(SchedulerProcess, RejectsBadRequestsAndProfilesAndKeepsServing) {
  Deployment dep("bad");
  dep.Start(/*frames=*/14);
  ASSERT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b) >= 1; }, 20.0))
      << dep.Diagnostics();

  dds::ParticipantOptions po;
  po.domain_id = dep.domain;
  po.name = "raw-test";
  dds::Participant raw(po);
  dds::Writer<dds::msg::PerformanceProfile> profiles(raw);
  dds::Writer<dds::msg::CycleRequest> requests(raw);
  dds::Writer<dds::msg::TaskOutcome> outcomes(raw);
  ASSERT_TRUE(profiles.WaitForReaders(1, 5.0));
  ASSERT_TRUE(requests.WaitForReaders(1, 5.0));
  ASSERT_TRUE(outcomes.WaitForReaders(1, 5.0));
  const std::string sfx = dep.pid_suffix;
  using dds::testing::MakeProfile;
  using dds::testing::MakeRequest;

  // A valid task of the raw participant, for the requests the core judges.
  const std::string known = "raw-" + sfx;
  ASSERT_TRUE(profiles.Write(MakeProfile(known, "specialised", "", 3)));
  // More than K entries: the scheduler's max_k is 16.
  ASSERT_TRUE(profiles.Write(MakeProfile("toolong-" + sfx, "specialised", "", 20)));
  // More entries than the type allows at all.
  ASSERT_TRUE(profiles.Write(MakeProfile("huge-" + sfx, "specialised", "", 65)));
  auto nan_profile = MakeProfile("nan-" + sfx, "specialised", "", 4);
  nan_profile.budgets()[2].success_rate(std::nan(""));
  ASSERT_TRUE(profiles.Write(nan_profile));
  auto numbering = MakeProfile("badk-" + sfx, "specialised", "", 4);
  numbering.budgets()[0].k(0);
  ASSERT_TRUE(profiles.Write(numbering));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the known task's profile first

  auto nan_rate = MakeRequest("nanrate-" + sfx);
  nan_rate.required_success_rate(std::nan(""));
  ASSERT_TRUE(requests.Write(nan_rate));
  auto negative_k = MakeRequest("negk-" + sfx);  // -1 as an unsigned short
  negative_k.max_cycles(static_cast<uint16_t>(-1));
  negative_k.wanted_cycles(static_cast<uint16_t>(-1));
  ASSERT_TRUE(requests.Write(negative_k));
  auto huge_k = MakeRequest(known);  // passes the field bounds, above the scheduler's max_k
  huge_k.max_cycles(500);
  huge_k.wanted_cycles(500);
  ASSERT_TRUE(requests.Write(huge_k));
  ASSERT_TRUE(requests.Write(MakeRequest("ghost-" + sfx)));  // no profile ever
  auto outcome = dds::testing::MakeOutcome(dep.task_a, 999999);  // a grant never issued
  ASSERT_TRUE(outcomes.Write(outcome));

  const std::vector<std::string> reasons{
      "budgets: 20 exceeds the maximum 16",
      "budgets: 65 exceeds the maximum 16",
      "budgets[2].success_rate: NaN",
      "budgets[0].k: 0, expected 1",
      "required_success_rate: NaN",
      "max_cycles: 65535 exceeds the maximum 1000",
      "msg=\"rejected request\" task=" + known + " reason=\"max_k 500 is not in -1..16\"",
      "msg=\"rejected request\" task=ghost-" + sfx + " reason=\"unknown task",
      // Another participant's outcome for a task it does not serve: a conflict (scheduler/task_owners.h).
      "msg=conflict kind=outcome task=" + dep.task_a + " participant=",
  };
  const bool all = WaitUntil([&] {
    const std::string log = dep.scheduler->Log();
    for (const auto& r : reasons)
      if (log.find(r) == std::string::npos) return false;
    return true;
  }, 8.0);
  const std::string log = dep.scheduler->Log();
  for (const auto& r : reasons) EXPECT_NE(log.find(r), std::string::npos) << "no rejection logged: " << r;
  ASSERT_TRUE(all) << dep.Diagnostics();

  // The scheduler keeps serving the real tasks: two more complete frames.
  uint64_t last = 0;
  for (const auto& f : dep.Frames()) last = std::max(last, f.frame);
  EXPECT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b, last + 1) >= 2; }, 10.0))
      << dep.Diagnostics();
  EXPECT_TRUE(dep.scheduler->Running());
}

// A second participant publishes a profile, a request and an outcome for a
// task another participant serves: each is a logged conflict, the task's
// planning curve stays its owner's, it keeps its grants (the grant-reader
// gate stays with its owner) while the forger is there and after it left.
TEST(SchedulerProcess, ASecondParticipantCannotTakeOverAServedTask) {
  Deployment dep("rogue");
  dep.Start(/*frames=*/30);
  ASSERT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b) >= 1; }, 20.0))
      << dep.Diagnostics();
  std::vector<double> curve;
  for (const auto& f : dep.Frames())
    if (const TaskPlan* tp = PlanOf(f, dep.task_a)) curve = tp->utility;
  ASSERT_FALSE(curve.empty());
  auto last_frame = [&] {
    uint64_t last = 0;
    for (const auto& f : dep.Frames()) last = std::max(last, f.frame);
    return last;
  };
  {
    dds::ParticipantOptions po;
    po.domain_id = dep.domain;
    po.name = "rogue";
    dds::Participant rogue(po);
    dds::Writer<dds::msg::PerformanceProfile> profiles(rogue);
    dds::Writer<dds::msg::CycleRequest> requests(rogue);
    dds::Writer<dds::msg::TaskOutcome> outcomes(rogue);
    ASSERT_TRUE(profiles.WaitForReaders(1, 5.0));
    ASSERT_TRUE(requests.WaitForReaders(1, 5.0));
    ASSERT_TRUE(outcomes.WaitForReaders(1, 5.0));
    auto forged = dds::testing::MakeProfile(dep.task_a, "specialised", "", 3);
    for (auto& b : forged.budgets()) {  // a better curve than the real one
      b.success_rate(0.99);
      b.success_ci_low(0.98);
      b.success_ci_high(1.0);
    }
    ASSERT_TRUE(profiles.Write(forged));
    ASSERT_TRUE(requests.Write(dds::testing::MakeRequest(dep.task_a)));
    ASSERT_TRUE(outcomes.Write(dds::testing::MakeOutcome(dep.task_a, 1)));
    const std::vector<std::string> conflicts{"msg=conflict kind=profile task=" + dep.task_a,
                                             "msg=conflict kind=request task=" + dep.task_a,
                                             "msg=conflict kind=outcome task=" + dep.task_a};
    ASSERT_TRUE(WaitUntil([&] {
      const std::string log = dep.scheduler->Log();
      for (const auto& c : conflicts)
        if (log.find(c) == std::string::npos) return false;
      return true;
    }, 8.0)) << dep.Diagnostics();
    // While the forger is there: both tasks served, with the owner's curve.
    const uint64_t from = last_frame() + 1;
    ASSERT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b, from) >= 2; }, 10.0))
        << dep.Diagnostics();
    for (const auto& f : dep.Frames()) {
      if (f.frame < from) continue;
      if (const TaskPlan* tp = PlanOf(f, dep.task_a)) {
        EXPECT_EQ(tp->utility, curve) << "frame " << f.frame;
      }
    }
  }  // the forger leaves
  const uint64_t after = last_frame() + 1;
  EXPECT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b, after) >= 2; }, 12.0))
      << dep.Diagnostics();
  EXPECT_TRUE(dep.scheduler->Running());
}

// A task that takes its grants and never answers: each grant's outcome is
// missing after its end plus outcome_grace_s, a miss in the frame log's
// deadline_misses (and logged).
// Alike ASecondParticipantCannotTakeOverAServedTask on purpose: each case starts and ends its deployment in sight.
TEST(SchedulerProcess, MissingOutcomesAreDeadlineMisses) {
  Deployment dep("mute");
  dep.Start(/*frames=*/30);
  ASSERT_TRUE(WaitUntil([&] { return FramesServingBoth(dep.Frames(), dep.task_a, dep.task_b) >= 1; }, 20.0))
      << dep.Diagnostics();
  dds::ParticipantOptions po;
  po.domain_id = dep.domain;
  po.name = "mute";
  dds::Participant mute(po);
  const std::string task = "mute-" + dep.pid_suffix;
  std::atomic<int> grants{0};
  dds::Reader<dds::msg::CycleGrant> reader(mute, {.on_sample = [&](const dds::msg::CycleGrant& g, const dds::SampleMeta&) {
    if (g.task().to_string() == task && g.cycles() > 0) ++grants;
  }});
  dds::Writer<dds::msg::PerformanceProfile> profiles(mute);
  ASSERT_TRUE(profiles.WaitForReaders(1, 5.0));
  ASSERT_TRUE(profiles.Write(dds::testing::MakeProfile(task, "specialised", "", 3)));
  ASSERT_TRUE(WaitUntil([&] { return grants.load() >= 1; }, 15.0)) << dep.Diagnostics();
  auto missed = [&] {
    for (const auto& f : dep.Frames()) {
      const TaskPlan* tp = PlanOf(f, task);
      if (tp && tp->cycles > 0 && !tp->realised && f.deadline_misses >= 1) return true;
    }
    return false;
  };
  EXPECT_TRUE(WaitUntil(missed, 15.0)) << dep.Diagnostics();
  EXPECT_NE(dep.scheduler->Log().find("msg=\"outcome missing\" task=" + task), std::string::npos) << dep.Diagnostics();
  // The tasks that answer have none.
  for (const auto& f : dep.Frames()) {
    const TaskPlan* tp = PlanOf(f, task);
    if (!tp || tp->cycles == 0) {
      EXPECT_EQ(f.deadline_misses, 0) << "frame " << f.frame;
    }
  }
}

}  // namespace
}  // namespace verge::sched
