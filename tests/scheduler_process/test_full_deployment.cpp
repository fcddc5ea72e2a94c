// The full deployment as child processes: scheduler, sim_head,
// vergence_component (serving the Q-table and profiles of the ctest fixture
// components_learn) and two anytime tasks, on a private DDS domain
// (TestDomain) and CAN-over-UDP ports taken from the kernel (FreeUdpPorts),
// every process at time scale 5 (a frame of 10 slots x 0.7 s lasts 1.4 s
// wall). Children get PR_SET_PDEATHSIG and are SIGKILLed at the end of the
// test whatever happens (ChildProcess); each also has a --duration limit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>

#include "scheduler/frame_log.h"
#include "support/child_process.h"
#include "support/deployment.h"
#include "support/frame_plans.h"
#include "support/components.h"
#include "support/paths.h"
#include "support/ports.h"
#include "support/test_domain.h"

namespace verge::sched {
namespace {

// Alike test_scheduler_process.cpp and reliability/faults_harness.h on purpose: each file
// names what it uses, and its time scale and horizon are those its header states.
namespace fs = std::filesystem;
using testing::Bin;
using testing::ChildProcess;
using testing::WaitUntil;

constexpr double kTimeScale = 5.0;
constexpr int kHorizon = 10;
constexpr int kDurationS = 55;  // every child's own limit (wall seconds)

std::string Config(const std::string& name) { return std::string(VERGE_SOURCE_DIR) + "/deploy/config/" + name; }

// A frame in which `task` had cycles and its outcome came back.
bool Served(const FrameRecord& f, const std::string& task) {
  const TaskPlan* tp = PlanOf(f, task);
  return tp && tp->cycles > 0 && tp->realised;
}

struct FullDeployment {
  fs::path dir, learned = COMPONENTS_LEARNED_DIR;
  int domain = 0;
  std::vector<uint16_t> ports;  // sim_head's and the component's CAN-over-UDP ports
  std::string sfx, vergence, task_a, task_b;
  std::unique_ptr<ChildProcess> head, component, scheduler, a, b;

  FullDeployment() {
    domain = testing::TestDomain();
    ports = testing::FreeUdpPorts(2);
    sfx = std::to_string(::getpid());
    dir = testing::FreshTestDir("verge_fulldep_" + sfx);
    vergence = "vergence-" + sfx;
    task_a = "concave-" + sfx;
    task_b = "table-" + sfx;
    testing::WriteSchedulerConfig(dir / "scheduler.yaml", kHorizon);
  }
  ~FullDeployment() {
    for (auto* c : {scheduler.get(), a.get(), b.get(), component.get(), head.get()})
      if (c) c->Kill();
    if (!::testing::Test::HasFailure()) {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  }
  std::string csv() const { return (dir / "frames.csv").string(); }

  // Outside ctest (no fixture) the learned files are trained here, bounded.
  void EnsureLearned() {
    ASSERT_TRUE(verge::testing::EnsureLearnedFiles(learned.string(), (dir / "train.log").string())) << "training did not finish";
  }

  void Start() {
    const std::string d = std::to_string(domain), scale = std::to_string(kTimeScale),
                      dur = std::to_string(kDurationS);
    const std::vector<std::string> env{"SKIP_DEFAULT_XML_FILE=1", "VERGE_LOG=info"};
    const std::string p0 = std::to_string(ports[0]), p1 = std::to_string(ports[1]);
    // The vergence side first: it needs the drives up and a first pair before
    // it publishes its profiles.
    head = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("sim_head"), "--bus", "udp:127.0.0.1:" + p0 + ":" + p1, "--domain", d,
                                 "--time-scale", scale, "--log-level", "info"},
        (dir / "sim_head.log").string(), env);
    component = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("vergence_component"), "--bus", "udp:127.0.0.1:" + p1 + ":" + p0, "--domain",
                                 d, "--task", vergence, "--time-scale", scale, "--qtable",
                                 (learned / "qtable.yaml").string(), "--profiles",
                                 (learned / "profiles.yaml").string(), "--log-level", "info"},
        (dir / "vergence.log").string(), env);
    scheduler = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("scheduler"), "--config", (dir / "scheduler.yaml").string(), "--domain", d,
                                 "--time-scale", scale, "--frames", "200", "--csv", csv(), "--duration", dur},
        (dir / "scheduler.log").string(), env);
    a = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("anytime_task"), "--config", Config("anytime_concave.yaml"), "--task", task_a,
                                 "--domain", d, "--time-scale", scale, "--duration", dur},
        (dir / "a.log").string(), env);
    b = std::make_unique<ChildProcess>(
        std::vector<std::string>{Bin("anytime_task"), "--config", Config("anytime_table.yaml"), "--task", task_b,
                                 "--domain", d, "--time-scale", scale, "--duration", dur},
        (dir / "b.log").string(), env);
  }

  std::vector<FrameRecord> Frames() const {
    if (!fs::exists(csv())) return {};
    return ReadFrameLog(csv());
  }
  std::string Diagnostics() const {
    std::string s;
    for (const auto* c : {scheduler.get(), component.get(), head.get()}) {
      if (!c) continue;
      std::string log = c->Log();
      if (log.size() > 4000) log = "..." + log.substr(log.size() - 4000);
      s += "---- " + c->log_path() + " ----\n" + log + "\n";
    }
    return s;
  }
};

