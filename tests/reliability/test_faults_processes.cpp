// Faults across processes ("Faults"): the real sim_head,
// vergence_component, scheduler and one anytime_task as child processes on a
// private DDS domain (TestDomain), every process at time scale 5 (a frame
// of 10 slots x 0.7 s lasts 1.4 s wall). The test sits on the CAN link as a
// tap (CanTap): sim_head and the component send their CAN-over-UDP packets to
// the tap, which records and forwards them, so the test sees every set-point
// the component sends and every position, statusword, EMCY and heartbeat the
// drives send, and can read a drive's objects by SDO itself. A DDS observer
// (Observer) records every grant, outcome, telemetry sample and profile.
//
//  1. ComponentKilledMidGrant: SIGKILL the vergence component while a move of
//     one of its grants is under way. The scheduler notices within the lease,
//     re-plans (no new grant for the dead task, the anytime task keeps being
//     served), the drives see the controller's heartbeat stop and quick-stop
//     (EMCY 0x8130, not operation enabled, position still); a restarted
//     component republishes its profiles and is served again.
//  2. SchedulerKilled: SIGKILL the scheduler. Once the grants already issued
//     are done no axis moves (no set-point on the bus, positions still) for
//     3 s, the component and the anytime task stay up with their drives
//     enabled, and a new scheduler serves both again.
//  3. GarbageOnTheTopics: raw Fast DDS participants write other types under
//     the project's topic names (never matched), random payloads under the
//     right type names (undecodable), out-of-range samples (NaN, inf, names
//     at the 64-character bound with bad characters, unknown tasks, grants an
//     hour in the past, repeated and older revisions). Nothing crashes, the
//     rejections are in the logs and counters, real grants keep being served.
//  4. CanLinkCutBriefly: the CAN link is cut for 0.6 s; both ends see the
//     heartbeats stop, and the component moves the head again after it.
//  5. SimHeadKilledMidGrant: SIGKILL sim_head (cameras and drives at once)
//     during a move. The component stays up and answers every grant without
//     success, naming why; the anytime task keeps being served; a restarted
//     sim_head is booted again by the component and moved.
//  6. ComponentStoppedAndContinued: SIGSTOP the component for 4 s during a
//     move (a hung process, not a dead one), then SIGCONT. The scheduler
//     takes it for dead within the lease, the drives quick-stop; continued,
//     it answers the grant it was running and moves the head again.
//
// The rig, the CAN tap and the DDS observer: faults_harness.h.
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <regex>
#include <set>

#include "dds/dds_test_util.h"
#include "reliability/faults_harness.h"

namespace verge::faults {
namespace {

namespace fdds = eprosima::fastdds::dds;

// ---------------------------------------------------------------- 1

// The drives, once the component is killed at `t_kill`: the controller's
// heartbeat stops; the vergence drive sends EMCY 0x8130 (heartbeat error) and
// quick-stops: not operation enabled, and still (read by SDO).
void ExpectTheDrivesQuickStop(Rig& rig, double t_kill) {
  const Axis& va = rig.vergence_axis();
  std::vector<CanTap::Event> emcy;
  ASSERT_TRUE(WaitUntil([&] {
    emcy = rig.tap->Events([&](const CanTap::Event& e) {
      return e.from_head && e.t >= t_kill && e.frame.id == 0x80u + va.node && e.frame.dlc >= 2 &&
             U16(e.frame, 0) == 0x8130;
    });
    return !emcy.empty();
  }, 5.0)) << rig.Diagnostics();
  const double emcy_s = emcy.front().t - t_kill;
  std::cout << "vergence drive EMCY heartbeat error " << emcy_s << " s after the kill\n";
  EXPECT_LT(emcy_s, 1.5);  // drive consumer time 300 ms x time scale 5 = 0.3 s wall, + one heartbeat period
  EXPECT_TRUE(WaitForLog(*rig.head, "controller heartbeat lost", 2.0).has_value()) << rig.head->Log();
  // After the quick stop: 15 SDO reads 0.1 s apart, from 0.3 s after it (a
  // fixed schedule: "still" is a span over time).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<std::pair<double, double>> still;
  for (int i = 0; i < 15; ++i) {
    const auto sw = rig.tap->SdoRead(va.node, can::cia402::kStatusword, 0);
    const auto pos = rig.tap->SdoRead(va.node, 0x6064, 0);
    ASSERT_TRUE(sw && pos) << "the drive did not answer an SDO read\n" << rig.Diagnostics();
    const auto state = can::cia402::DecodeState(static_cast<uint16_t>(*sw));
    EXPECT_NE(state, can::cia402::State::kOperationEnabled) << "statusword 0x" << std::hex << *sw;
    still.emplace_back(Now(), static_cast<int32_t>(*pos) / va.counts_per_deg);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_LT(Span(still), 0.005) << "the vergence axis moved after the quick stop";
  std::cout << "vergence axis after the quick stop: " << still.size() << " SDO reads over "
            << still.back().first - still.front().first << " s, span " << Span(still) << " deg, state "
            << can::cia402::ToString(can::cia402::DecodeState(
                   static_cast<uint16_t>(*rig.tap->SdoRead(va.node, can::cia402::kStatusword, 0))))
            << "\n";
}

// Re-planned after the scheduler's notice at `t_notice`: the anytime task is
// served in grants issued after it; no new grant for the dead task. When the
// check ended: `*t_checked`.
void ExpectReplannedWithoutTheDeadTask(Rig& rig, double t_notice, double* t_checked) {
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.anytime, t_notice + 1.5); }, 10.0)) << rig.Diagnostics();
  *t_checked = Now();
  for (const auto& g : rig.obs->Grants(rig.vergence, t_notice + 0.1)) {
    EXPECT_FALSE(g.sample.revision() == 0 && g.sample.cycles() > 0)
        << "a new grant " << dds::ToString(g.sample.id()) << " for the dead task " << g.t - t_notice
        << " s after the notice";
  }
  std::cout << "anytime task served after the notice; dead task: no new grant in " << *t_checked - t_notice
            << " s\n";
}

// Restart at `t_restart`: the component republishes its profiles and is served again.
void ExpectARestartedComponentServed(Rig& rig, double t_restart) {
  std::set<std::string> old_writers;
  for (const auto& p : rig.obs->Profiles(rig.vergence)) old_writers.insert(p.writer);
  rig.StartComponent();
  double t_profiles = 0;
  ASSERT_TRUE(WaitUntil([&] {
    for (const auto& p : rig.obs->Profiles(rig.vergence, t_restart))
      if (!old_writers.count(p.writer)) {
        t_profiles = p.t;
        return true;
      }
    return false;
  }, 30.0)) << "no profile from the restarted component\n" << rig.Diagnostics();
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.vergence, t_restart); }, 20.0)) << rig.Diagnostics();
  double t_served = Now();
  for (const auto& g : rig.obs->Grants(rig.vergence, t_restart))
    if (auto o = rig.obs->OutcomeOf(g.sample.id())) t_served = std::min(t_served, o->t);
  // The first grants may run invalid cycles (no fresh frame yet): wait for a move.
  EXPECT_TRUE(WaitUntil([&] { return !rig.SetPoints(rig.vergence_axis(), t_restart, Now()).empty(); }, 10.0))
      << "no set-point from the restarted component\n" << rig.Diagnostics();
  std::cout << "restarted component: profiles after " << t_profiles - t_restart << " s, first outcome of a new grant "
            << t_served - t_restart << " s after the restart\n";
}

// A restart faster than the lease (as a supervisor does it): SIGKILL and
// start again at once. The new instance's profiles may reach the scheduler
// before the old instance's writers are declared lost (`lost`, the
// scheduler's log line); their loss must not take the new instance for dead
// (it did before the fix in components/scheduler/scheduler_process.cpp). It
// is served 2 s after.
void ExpectAQuickRestartServed(Rig& rig, const std::string& lost) {
  rig.component->Kill();
  const double t_quick = Now();
  rig.StartComponent();
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.vergence, t_quick + 2.0); }, 20.0)) << rig.Diagnostics();
  const std::string log = rig.scheduler->Log();
  const size_t first_loss = log.find(lost);
  const size_t second_loss = log.find(lost, first_loss + 1);
  std::cout << "quick restart: served again " << Now() - t_quick << " s after the kill; the scheduler "
            << (second_loss == std::string::npos ? "never took the task for dead" : "took the task for dead, then back")
            << "\n";
}

TEST(FaultsProcesses, ComponentKilledMidGrantIsNoticedDrivesStopAndARestartIsServed) {
  Rig rig("component");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  std::cout << "both tasks served after " << Now() - t_start << " s\n";

  // Kill in the middle of a grant: a vergence grant without its outcome yet,
  // for which the component has just sent a new set-point to the drive.
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.component, SIGKILL, &signalled));
  const double t_kill = signalled.at_s;
  const dds::msg::CycleGrant& victim = signalled.grant;
  rig.component->Kill();  // reap
  std::cout << "component killed during grant " << dds::ToString(victim.id()) << " (" << victim.cycles()
            << " cycles)\n";

  // The scheduler notices within the lease.
  const std::string lost = "msg=\"liveliness lost\" task=" + rig.vergence;
  const auto t_notice = WaitForLog(*rig.scheduler, lost, 5.0);
  ASSERT_TRUE(t_notice.has_value()) << rig.Diagnostics();
  const double notice_s = *t_notice - t_kill;
  EXPECT_LT(notice_s, kNoticeBoundS);
  std::cout << "scheduler noticed the dead component after " << notice_s << " s\n";

  ASSERT_NO_FATAL_FAILURE(ExpectTheDrivesQuickStop(rig, t_kill));
  EXPECT_FALSE(rig.obs->OutcomeOf(victim.id()).has_value()) << "the victim grant was finished before the kill";
  double t_restart = 0;
  ASSERT_NO_FATAL_FAILURE(ExpectReplannedWithoutTheDeadTask(rig, *t_notice, &t_restart));
  ASSERT_NO_FATAL_FAILURE(ExpectARestartedComponentServed(rig, t_restart));
  ASSERT_NO_FATAL_FAILURE(ExpectAQuickRestartServed(rig, lost));
  EXPECT_TRUE(rig.scheduler->Running());
  EXPECT_TRUE(rig.task->Running());
  EXPECT_TRUE(rig.head->Running());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 2

// The scheduler killed at `t_kill` while `running` was under way: grants
// issued before the kill still run (the component needs no scheduler for
// them); every one of them gets its outcome, the first ones included (the
// scheduler grants a task only once its grant writer matched the task's grant
// reader; before that fix a grant issued just as the component published its
// profiles could miss the reader). The last of those outcomes: `*t_last`.
void ExpectTheOldGrantsFinished(Rig& rig, double t_kill, const dds::msg::CycleGrant& running, double* t_last) {
  const size_t moves_before = rig.SetPoints(rig.vergence_axis(), 0, t_kill).size();
  EXPECT_GT(moves_before, 0u);  // the tap does see moves when there are grants
  const auto issued = rig.obs->Grants(rig.vergence);
  *t_last = t_kill;
  ASSERT_TRUE(WaitUntil([&] {
    *t_last = t_kill;
    for (const auto& g : issued) {
      if (g.sample.cycles() == 0) continue;
      const auto o = rig.obs->OutcomeOf(g.sample.id());
      if (!o) return false;  // a grant revoked before it started has its outcome too
      *t_last = std::max(*t_last, o->t);
    }
    return true;
  }, 15.0)) << rig.Diagnostics();
  // The grant under way was finished without a scheduler: its outcome came after the kill.
  const auto finished = rig.obs->OutcomeOf(running.id());
  ASSERT_TRUE(finished.has_value());
  EXPECT_GT(finished->t, t_kill);
  std::cout << "scheduler killed during grant " << dds::ToString(running.id()) << " (" << running.cycles()
            << " cycles, " << moves_before << " set-points before the kill); its outcome " << finished->t - t_kill
            << " s after the kill (executed " << finished->sample.cycles_executed() << "), last outcome of the old "
            << "scheduler's grants " << *t_last - t_kill << " s after the kill\n";
}