TEST(FullDeployment, EveryTaskIsServedAndAKilledTasksCyclesGoToTheOthers) {
  FullDeployment dep;
  ASSERT_NO_FATAL_FAILURE(dep.EnsureLearned());
  const auto t0 = std::chrono::steady_clock::now();
  dep.Start();

  // Every task (the vergence task and both anytime tasks) receives grants and
  // its outcomes come back: a frame each in which it had cycles and was realised.
  auto all_served = [&] {
    bool v = false, a = false, b = false;
    for (const auto& f : dep.Frames()) {
      v = v || Served(f, dep.vergence);
      a = a || Served(f, dep.task_a);
      b = b || Served(f, dep.task_b);
    }
    return v && a && b;
  };
  ASSERT_TRUE(WaitUntil(all_served, 30.0)) << dep.Diagnostics();
  ASSERT_TRUE(dep.head->Running() && dep.component->Running()) << dep.Diagnostics();
  const auto before = dep.Frames();
  int b_max = 0;
  for (const auto& f : before) {
    EXPECT_LE(CyclesOf(f, dep.vergence) + CyclesOf(f, dep.task_a) + CyclesOf(f, dep.task_b), kHorizon)
        << "frame " << f.frame;
    b_max = std::max(b_max, CyclesOf(f, dep.task_b));
  }
  ASSERT_GT(b_max, 0);
  std::cout << "all three tasks served after "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s (wall), "
            << before.size() << " frames\n";
  // The vergence component's log confirms it executed grants and sent outcomes.
  {
    const std::string log = dep.component->Log();
    EXPECT_NE(log.find("up task=" + dep.vergence), std::string::npos) << dep.Diagnostics();
  }

  // SIGKILL task B: noticed within the liveliness lease (1.5 s + announcement).
  uint64_t n = 0;  // the frame planned last before the loss was noticed
  ASSERT_NO_FATAL_FAILURE(testing::KillAndExpectLossNoticed(*dep.b, *dep.scheduler, dep.task_b,
                                                            [&] { return dep.Diagnostics(); }, &n));
  // In frame N + 1 the vergence task and task A hold all the slots, B none.
  auto frame = [&](uint64_t k) -> std::optional<FrameRecord> {
    for (const auto& f : dep.Frames())
      if (f.frame == k) return f;
    return std::nullopt;
  };
  ASSERT_TRUE(WaitUntil([&] { return frame(n + 1).has_value(); }, 10.0)) << dep.Diagnostics();
  const FrameRecord next = *frame(n + 1);
  EXPECT_EQ(CyclesOf(next, dep.task_b), 0) << "frame " << next.frame;
  EXPECT_EQ(CyclesOf(next, dep.vergence) + CyclesOf(next, dep.task_a), kHorizon)
      << "frame " << next.frame << ": vergence " << CyclesOf(next, dep.vergence) << ", A "
      << CyclesOf(next, dep.task_a) << "\n" << dep.Diagnostics();
  EXPECT_EQ(next.outcomes, next.grants) << "frame " << next.frame << "\n" << dep.Diagnostics();
  std::cout << "frame " << next.frame << " after the loss: vergence " << CyclesOf(next, dep.vergence) << ", A "
            << CyclesOf(next, dep.task_a) << " (B had up to " << b_max << " before)\n";

  // The survivors are still served (outcomes back) after the kill.
  EXPECT_TRUE(WaitUntil([&] {
    bool v = false, a = false;
    for (const auto& f : dep.Frames()) {
      if (f.frame <= n) continue;
      v = v || Served(f, dep.vergence);
      a = a || Served(f, dep.task_a);
    }
    return v && a;
  }, 10.0)) << dep.Diagnostics();
  EXPECT_TRUE(dep.scheduler->Running());
  EXPECT_TRUE(dep.component->Running());
  EXPECT_TRUE(dep.head->Running());
  std::cout << "wall time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\n";
}

}  // namespace
}  // namespace verge::sched