// Nothing moves without a grant: from `w0` to `w1` (3 s; a fixed window:
// the claim is that nothing happens in it) no set-point, axes still; the
// tasks keep their state: processes up, drives still enabled. The drives stay
// enabled (no heartbeat lost) -- unless the host itself stalled for longer
// than the heartbeat tolerance (0.3 s wall), which cuts the link both ways
// and is no fault of the processes: then only the other claims (nothing
// moves, everyone up, served again) are checked, and `*host_stalled` is set.
void ExpectNothingMovesWithoutAScheduler(Rig& rig, double w0, double w1, bool* host_stalled) {
  std::this_thread::sleep_for(std::chrono::duration<double>(w1 - Now() + 0.05));
  for (const Axis& a : rig.axes) {
    const auto pos = rig.Positions(a, w0, w1);
    EXPECT_GE(pos.size(), 20u) << a.name << ": too few position reports to tell";
    EXPECT_LT(Span(pos), 0.005) << a.name << " moved without a grant";
    EXPECT_TRUE(rig.SetPoints(a, w0, w1).empty()) << a.name << ": set-point sent without a grant";
    std::cout << a.name << ": " << pos.size() << " position reports in " << w1 - w0 << " s without a scheduler, span "
              << Span(pos) << " deg, set-points " << rig.SetPoints(a, w0, w1).size() << "\n";
  }
  EXPECT_TRUE(rig.obs->Telemetry(rig.vergence, w0).empty());
  EXPECT_TRUE(rig.obs->Outcomes(rig.vergence, w0).empty());
  EXPECT_TRUE(rig.component->Running()) << rig.Diagnostics();
  EXPECT_TRUE(rig.task->Running()) << rig.Diagnostics();
  EXPECT_TRUE(rig.head->Running()) << rig.Diagnostics();
  const double stall = rig.LinkStall(rig.started_s + 5.0, w1);
  *host_stalled = stall > 0.25;
  if (*host_stalled) {
    std::cout << "NOTE: the CAN link was silent for " << stall
              << " s (the host stalled): drive-state checks skipped\n";
    return;
  }
  const auto sw = rig.tap->Events([&](const CanTap::Event& e) {
    return e.from_head && e.t >= w0 && e.frame.id == 0x180u + rig.vergence_axis().node && e.frame.dlc >= 2;
  });
  ASSERT_FALSE(sw.empty());
  EXPECT_EQ(can::cia402::DecodeState(U16(sw.back().frame, 0)), can::cia402::State::kOperationEnabled);
  EXPECT_EQ(rig.head->Log().find("controller heartbeat lost"), std::string::npos) << rig.head->Log();
}

TEST(FaultsProcesses, SchedulerKilledNoAxisMovesTasksKeepStateAndResumeWithANewScheduler) {
  Rig rig("scheduler");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  const uint64_t epoch1 = EpochOf(rig.obs->Grants(rig.vergence));

  // Kill the scheduler while a vergence grant is under way (started, a
  // set-point just sent, no outcome yet).
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.scheduler, SIGKILL, &signalled));
  const double t_kill = signalled.at_s;
  rig.scheduler->Kill();
  double t_last = t_kill;
  ASSERT_NO_FATAL_FAILURE(ExpectTheOldGrantsFinished(rig, t_kill, signalled.grant, &t_last));
  const double w0 = std::max(Now(), t_last + 0.2), w1 = w0 + 3.0;
  bool host_stalled = false;
  ASSERT_NO_FATAL_FAILURE(ExpectNothingMovesWithoutAScheduler(rig, w0, w1, &host_stalled));

  // A new scheduler: grants flow again (a new epoch) and outcomes arrive.
  const double t_new = Now();
  rig.StartScheduler();
  ASSERT_TRUE(WaitUntil([&] { return rig.BothServed(t_new); }, 30.0)) << rig.Diagnostics();
  const uint64_t epoch2 = EpochOf(rig.obs->Grants(rig.vergence, t_new));
  EXPECT_NE(epoch2, epoch1);
  double first = 1e9;
  for (const auto& t : {rig.vergence, rig.anytime})
    for (const auto& g : rig.obs->Grants(t, t_new))
      if (auto o = rig.obs->OutcomeOf(g.sample.id())) first = std::min(first, o->t);
  std::cout << "new scheduler (epoch " << epoch2 << ", old " << epoch1 << "): first outcome " << first - t_new
            << " s after its start, both tasks served " << Now() - t_new << " s after\n";
  if (!host_stalled) EXPECT_FALSE(rig.SetPoints(rig.vergence_axis(), t_new, Now()).empty());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 2b

// The CAN link cut for 0.6 s (both ways): the drives lose the controller's
// heartbeat and quick-stop, the component loses the drives' heartbeats. Once
// the link is back the component must move the head again: it did not before
// the fix in components/vergence_component/vergence_app.cpp (a lost heartbeat
// stays a fault of the axis until it boots again; a fault reset does not
// clear it, so every later set-point was refused).
TEST(FaultsProcesses, CanLinkCutBrieflyTheComponentMovesTheHeadAgain) {
  Rig rig("cut");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  const Axis& va = rig.vergence_axis();
  const double t_cut = Now();
  rig.tap->Cut(0.6);
  ASSERT_TRUE(WaitForLog(*rig.head, "controller heartbeat lost", 5.0).has_value()) << rig.Diagnostics();
  ASSERT_TRUE(WaitForLog(*rig.component, "heartbeat lost", 5.0).has_value()) << rig.Diagnostics();
  const double t_back = t_cut + 0.6;
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, t_back - Now())));
  // Served again: a grant received after the link came back, with executed
  // cycles, and set-points on the bus.
  auto moved_again = [&] {
    if (rig.SetPoints(va, t_back, Now()).empty()) return false;
    for (const auto& g : rig.obs->Grants(rig.vergence, t_back))
      if (auto o = rig.obs->OutcomeOf(g.sample.id()); o && o->sample.cycles_executed() > 0) return true;
    return false;
  };
  ASSERT_TRUE(WaitUntil(moved_again, 20.0)) << rig.Diagnostics();
  double first = Now();
  for (const auto& e : rig.SetPoints(va, t_back, Now())) first = std::min(first, e.t);
  std::cout << "link cut 0.6 s: first set-point " << first - t_back << " s after it came back\n";
  EXPECT_TRUE(rig.component->Running() && rig.scheduler->Running() && rig.head->Running());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 3

// Raw Fast DDS participants (none of verge_dds's writers) and random-bytes
// types: tests/dds/dds_test_util.h. The loopback profile they use is loaded by
// the Observer's participant.
using dds::testing::RandomBytesType;
using dds::testing::RawParticipant;

template <class T>
int WriteRandomPayloads(fdds::DataWriter* w, std::mt19937& rng, int n) {
  const uint32_t size = typename dds::TopicTraits<T>::PubSubType().m_typeSize;
  RandomBytesType::Sample s;
  int written = 0;
  for (int i = 0; i < n; ++i) {
    s.bytes.resize(4 + rng() % std::min<uint32_t>(size, 2048));
    for (auto& b : s.bytes) b = static_cast<uint8_t>(rng());
    if (i % 2 == 0) s.bytes[0] = 0, s.bytes[1] = 1, s.bytes[2] = 0, s.bytes[3] = 0;  // CDR little endian header
    written += w->write(&s) ? 1 : 0;
  }
  return written;
}

dds::msg::CycleGrant Grant(const std::string& task, uint64_t epoch, uint64_t seq, uint32_t revision, int cycles) {
  dds::msg::CycleGrant g;
  g.id(dds::MakeGrantId(epoch, seq));
  g.revision(revision);
  g.task(task);
  g.cycles(static_cast<uint16_t>(cycles));
  const double now = UnixTimeNow();
  g.start_unix_s(now + 0.05);
  g.period_s(0.7 / kTimeScale);
  g.deadline_unix_s(0.0);
  g.issued_at_unix_s(now);
  return g;
}

// Alike dds/dds_test_util.h's MakeBudget on purpose: a flat profile (success
// 0.5 at every k) that the garbage cases then spoil field by field.
dds::msg::PerformanceProfile Profile(const std::string& task, int k_max) {
  dds::msg::PerformanceProfile p;
  p.task(task);
  p.policy("specialised");
  p.condition("");
  p.serving(true);
  p.computed_at_unix_s(UnixTimeNow());
  p.column_px(8.0);
  for (int k = 1; k <= k_max; ++k) {
    dds::msg::BudgetStats b;
    b.k(static_cast<uint16_t>(k));
    b.success_rate(0.5);
    b.success_ci_low(0.4);
    b.success_ci_high(0.6);
    b.sigma_c(1.0);
    b.sigma_c_ci_low(0.5);
    b.sigma_c_ci_high(1.5);
    b.accuracy_bin_cols(1.0);
    b.cycle_mean_s(0.5);
    b.cycle_p50_s(0.5);
    b.cycle_p90_s(0.6);
    b.cycle_max_s(0.7);
    b.trials(10);
    p.budgets().push_back(b);
  }
  return p;
}

// Alike dds/dds_test_util.h's MakeRequest on purpose: no required success rate
// (Profile() promises 0.5 at every k), and the garbage cases spoil its fields.
dds::msg::CycleRequest Request(const std::string& task) {
  dds::msg::CycleRequest r;
  r.task(task);
  r.max_cycles(5);
  r.wanted_cycles(3);
  r.min_cycles(1);
  r.weight(1.0);
  r.sent_at_unix_s(UnixTimeNow());
  return r;
}

dds::msg::TaskOutcome Outcome(const std::string& task, uint64_t epoch, uint64_t seq) {
  dds::msg::TaskOutcome o;
  o.grant_id(dds::MakeGrantId(epoch, seq));
  o.task(task);
  o.cycles_executed(1);
  o.finished_at_unix_s(UnixTimeNow());
  return o;
}

template <class T>
void WriteOrFail(fdds::DataWriter* w, T sample) {
  ASSERT_TRUE(w->write(&sample));
}

// A grant to the component with one defect, and what the component's log must say.
struct BadGrant {
  dds::msg::CycleGrant g;
  std::string reason;
};

// The garbage test's participants, writers and samples, shared by its steps.
struct Garbage {
  explicit Garbage(Rig& r) : rig(r), v(r.vergence) {}

  Rig& rig;
  const std::string v;  // the component's task
  uint64_t epoch = 0;    // the real scheduler's
  uint64_t foreign = 0;  // an epoch of valid grants that are not the scheduler's
  double t_garbage = 0, t_after = 0;
  // (a) Other types under the project's topic names.
  std::unique_ptr<RawParticipant> wrong_owner;
  std::vector<fdds::DataWriter*> wrong_writers;
  // (b), (c) The right type names.
  std::unique_ptr<RawParticipant> raw_owner;
  fdds::DataWriter *grants = nullptr, *profiles = nullptr, *requests = nullptr, *outcomes = nullptr,
                   *frames = nullptr;
  std::vector<BadGrant> bad_grants;
  dds::msg::CycleGrant later;  // valid, not the scheduler's, starting an hour from now
};

// What the component's and the scheduler's logs must say.
struct Needles {
  std::vector<std::string> component, scheduler;
};

// (a) Other types under the project's topic names: never matched.
void WriteOtherTypesUnderTheTopicNames(Garbage& g) {
  using namespace dds::msg;
  g.wrong_owner = std::make_unique<RawParticipant>(g.rig.domain);
  RawParticipant& wrong = *g.wrong_owner;
  g.wrong_writers = {
      wrong.Writer(fdds::TypeSupport(new CycleRequestPubSubType()), "verge/cycle_grant", "cycle_request.writer"),
      wrong.Writer(fdds::TypeSupport(new TaskOutcomePubSubType()), "verge/performance_profile", "task_outcome.writer"),
      wrong.Writer(fdds::TypeSupport(new CycleGrantPubSubType()), "verge/task_outcome", "cycle_grant.writer"),
      wrong.Writer(fdds::TypeSupport(new CycleGrantPubSubType()), "verge/stereo_frame", "cycle_grant.writer"),
      wrong.Writer(fdds::TypeSupport(new PerformanceProfilePubSubType()), "verge/cycle_request",
                   "performance_profile.writer")};
  for (auto* w : g.wrong_writers) ASSERT_NE(w, nullptr);
  g.t_garbage = Now();
  for (int i = 0; i < 20; ++i) {
    auto r = Request(g.v);
    g.wrong_writers[0]->write(&r);
    auto o = Outcome(g.v, g.epoch, 1);
    g.wrong_writers[1]->write(&o);
    auto grant = Grant(g.v, g.epoch, 1, 0, 3);
    g.wrong_writers[2]->write(&grant);
    g.wrong_writers[3]->write(&grant);
    auto p = Profile(g.v, 5);
    g.wrong_writers[4]->write(&p);
  }
}

// (b), (c): writers of the right type names, once every reader matched.
void OpenWritersOfTheRightTypes(Garbage& g) {
  using namespace dds::msg;
  g.raw_owner = std::make_unique<RawParticipant>(g.rig.domain);
  RawParticipant& raw = *g.raw_owner;
  g.grants = raw.Writer(fdds::TypeSupport(new CycleGrantPubSubType()), "verge/cycle_grant", "cycle_grant.writer");
  g.profiles = raw.Writer(fdds::TypeSupport(new PerformanceProfilePubSubType()), "verge/performance_profile",
                          "performance_profile.writer");
  g.requests =
      raw.Writer(fdds::TypeSupport(new CycleRequestPubSubType()), "verge/cycle_request", "cycle_request.writer");
  g.outcomes =
      raw.Writer(fdds::TypeSupport(new TaskOutcomePubSubType()), "verge/task_outcome", "task_outcome.writer");
  g.frames = raw.Writer(fdds::TypeSupport(new StereoFramePubSubType()), "verge/stereo_frame", "stereo_frame.writer");
  ASSERT_TRUE(g.grants && g.profiles && g.requests && g.outcomes && g.frames);
  // Volatile topics: wait until every reader matched (grants: the component,
  // the anytime task, the observer; profiles and outcomes: the scheduler, the
  // observer; requests: the scheduler; frames: the component).
  ASSERT_TRUE(WaitUntil([&] {
    return RawParticipant::Matched(g.grants) >= 3 && RawParticipant::Matched(g.outcomes) >= 2 &&
           RawParticipant::Matched(g.profiles) >= 2 && RawParticipant::Matched(g.requests) >= 1 &&
           RawParticipant::Matched(g.frames) >= 1;
  }, 20.0)) << "matched readers: grants " << RawParticipant::Matched(g.grants) << ", outcomes "
            << RawParticipant::Matched(g.outcomes) << ", profiles " << RawParticipant::Matched(g.profiles)
            << ", requests " << RawParticipant::Matched(g.requests) << ", frames "
            << RawParticipant::Matched(g.frames) << "\n"
            << g.rig.Diagnostics();
}

// Grants to the component, each with its own defect.
void WriteDefectiveGrants(Garbage& g) {
  using dds::msg::CycleGrant;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::string bad_name(64, '\x01');
  auto add = [&](std::function<void(CycleGrant&)> f, std::string reason) {
    CycleGrant grant = Grant(g.v, g.epoch, 900000 + g.bad_grants.size(), 0, 2);
    f(grant);
    g.bad_grants.push_back({grant, std::move(reason)});
  };
  add([&](CycleGrant& c) { c.period_s(nan); }, "period_s: NaN");
  add([&](CycleGrant& c) { c.period_s(-1); }, "period_s: -1 outside");
  add([&](CycleGrant& c) { c.start_unix_s(inf); }, "start_unix_s: +inf");
  add([&](CycleGrant& c) { c.start_unix_s(UnixTimeNow() - 3600); }, "s in the past, more than one period");
  add([&](CycleGrant& c) { c.start_unix_s(1e300); }, "start_unix_s: more than a day ahead");
  add([&](CycleGrant& c) { c.cycles(65535); }, "cycles: 65535 exceeds the maximum 1000");
  add([&](CycleGrant& c) { c.cycles(0); }, "cycles: 0 in the first revision");
  add([&](CycleGrant& c) { c.task(bad_name); }, "task: character 0 (byte 0x01)");
  add([&](CycleGrant& c) { c.issued_at_unix_s(nan); }, "issued_at_unix_s: NaN");
  add([&](CycleGrant& c) { c.deadline_unix_s(c.start_unix_s() - 1); }, "deadline_unix_s: before start_unix_s");
  for (const auto& b : g.bad_grants) ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, b.g));
}

// Valid grants the component must ignore or refuse: an unknown task (at the
// 64-character bound), and one grant of a foreign epoch repeated and revised
// out of order: this participant is not the scheduler's, so none of them is
// served (grants.scheduler_participant, docs/COMPONENTS.md).
void WriteGrantsNotFromTheScheduler(Garbage& g) {
  const std::string long_name(64, 'z');
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, Grant(long_name, g.epoch, 1, 0, 3)));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, Grant("ghost-" + g.rig.sfx, g.epoch, 2, 0, 3)));
  g.foreign = (1ull << 40) + static_cast<uint64_t>(::getpid());
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, Grant(g.v, g.foreign, 1, 0, 2)));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, Grant(g.v, g.foreign, 1, 0, 2)));  // repeated
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, Grant(g.v, g.foreign, 1, 3, 1)));  // shortened to 1
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, Grant(g.v, g.foreign, 1, 2, 2)));  // older than 3
  // A valid grant that starts an hour from now (the validator allows up to a
  // day ahead): it must wait without holding up the real grants.
  g.later = Grant(g.v, g.foreign + 1, 1, 0, 2);
  g.later.start_unix_s(UnixTimeNow() + 3600);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.grants, g.later));
}

// Profiles, requests and outcomes to the scheduler; stereo frames (a wrong
// size, a NaN exposure) to the component.
void WriteBadSamplesToSchedulerAndCamera(Garbage& g) {
  using namespace dds::msg;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::string& sfx = g.rig.sfx;
  auto nan_profile = Profile("nanp-" + sfx, 4);
  nan_profile.budgets()[1].success_rate(nan);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.profiles, nan_profile));
  auto inf_profile = Profile("infp-" + sfx, 4);
  inf_profile.computed_at_unix_s(inf);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.profiles, inf_profile));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.profiles, Profile("hugep-" + sfx, 64)));  // K = 64 > the scheduler's 16
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.profiles, Profile(std::string(64, '\x01'), 4)));
  auto nan_weight = Request("nanw-" + sfx);
  nan_weight.weight(nan);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.requests, nan_weight));
  auto inf_deadline = Request("infd-" + sfx);
  inf_deadline.deadline_unix_s(inf);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.requests, inf_deadline));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.requests, Request("ghost-" + sfx)));  // no profile, ever
  auto nan_utility = Outcome(g.v, g.epoch, 1);
  nan_utility.utility(nan);
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.outcomes, nan_utility));
  auto bad_failure = Outcome(g.v, g.epoch, 1);
  bad_failure.failure(std::string(128, '\x07'));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.outcomes, bad_failure));
  ASSERT_NO_FATAL_FAILURE(WriteOrFail(g.outcomes, Outcome(g.v, g.epoch, 987654321)));  // a grant never issued
  auto frame = std::make_unique<StereoFrame>();
  frame->width(640);
  frame->height(480);
  frame->left_exposure_unix_s(UnixTimeNow());
  frame->right_exposure_unix_s(UnixTimeNow());
  ASSERT_TRUE(g.frames->write(frame.get()));
  frame->width(kFrameWidth);
  frame->left_exposure_unix_s(nan);
  ASSERT_TRUE(g.frames->write(frame.get()));
}

// What the rejections of the samples above log. A reader logs its first 20
// rejections in full, then every 1000th (dds/endpoint.h): these must come
// before the flood's.
Needles SpecificRejections(const Garbage& g) {
  Needles n;
  for (const auto& b : g.bad_grants) n.component.push_back(b.reason);
  const std::string f = std::to_string(g.foreign);
  n.component.insert(n.component.end(),
                     {"msg=\"rejected sample\" topic=verge/cycle_grant", "grant " + f + ":1 rev 0 rejected",
                      "grant " + f + ":1 rev 3 rejected", "not the scheduler participant 'scheduler'",
                      "msg=\"rejected sample\" topic=verge/stereo_frame", "width x height: 640 x 480",
                      "left_exposure_unix_s: NaN"});
  n.scheduler = {"budgets[1].success_rate: NaN",
                 "computed_at_unix_s: +inf",
                 "budgets: 64 exceeds the maximum 16",
                 "task: character 0 (byte 0x01)",
                 "weight: NaN",
                 "deadline_unix_s: +inf",
                 "msg=\"rejected request\" task=ghost-" + g.rig.sfx + " reason=\"unknown task",
                 "utility: NaN",
                 "failure: byte 0 (0x07) is not printable ASCII",
                 // Outcomes for the component's task from this participant: conflicts (task owners).
                 "msg=conflict kind=outcome task=" + g.v + " participant="};
  return n;
}

// What the flood's random payloads log.
Needles FloodRejections() {
  return {{"msg=\"undecodable sample\" type=" + std::string(dds::msg::CycleGrantPubSubType().getName())},
          {"msg=\"undecodable sample\" type=" + std::string(dds::msg::TaskOutcomePubSubType().getName())}};
}

bool AllLogged(const ChildProcess& c, const std::vector<std::string>& needles) {
  const std::string log = c.Log();
  for (const auto& n : needles)
    if (log.find(n) == std::string::npos) return false;
  return true;
}
bool AllLogged(const Rig& rig, const Needles& n) {
  return AllLogged(*rig.component, n.component) && AllLogged(*rig.scheduler, n.scheduler);
}

// A flood: random payloads under the right type names, and random values.
void Flood(Garbage& g) {
  using namespace dds::msg;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(9);
  RawParticipant bytes(g.rig.domain);
  auto* rg = bytes.Writer(fdds::TypeSupport(new RandomBytesType(CycleGrantPubSubType().getName(), 4096, false)),
                          "verge/cycle_grant", "cycle_grant.writer");
  auto* ro = bytes.Writer(fdds::TypeSupport(new RandomBytesType(TaskOutcomePubSubType().getName(), 4096, false)),
                          "verge/task_outcome", "task_outcome.writer");
  auto* rp =
      bytes.Writer(fdds::TypeSupport(new RandomBytesType(PerformanceProfilePubSubType().getName(), 65536, true)),
                   "verge/performance_profile", "performance_profile.writer");
  auto* rr = bytes.Writer(fdds::TypeSupport(new RandomBytesType(CycleRequestPubSubType().getName(), 4096, true)),
                          "verge/cycle_request", "cycle_request.writer");
  ASSERT_TRUE(rg && ro && rp && rr);
  ASSERT_TRUE(WaitUntil([&] {
    return RawParticipant::Matched(rg) >= 3 && RawParticipant::Matched(ro) >= 2 && RawParticipant::Matched(rp) >= 2 &&
           RawParticipant::Matched(rr) >= 1;
  }, 20.0)) << g.rig.Diagnostics();
  int n = 0;
  n += WriteRandomPayloads<CycleGrant>(rg, rng, 200);
  n += WriteRandomPayloads<TaskOutcome>(ro, rng, 200);
  n += WriteRandomPayloads<PerformanceProfile>(rp, rng, 100);
  n += WriteRandomPayloads<CycleRequest>(rr, rng, 100);
  EXPECT_GT(n, 500);
  std::uniform_real_distribution<double> any(-1e6, 1e6);
  for (int i = 0; i < 200; ++i) {
    CycleGrant grant = Grant(i % 2 ? g.v : "x" + std::to_string(i), rng(), rng(), static_cast<uint32_t>(rng()),
                             static_cast<int>(rng() % 2000));
    grant.period_s(i % 3 == 0 ? nan : any(rng));
    grant.start_unix_s(i % 5 == 0 ? -inf : UnixTimeNow() + any(rng));
    g.grants->write(&grant);
    TaskOutcome o = Outcome(i % 2 ? g.v : g.rig.anytime, rng(), rng());
    o.final_p_px(any(rng) * 10);
    o.utility(i % 4 == 0 ? inf : any(rng));
    g.outcomes->write(&o);
  }
  // Every reader has the flood before its writers go (all reliable): their
  // acknowledgements (within one heartbeat period, 3 s by default), not a
  // fixed wait; 10 s at most in all.
  const double acked_by = Now() + 10.0;
  for (auto* w : {rg, ro, rp, rr, g.grants, g.outcomes}) {
    const double left = std::max(0.0, acked_by - Now());
    w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(static_cast<long double>(left)));
  }
}

// The rejections are logged with their reasons.
void ExpectRejectionsLogged(Garbage& g) {
  Needles n = SpecificRejections(g);
  const Needles flood = FloodRejections();
  n.component.insert(n.component.end(), flood.component.begin(), flood.component.end());
  n.scheduler.insert(n.scheduler.end(), flood.scheduler.begin(), flood.scheduler.end());
  WaitUntil([&] { return AllLogged(g.rig, n); }, 10.0);
  const std::string cl = g.rig.component->Log(), sl = g.rig.scheduler->Log();
  for (const auto& s : n.component) EXPECT_NE(cl.find(s), std::string::npos) << "component log lacks: " << s;
  for (const auto& s : n.scheduler) EXPECT_NE(sl.find(s), std::string::npos) << "scheduler log lacks: " << s;
  if (::testing::Test::HasFailure()) std::cout << g.rig.Diagnostics();
}

// The garbage participants leave. Their writers sent samples naming the
// real tasks (outcomes the scheduler refused): their going away must not
// make the scheduler take a real task for dead (it did, before the fix in
// components/scheduler/scheduler_process.cpp: a task is lost with the last
// of its own writers, and a writer is its own once the core accepted one of
// its samples). Real grants keep being served: both tasks, the same
// scheduler epoch, for longer than the lease of the participants that left.
void ExpectServedAfterTheGarbageLeaves(Garbage& g) {
  Rig& rig = g.rig;
  for (auto* w : g.wrong_writers) EXPECT_EQ(RawParticipant::Matched(w), 0) << w->get_topic()->get_name();
  g.wrong_owner.reset();
  g.raw_owner.reset();
  const double t_left = Now();
  ASSERT_TRUE(WaitUntil([&] { return rig.BothServed(g.t_after, g.epoch); }, 20.0)) << rig.Diagnostics();
  std::cout << "both tasks served again " << Now() - g.t_after << " s after the garbage\n";
  ASSERT_TRUE(WaitUntil([&] { return rig.BothServed(t_left + 2.0, g.epoch); }, 20.0)) << rig.Diagnostics();
  EXPECT_EQ(rig.scheduler->Log().find("msg=\"liveliness lost\" task=" + g.v), std::string::npos)
      << rig.Diagnostics();
  // The foreign-epoch grant, valid but not the scheduler's, was not executed: no outcome.
  int foreign_outcomes = 0;
  for (const auto& o : rig.obs->Outcomes(g.v))
    if (o.sample.grant_id().epoch() == g.foreign) ++foreign_outcomes;
  EXPECT_EQ(foreign_outcomes, 0);
  EXPECT_FALSE(rig.obs->OutcomeOf(g.later.id()).has_value()) << "the grant an hour ahead ran already";
}

// Counters at a clean stop.
void ExpectCountersAtACleanStop(Garbage& g) {
  Rig& rig = g.rig;
  rig.scheduler->Signal(SIGTERM);
  rig.component->Signal(SIGTERM);
  const auto s = rig.scheduler->Wait(10.0), c = rig.component->Wait(10.0);
  ASSERT_TRUE(s && c) << rig.Diagnostics();
  EXPECT_TRUE(WIFEXITED(*s) && WEXITSTATUS(*s) == 0) << rig.Diagnostics();
  EXPECT_TRUE(WIFEXITED(*c) && WEXITSTATUS(*c) == 0) << rig.Diagnostics();
  // The grant an hour ahead, not the scheduler's, was never queued: no outcome
  // at the stop either. A fixed wait: the component has exited, so no later
  // sample of it can show that an outcome written at its stop has arrived.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_FALSE(rig.obs->OutcomeOf(g.later.id()).has_value());
  std::smatch m;
  const std::string sl = rig.scheduler->Log(), cl = rig.component->Log();
  ASSERT_TRUE(std::regex_search(
      sl, m, std::regex("rejected_samples=(\\d+) rejected_by_core=(\\d+) grant_reader_waits=\\d+ conflicts=(\\d+)")))
      << sl.substr(sl.size() > 2000 ? sl.size() - 2000 : 0);
  const int rejected_samples = std::stoi(m[1]), rejected_by_core = std::stoi(m[2]), conflicts = std::stoi(m[3]);
  EXPECT_GE(rejected_samples, 10);
  EXPECT_GE(rejected_by_core, 1);  // the ghost's request
  EXPECT_GE(conflicts, 2);         // the raw participant's outcomes for the component's task
  ASSERT_TRUE(std::regex_search(cl, m, std::regex("stopped grants=(\\d+) ignored=(\\d+)"))) << cl;
  const int ignored = std::stoi(m[2]);
  EXPECT_GE(ignored, 2);  // the unknown tasks (plus the anytime task's grants)
  ASSERT_TRUE(std::regex_search(cl, m, std::regex("stopped grants=\\d+ ignored=\\d+ rejected=(\\d+)"))) << cl;
  EXPECT_GE(std::stoi(m[1]), 5);  // the foreign grant's four revisions and the one an hour ahead
  const std::regex rej("msg=\"rejected sample\" topic=verge/cycle_grant rejected=(\\d+)");
  int component_rejected = 0;
  for (auto it = std::sregex_iterator(cl.begin(), cl.end(), rej); it != std::sregex_iterator(); ++it)
    component_rejected = std::max(component_rejected, std::stoi((*it)[1]));
  EXPECT_GE(component_rejected, static_cast<int>(g.bad_grants.size()));
  std::cout << "scheduler: rejected_samples=" << rejected_samples << " rejected_by_core=" << rejected_by_core
            << "; component: grant samples rejected (logged count) >= " << component_rejected
            << ", grants ignored=" << ignored << "\n";
}

TEST(FaultsProcesses, GarbageOnTheTopicsCrashesNothingIsRejectedAndRealGrantsAreServed) {
  Rig rig("garbage");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  Garbage g(rig);
  g.epoch = EpochOf(rig.obs->Grants(rig.vergence));
  ASSERT_NO_FATAL_FAILURE(WriteOtherTypesUnderTheTopicNames(g));
  ASSERT_NO_FATAL_FAILURE(OpenWritersOfTheRightTypes(g));
  ASSERT_NO_FATAL_FAILURE(WriteDefectiveGrants(g));
  ASSERT_NO_FATAL_FAILURE(WriteGrantsNotFromTheScheduler(g));
  ASSERT_NO_FATAL_FAILURE(WriteBadSamplesToSchedulerAndCamera(g));
  // The specific ones first (a reader logs its first 20 rejections in full):
  // waited for in the logs, not for a fixed time; one missing is reported by
  // ExpectRejectionsLogged.
  const Needles specific = SpecificRejections(g);
  WaitUntil([&] { return AllLogged(rig, specific); }, 10.0);
  ASSERT_NO_FATAL_FAILURE(Flood(g));
  g.t_after = Now();
  std::cout << "garbage written in " << g.t_after - g.t_garbage << " s\n";

  // Nothing crashed.
  ASSERT_TRUE(rig.component->Running()) << rig.Diagnostics();
  ASSERT_TRUE(rig.scheduler->Running()) << rig.Diagnostics();
  ASSERT_TRUE(rig.head->Running()) << rig.Diagnostics();
  ASSERT_TRUE(rig.task->Running()) << rig.Diagnostics();

  ExpectRejectionsLogged(g);
  ASSERT_NO_FATAL_FAILURE(ExpectServedAfterTheGarbageLeaves(g));
  ASSERT_NO_FATAL_FAILURE(ExpectCountersAtACleanStop(g));
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 5

// The head process dies (power loss of the head: cameras and drives at once)
// while a move of a vergence grant is under way. The component stays up and
// answers every grant it receives: the victim and every grant while the head
// is gone end without success, naming why; the anytime task keeps being
// served. A restarted sim_head (drives booting afresh, pre-operational) is
// brought back by the component: it boots the vergence drive again and moves
// the head in a later grant.
// Alike ComponentStoppedAndContinued... (6) on purpose: two scenarios, each spelled out step by step.
TEST(FaultsProcesses, SimHeadKilledMidGrantFailsItsGrantsByNameAndARestartedHeadIsServed) {
  Rig rig("head");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.head, SIGKILL, &signalled));
  const double t_kill = signalled.at_s;
  const dds::msg::CycleGrant& victim = signalled.grant;
  rig.head->Kill();  // reap

  // The victim's outcome comes back with the reason. (Its success bit may be
  // set: when the refused set-point was the first thing to fail, the final
  // match used a frame exposed after the last finished move, before the head died.)
  std::optional<Seen<dds::msg::TaskOutcome>> out;
  ASSERT_TRUE(WaitUntil([&] { return (out = rig.obs->OutcomeOf(victim.id())).has_value(); }, 15.0))
      << "no outcome for the grant under way when the head died\n" << rig.Diagnostics();
  EXPECT_FALSE(out->sample.failure().to_string().empty());
  std::cout << "grant " << dds::ToString(victim.id()) << " under way when sim_head died: outcome after "
            << out->t - t_kill << " s, success " << out->sample.success() << ", failure \""
            << out->sample.failure().to_string() << "\"\n";

  // While the head is gone: the anytime task is served, and every vergence
  // grant issued then gets an outcome without success.
  const double t_gone = Now();
  ASSERT_TRUE(WaitUntil([&] { return rig.Served(rig.anytime, t_gone); }, 15.0)) << rig.Diagnostics();
  // The grants issued in the 4 s after the kill: each answered (bounded: a
  // grant runs its ticks and the drive's boot attempt before it answers).
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, t_kill + 4.0 - Now())));
  std::vector<dds::msg::CycleGrant> issued;
  for (const auto& g : rig.obs->Grants(rig.vergence, t_kill + 0.1))
    if (g.sample.revision() == 0 && g.sample.cycles() > 0 && g.t <= t_kill + 4.0) issued.push_back(g.sample);
  auto unanswered = [&] {
    int n = 0;
    for (const auto& g : issued) n += !rig.obs->OutcomeOf(g.id());
    return n;
  };
  EXPECT_FALSE(issued.empty()) << "the scheduler granted nothing to the component while its head was gone";
  WaitUntil([&] { return unanswered() == 0; }, 20.0);
  const int pending = unanswered();
  int answered = 0;
  std::set<std::string> reasons;
  for (const auto& g : issued) {
    if (auto o = rig.obs->OutcomeOf(g.id())) {
      ++answered;
      EXPECT_FALSE(o->sample.success()) << dds::ToString(g.id()) << " succeeded without a head";
      EXPECT_FALSE(o->sample.failure().to_string().empty()) << dds::ToString(g.id()) << " failed without a reason";
      reasons.insert(o->sample.failure().to_string());
    }
  }
  EXPECT_EQ(pending, 0) << "grants without an outcome while the head was gone\n" << rig.Diagnostics();
  std::cout << "head gone " << Now() - t_kill << " s: " << answered << " vergence grants answered, failures:";
  for (const auto& r : reasons) std::cout << " \"" << r << "\"";
  std::cout << "\n";
  EXPECT_TRUE(rig.component->Running() && rig.scheduler->Running() && rig.task->Running());

  // A new head: the component boots the drive again and moves it.
  const double t_restart = Now();
  rig.StartHead();
  ASSERT_TRUE(WaitUntil([&] { return rig.MovedAgain(t_restart); }, 30.0))
      << "the component did not move the restarted head\n" << rig.Diagnostics();
  EXPECT_TRUE(rig.component->Log().find("booted again") != std::string::npos) << rig.component->Log();
  std::cout << "restarted sim_head: first set-point " << rig.FirstSetPoint(t_restart) - t_restart
            << " s after its start\n";
  std::cout << "wall time " << Now() - t_start << " s\n";
}

// ---------------------------------------------------------------- 6

// The component's process is stopped (SIGSTOP: a stalled host, a debugger)
// for 4 s while a move is under way, then continued. The scheduler takes the
// task for dead within the lease and serves the anytime task; the drives
// quick-stop on the lost controller heartbeat. Continued, the component
// answers the grant it was running, is taken back by the scheduler and moves
// the head again (booting the drive again first).
// Alike SimHeadKilledMidGrant... (5) on purpose: two scenarios, each spelled out step by step.
TEST(FaultsProcesses, ComponentStoppedAndContinuedIsTakenBackAndMovesTheHeadAgain) {
  Rig rig("stop");
  ASSERT_NO_FATAL_FAILURE(rig.StartServed());
  const double t_start = rig.started_s;
  Signalled signalled;
  ASSERT_NO_FATAL_FAILURE(SignalDuringAMove(rig, *rig.component, SIGSTOP, &signalled));
  const double t_stop = signalled.at_s;
  const dds::msg::CycleGrant& victim = signalled.grant;
  const std::string lost = "msg=\"liveliness lost\" task=" + rig.vergence;
  const auto t_notice = WaitForLog(*rig.scheduler, lost, 5.0);
  EXPECT_TRUE(t_notice.has_value()) << rig.Diagnostics();
  if (t_notice) {
    EXPECT_LT(*t_notice - t_stop, kNoticeBoundS);
    std::cout << "scheduler took the stopped component for dead after " << *t_notice - t_stop << " s\n";
  }
  EXPECT_TRUE(WaitForLog(*rig.head, "controller heartbeat lost", 3.0).has_value()) << rig.head->Log();
  const double t_gone = Now();
  EXPECT_TRUE(WaitUntil([&] { return rig.Served(rig.anytime, t_gone); }, 10.0)) << rig.Diagnostics();
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, t_stop + 4.0 - Now())));

  rig.component->Signal(SIGCONT);
  const double t_cont = Now();
  // Continued: the grant it was running is answered (late; the scheduler
  // keeps it or drops it as stale, but nothing hangs), the task is served
  // again and the head moves.
  EXPECT_TRUE(WaitUntil([&] { return rig.obs->OutcomeOf(victim.id()).has_value(); }, 15.0))
      << "the continued component never answered the grant it was running\n" << rig.Diagnostics();
  if (auto o = rig.obs->OutcomeOf(victim.id()))
    std::cout << "grant under way at the stop answered " << o->t - t_cont << " s after SIGCONT, success "
              << o->sample.success() << ", failure \"" << o->sample.failure().to_string() << "\"\n";
  ASSERT_TRUE(WaitUntil([&] { return rig.MovedAgain(t_cont); }, 30.0))
      << "the continued component did not move the head\n" << rig.Diagnostics();
  // How it came back: it noticed its own stall and wrote its profiles again
  // (the scheduler had forgotten it and would not get them again otherwise).
  EXPECT_TRUE(WaitForLog(*rig.component, "profiles written again", 5.0).has_value()) << rig.component->Log();
  std::cout << "continued component: first set-point " << rig.FirstSetPoint(t_cont) - t_cont << " s after SIGCONT\n";
  EXPECT_TRUE(rig.component->Running() && rig.scheduler->Running() && rig.task->Running() && rig.head->Running());
  std::cout << "wall time " << Now() - t_start << " s\n";
}

}  // namespace
}  // namespace verge::faults
