// Our Fast DDS endpoints (src/dds, participant profile `loopback`) against a
// Cyclone DDS peer (cyclone_peer.c, types from idlc on the same idl/ files,
// deploy/qos/cyclonedds.xml), on a private domain over UDP on 127.0.0.1.
//
// Fast DDS -> Cyclone: two PerformanceProfile instances, one written before
// the peer exists (transient-local), and a CycleGrant in answer to the peer's
// CycleRequest; the peer compares every field and exits 1 on a difference.
// Cyclone -> Fast DDS: a CycleRequest, a TaskOutcome, a PerformanceProfile and
// a VergenceTelemetry (best effort, an enum) that our validating Reader<T>
// must accept, compared field by field here.
// Then the peer's departure must be noticed without relying on its dispose
// message: clean exit (endpoints deleted) and SIGKILL (participant lease only).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "dds/dds_test_util.h"
#include "dds/endpoint.h"
#include "support/child_process.h"

namespace verge::dds {
namespace {

// Alike dds/test_liveliness.cpp on purpose: each file names the helpers it uses.
using Clock = std::chrono::steady_clock;
using testing::TestDomain;
using testing::TestTask;
using testing::WaitUntil;
using verge::testing::ExitCode;

constexpr double kComputedAt = 1700000000.25;  // cyclone_peer.c: COMPUTED_AT
constexpr const char* kConditional = "pbin=2,nb=1";

// Budget k of a profile as cyclone_peer.c's ExpectedBudget() expects it:
// MakeBudget's but for the histogram and the trials.
msg::BudgetStats InteropBudget(int k) {
  msg::BudgetStats b = testing::MakeBudget(k);
  b.accuracy_hist_min_bin(-2 - k);
  b.accuracy_bin_cols(1.0 / (8 * k));
  std::vector<uint32_t> hist;
  for (int c = 0; c < k + 2; ++c) hist.push_back(c + 1 == k + 2 ? 10u * static_cast<uint32_t>(k) : c + 1u);
  b.accuracy_hist(hist);
  b.trials(100u + static_cast<uint32_t>(k));
  return b;
}

msg::PerformanceProfile InteropProfile(const std::string& task, bool conditional) {
  msg::PerformanceProfile p;
  p.task(task);
  p.policy("specialised");
  p.condition(conditional ? kConditional : "");
  p.serving(!conditional);
  p.computed_at_unix_s(kComputedAt + (conditional ? 1.0 : 0.0));
  p.column_px(conditional ? 16.0 : 8.0);
  for (int k = 1; k <= (conditional ? 3 : 5); ++k) p.budgets().push_back(InteropBudget(k));
  return p;
}

// What the peer writes (cyclone_peer.c: FillOwnProfile, FillOutcome).
msg::PerformanceProfile ExpectedPeerProfile(const std::string& task) {
  msg::PerformanceProfile p;
  p.task(task);
  p.policy("cyclone");
  p.condition("");
  p.serving(false);
  p.computed_at_unix_s(kComputedAt + 2.0);
  p.column_px(12.5);
  for (int k = 1; k <= 2; ++k) {
    msg::BudgetStats b = InteropBudget(k);
    b.trials(101u + 10u * static_cast<uint32_t>(k - 1));
    b.accuracy_hist(k == 1 ? std::vector<uint32_t>{0, 7, 14, 21} : std::vector<uint32_t>{});
    p.budgets().push_back(b);
  }
  return p;
}

// Alike InteropProfile and the peer's other samples on purpose: one setter a field, as cyclone_peer.c writes them.
msg::TaskOutcome ExpectedPeerOutcome(const std::string& task) {
  msg::TaskOutcome o;
  o.grant_id().epoch(0xFEDCBA9876ULL);
  o.grant_id().seq(42);
  o.revision(3);
  o.task(task);
  o.cycles_executed(4);
  o.cycles_dropped(1);
  o.cycles_returned(2);
  o.success(true);
  o.final_p_px(-2.0 / 3.0);
  o.utility(1.0 - 1.0 / 6.0);
  o.finished_at_unix_s(kComputedAt + 3.0);
  std::string failure;
  for (int i = 0; i < 128; ++i) failure += static_cast<char>('A' + i % 26);
  o.failure(failure);
  return o;
}

// The grant written in answer to the peer's request (cyclone_peer.c: CheckGrant).
msg::CycleGrant InteropGrant(const std::string& task) {
  msg::CycleGrant g;
  g.id().epoch(0x123456789ABCULL);
  g.id().seq(7);
  g.revision(1);
  g.task(task);
  g.cycles(5);
  g.start_unix_s(kComputedAt + 10.0);
  g.period_s(0.7);
  g.deadline_unix_s(kComputedAt + 13.5);
  g.issued_at_unix_s(kComputedAt + 9.75);
  return g;
}

msg::CycleRequest ExpectedPeerRequest(const std::string& task) {
  msg::CycleRequest r;
  r.task(task);
  r.wanted_cycles(5);
  r.min_cycles(1);
  r.max_cycles(9);
  r.required_success_rate(0.75);
  r.weight(2.5);
  r.deadline_unix_s(0.0);
  r.sent_at_unix_s(kComputedAt + 4.0);
  return r;
}

msg::VergenceTelemetry ExpectedPeerTelemetry(const std::string& task) {
  msg::VergenceTelemetry t;
  t.task(task);
  t.grant_id(InteropGrant(task).id());  // echoed
  t.cycle_index(2);
  t.frame_sequence(0x1122334455667788ULL);
  t.dropped(false);
  t.match_valid(true);
  t.p_col(-3);
  t.p2_col(-2);
  t.p_px(-37.25);
  t.action_deg(0.5);
  t.vergence_deg(12.25);
  t.pan_deg(-1.5);
  t.tilt_deg(2.0);
  t.cycle_duration_s(0.85);
  t.drive_state(msg::DRIVE_MOVING);
  t.t_unix_s(kComputedAt + 5.0);
  return t;
}

// Everything the Fast DDS side saw from the peer.
struct Seen {
  std::mutex mutex;
  std::vector<msg::TaskOutcome> outcomes;
  std::vector<msg::CycleRequest> requests;
  std::vector<msg::VergenceTelemetry> telemetry;
  std::vector<msg::PerformanceProfile> profiles;  // policy "cyclone" only
  std::set<std::string> peer_writers;             // writers of those samples
  std::vector<LivelinessEvent> lost;              // alive == false, of peer writers
  std::optional<InstanceGone> gone;               // the peer's profile instance
  std::optional<Clock::time_point> gone_at, lost_at, peer_lost_at;
  std::optional<Clock::time_point> arrived_at;    // the peer's outcome and profile
};

// The two Fast DDS readers of the peer's samples and the profile writer.
class FastDdsSide {
 public:
  FastDdsSide(const std::string& task, Seen& seen)
      : participant_(Options()),
        outcomes_(participant_, {.on_sample = [&seen](const msg::TaskOutcome& o, const SampleMeta&) {
                                   std::lock_guard lock(seen.mutex);
                                   seen.outcomes.push_back(o);
                                 }}),
        requests_(participant_, {.on_sample = [&seen](const msg::CycleRequest& r, const SampleMeta&) {
                                   std::lock_guard lock(seen.mutex);
                                   seen.requests.push_back(r);
                                 }}),
        telemetry_(participant_, {.on_sample = [&seen](const msg::VergenceTelemetry& t, const SampleMeta&) {
                                    std::lock_guard lock(seen.mutex);
                                    seen.telemetry.push_back(t);
                                  }}),
        peer_profiles_(participant_, ProfileReaderOptions(task, seen)),
        profiles_(participant_),
        grants_(participant_) {}

  Participant& participant() { return participant_; }
  Reader<msg::TaskOutcome>& outcomes() { return outcomes_; }
  Reader<msg::CycleRequest>& requests() { return requests_; }
  Reader<msg::VergenceTelemetry>& telemetry() { return telemetry_; }
  Reader<msg::PerformanceProfile>& peer_profiles() { return peer_profiles_; }
  Writer<msg::PerformanceProfile>& profiles() { return profiles_; }
  Writer<msg::CycleGrant>& grants() { return grants_; }

 private:
  static ParticipantOptions Options() {
    ParticipantOptions o;
    o.domain_id = TestDomain();
    o.name = "verge-interop";
    return o;  // profile "loopback": SHM + UDPv4 on 127.0.0.1 (Cyclone uses the UDP one)
  }
  static Reader<msg::PerformanceProfile>::Options ProfileReaderOptions(const std::string& task, Seen& seen) {
    Reader<msg::PerformanceProfile>::Options o;
    o.on_sample = [&seen, task](const msg::PerformanceProfile& p, const SampleMeta& meta) {
      if (p.task().to_string() != task || p.policy().to_string() != "cyclone") return;
      std::lock_guard lock(seen.mutex);
      seen.profiles.push_back(p);
      seen.peer_writers.insert(meta.writer);
    };
    o.on_instance_gone = [&seen, task](const msg::PerformanceProfile& key, InstanceGone why) {
      if (key.task().to_string() != task || key.policy().to_string() != "cyclone") return;
      std::lock_guard lock(seen.mutex);
      seen.gone = why;
      seen.gone_at = Clock::now();
    };
    o.on_liveliness = [&seen](const LivelinessEvent& e) {
      std::lock_guard lock(seen.mutex);
      if (e.alive || !seen.peer_writers.count(e.writer)) return;
      seen.lost.push_back(e);
      if (!seen.lost_at) seen.lost_at = Clock::now();
    };
    return o;
  }

  Participant participant_;
  Reader<msg::TaskOutcome> outcomes_;
  Reader<msg::CycleRequest> requests_;
  Reader<msg::VergenceTelemetry> telemetry_;
  Reader<msg::PerformanceProfile> peer_profiles_;
  Writer<msg::PerformanceProfile> profiles_;
  Writer<msg::CycleGrant> grants_;
};

// The Cyclone DDS peer (cyclone_peer.c) for `task` in `mode`, on this test's
// domain with deploy/qos/cyclonedds.xml; its stdout and stderr are this
// test's. A ChildProcess with the peer's exit status at hand.
class Peer {
 public:
  Peer(const std::string& task, const std::string& mode)
      : process_({CYCLONE_PEER, std::to_string(TestDomain()), task, mode}, "",
                 {"CYCLONEDDS_URI=file://" + std::string(VERGE_SOURCE_DIR) + "/deploy/qos/cyclonedds.xml"}) {}
  ~Peer() { Kill(); }
  bool started() const { return process_.pid() > 0; }
  // Whether it has exited (then status() is its exit status); does not block.
  bool Exited() { return !process_.Running(); }
  // The exit status (128 + the signal when one ended it), -1 while it runs.
  int status() const { return ExitCode(process_.status()); }
  // The exit status, or -1 when it did not exit within `timeout_s` (then killed).
  int Wait(double timeout_s) {
    if (!process_.Wait(timeout_s)) Kill();
    return status();
  }
  void Kill() { process_.Kill(); }

 private:
  verge::testing::ChildProcess process_;
};

void ExpectProfileEq(const msg::PerformanceProfile& got, const msg::PerformanceProfile& want) {
  EXPECT_EQ(got.task().to_string(), want.task().to_string());
  EXPECT_EQ(got.policy().to_string(), want.policy().to_string());
  EXPECT_EQ(got.condition().to_string(), want.condition().to_string());
  EXPECT_EQ(got.serving(), want.serving());
  EXPECT_EQ(got.computed_at_unix_s(), want.computed_at_unix_s());
  EXPECT_EQ(got.column_px(), want.column_px());
  ASSERT_EQ(got.budgets().size(), want.budgets().size());
  for (size_t i = 0; i < want.budgets().size(); ++i) {
    SCOPED_TRACE("budgets[" + std::to_string(i) + "]");
    // The generated operator== compares every member.
    EXPECT_TRUE(got.budgets()[i] == want.budgets()[i]);
    EXPECT_EQ(got.budgets()[i].accuracy_hist(), want.budgets()[i].accuracy_hist());
    EXPECT_EQ(got.budgets()[i].accuracy_bin_cols(), want.budgets()[i].accuracy_bin_cols());
    EXPECT_EQ(got.budgets()[i].trials(), want.budgets()[i].trials());
  }
}

void ExpectOutcomeEq(const msg::TaskOutcome& got, const msg::TaskOutcome& want) {
  EXPECT_EQ(got.grant_id().epoch(), want.grant_id().epoch());
  EXPECT_EQ(got.grant_id().seq(), want.grant_id().seq());
  EXPECT_EQ(got.revision(), want.revision());
  EXPECT_EQ(got.task().to_string(), want.task().to_string());
  EXPECT_EQ(got.cycles_executed(), want.cycles_executed());
  EXPECT_EQ(got.cycles_dropped(), want.cycles_dropped());
  EXPECT_EQ(got.cycles_returned(), want.cycles_returned());
  EXPECT_EQ(got.success(), want.success());
  EXPECT_EQ(got.final_p_px(), want.final_p_px());
  EXPECT_EQ(got.utility(), want.utility());
  EXPECT_EQ(got.finished_at_unix_s(), want.finished_at_unix_s());
  EXPECT_EQ(got.failure().to_string(), want.failure().to_string());
}

void ExpectRequestEq(const msg::CycleRequest& got, const msg::CycleRequest& want) {
  EXPECT_EQ(got.task().to_string(), want.task().to_string());
  EXPECT_EQ(got.wanted_cycles(), want.wanted_cycles());
  EXPECT_EQ(got.min_cycles(), want.min_cycles());
  EXPECT_EQ(got.max_cycles(), want.max_cycles());
  EXPECT_EQ(got.required_success_rate(), want.required_success_rate());
  EXPECT_EQ(got.weight(), want.weight());
  EXPECT_EQ(got.deadline_unix_s(), want.deadline_unix_s());
  EXPECT_EQ(got.sent_at_unix_s(), want.sent_at_unix_s());
}

void ExpectTelemetryEq(const msg::VergenceTelemetry& got, const msg::VergenceTelemetry& want) {
  EXPECT_EQ(got.task().to_string(), want.task().to_string());
  EXPECT_EQ(got.grant_id().epoch(), want.grant_id().epoch());
  EXPECT_EQ(got.grant_id().seq(), want.grant_id().seq());
  EXPECT_EQ(got.cycle_index(), want.cycle_index());
  EXPECT_EQ(got.frame_sequence(), want.frame_sequence());
  EXPECT_EQ(got.dropped(), want.dropped());
  EXPECT_EQ(got.match_valid(), want.match_valid());
  EXPECT_EQ(got.p_col(), want.p_col());
  EXPECT_EQ(got.p2_col(), want.p2_col());
  EXPECT_EQ(got.p_px(), want.p_px());
  EXPECT_EQ(got.action_deg(), want.action_deg());
  EXPECT_EQ(got.vergence_deg(), want.vergence_deg());
  EXPECT_EQ(got.pan_deg(), want.pan_deg());
  EXPECT_EQ(got.tilt_deg(), want.tilt_deg());
  EXPECT_EQ(got.cycle_duration_s(), want.cycle_duration_s());
  EXPECT_EQ(got.drive_state(), want.drive_state());
  EXPECT_EQ(got.t_unix_s(), want.t_unix_s());
}

// Runs the exchange up to the peer's acknowledged samples; returns false
// (with a failure recorded) when something never arrived.
bool Exchange(FastDdsSide& side, Seen& seen, const std::string& task, Peer& peer) {
  EXPECT_TRUE(side.profiles().Write(InteropProfile(task, false)));  // before the peer: transient-local
  if (!peer.started()) {
    ADD_FAILURE() << "cannot start " << CYCLONE_PEER;
    return false;
  }
  auto matched = [&] { return side.outcomes().matched_writers() >= 1 && side.telemetry().matched_writers() >= 1; };
  if (!WaitUntil([&] { return matched() || peer.Exited(); }, 8.0) || !matched()) {
    ADD_FAILURE() << "the Cyclone outcome and telemetry writers were not matched (discovery over UDP 127.0.0.1 "
                  << "failed); peer exit status " << peer.status();
    return false;
  }
  // The peer writes its outcome and telemetry once it has this one: by then
  // our readers of those volatile topics have matched its writers.
  EXPECT_TRUE(side.profiles().Write(InteropProfile(task, true)));
  // As the scheduler does: the grant answers the task's request, after the
  // grant writer has matched a reader and that match has settled (the topic
  // is volatile; scheduler/grant_reader_gate.h).
  auto requested = [&] {
    std::lock_guard lock(seen.mutex);
    return !seen.requests.empty();
  };
  if (!WaitUntil([&] { return requested() || peer.Exited(); }, 8.0) || !requested() ||
      !side.grants().WaitForReaders(1, 1.0)) {
    ADD_FAILURE() << "the peer's request never arrived or its grant reader never matched; peer exit status "
                  << peer.status();
    return false;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_TRUE(side.grants().Write(InteropGrant(task)));
  auto arrived = [&] {
    std::lock_guard lock(seen.mutex);
    return !seen.outcomes.empty() && !seen.profiles.empty() && !seen.telemetry.empty();
  };
  // 8 s: a late joiner may wait one Fast DDS heartbeat period, 3 s (docs/INTEROP.md).
  if (!WaitUntil([&] { return arrived() || peer.Exited(); }, 8.0) || !arrived()) {
    ADD_FAILURE() << "the peer's outcome or profile never arrived; peer exit status " << peer.status()
                  << " (-1: running; 1: a check failed, see its stderr above)";
    return false;
  }
  std::lock_guard lock(seen.mutex);
  seen.arrived_at = Clock::now();
  return true;
}

TEST(CycloneInterop, SamplesCrossBothWaysIntactAndACleanExitIsNoticed) {
  const std::string task = TestTask("interop");
  Seen seen;
  FastDdsSide side(task, seen);
  Peer peer(task, "exit");
  if (!Exchange(side, seen, task, peer)) return;
  {
    std::lock_guard lock(seen.mutex);
    ASSERT_EQ(seen.outcomes.size(), 1u);
    ExpectOutcomeEq(seen.outcomes[0], ExpectedPeerOutcome(task));
    ASSERT_EQ(seen.profiles.size(), 1u);
    ExpectProfileEq(seen.profiles[0], ExpectedPeerProfile(task));
    ASSERT_EQ(seen.requests.size(), 1u);
    ExpectRequestEq(seen.requests[0], ExpectedPeerRequest(task));
    // Best effort, three copies written: at least one, each intact.
    ASSERT_GE(seen.telemetry.size(), 1u);
    EXPECT_LE(seen.telemetry.size(), 3u);
    for (const auto& t : seen.telemetry) ExpectTelemetryEq(t, ExpectedPeerTelemetry(task));
  }
  EXPECT_EQ(side.outcomes().stats().rejected, 0u) << side.outcomes().stats().last_rejection;
  EXPECT_EQ(side.requests().stats().rejected, 0u) << side.requests().stats().last_rejection;
  EXPECT_EQ(side.telemetry().stats().rejected, 0u) << side.telemetry().stats().last_rejection;
  EXPECT_EQ(side.peer_profiles().stats().rejected, 0u) << side.peer_profiles().stats().last_rejection;
  EXPECT_EQ(UndecodableSamples<msg::TaskOutcome>(), 0u);
  EXPECT_EQ(UndecodableSamples<msg::PerformanceProfile>(), 0u);
  EXPECT_EQ(UndecodableSamples<msg::CycleRequest>(), 0u);
  EXPECT_EQ(UndecodableSamples<msg::VergenceTelemetry>(), 0u);
  // A dispose the other way: Cyclone cannot decode it (only the MD5 key hash
  // of this key travels); the peer counts what it saw, for information.
  msg::PerformanceProfile overall = InteropProfile(task, false);
  EXPECT_EQ(side.profiles().raw()->dispose(&overall, fdds::HANDLE_NIL), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);

  // The peer stays 2.5 s after its samples were acknowledged: its writers'
  // 1.5 s liveliness lease must hold meanwhile (Cyclone's liveliness
  // messages, read by Fast DDS), then it exits 0 (all its checks passed).
  const int status = peer.Wait(6.0);
  EXPECT_EQ(status, 0) << "cyclone_peer failed (its stderr names the field)";
  {
    std::lock_guard lock(seen.mutex);
    if (seen.lost_at) {
      EXPECT_GT(std::chrono::duration<double>(*seen.lost_at - *seen.arrived_at).count(), 2.2)
          << "a Cyclone writer's liveliness was lost while its process lived";
    }
  }
  // Gone: its dispose, or else its writers' removal, must retire the instance.
  EXPECT_TRUE(WaitUntil([&] {
    std::lock_guard lock(seen.mutex);
    return seen.gone && seen.lost_at;
  }, 3.0)) << "the peer's departure was not noticed within 3 s";
  std::lock_guard lock(seen.mutex);
  std::printf("telemetry copies received: %zu of 3\n", seen.telemetry.size());
  std::printf("peer profile instance gone by %s; writer lost events: %zu\n",
              !seen.gone ? "nothing" : *seen.gone == InstanceGone::kDisposed ? "its dispose" : "losing its writers",
              seen.lost.size());
}

TEST(CycloneInterop, AKilledCyclonePeerIsNoticedFromItsLeaseAlone) {
  const std::string task = TestTask("interop-kill");
  Seen seen;
  FastDdsSide side(task, seen);
  side.participant().OnPeerEvent([&](const PeerEvent& e) {
    if (e.kind != PeerEvent::Kind::kLost) return;
    std::lock_guard lock(seen.mutex);
    if (!seen.peer_lost_at) seen.peer_lost_at = Clock::now();
  });
  Peer peer(task, "hang");
  if (!Exchange(side, seen, task, peer)) return;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto killed_at = Clock::now();
  peer.Kill();  // no dispose, no unregister, no goodbye: only the 1.5 s lease of cyclonedds.xml
  EXPECT_TRUE(WaitUntil([&] {
    std::lock_guard lock(seen.mutex);
    return seen.gone && seen.lost_at && seen.peer_lost_at;
  }, 5.0));
  std::lock_guard lock(seen.mutex);
  auto after = [&](const std::optional<Clock::time_point>& t) {
    return t ? std::chrono::duration<double>(*t - killed_at).count() : 99.0;
  };
  EXPECT_LT(after(seen.peer_lost_at), 2.5) << "participant lease (cyclonedds.xml LeaseDuration 1.5 s)";
  EXPECT_LT(after(seen.lost_at), 2.5) << "writer lost";
  EXPECT_LT(after(seen.gone_at), 2.5) << "profile instance without writers";
  if (seen.gone) {
    EXPECT_EQ(*seen.gone, InstanceGone::kNoWriters);
  }
  std::printf("killed peer noticed after: participant %.3f s, writer %.3f s, instance %.3f s\n",
              after(seen.peer_lost_at), after(seen.lost_at), after(seen.gone_at));
}

// Frame k as cyclone_peer.c checks it (LeftPixel, RightPixel).
void FillFrame(msg::StereoFrame& f, uint64_t k) {
  f.sequence_number(k);
  f.left_exposure_unix_s(kComputedAt + static_cast<double>(k) / 30.0);
  f.right_exposure_unix_s(f.left_exposure_unix_s() + 0.001);
  f.width(msg::kFrameWidth);
  f.height(msg::kFrameHeight);
  for (uint32_t i = 0; i < msg::kFramePixels; ++i) {
    f.left()[i] = static_cast<uint8_t>((k + i) & 0xff);
    f.right()[i] = static_cast<uint8_t>((3 * k + i / msg::kFrameWidth) & 0xff);
  }
}

// The sixth type: 0.5 MB frames at 30 Hz over UDP (our writer's data-sharing
// and shared memory do not reach Cyclone). Best effort: at least one frame
// must arrive, every one that arrives intact; the count is printed.
TEST(CycloneInterop, StereoFramesReachACyclonePeerIntact) {
  ParticipantOptions options;
  options.domain_id = TestDomain();
  options.name = "verge-interop-frames";
  Participant participant(options);
  Writer<msg::StereoFrame> frames(participant);
  std::atomic<bool> ready{false};  // the peer's reader has matched our writer on its side
  Reader<msg::CycleRequest> requests(participant, {.on_sample = [&](const msg::CycleRequest&, const SampleMeta&) {
                                                     ready = true;
                                                   }});
  Peer peer(TestTask("frames"), "frames");
  ASSERT_TRUE(peer.started());
  ASSERT_TRUE(WaitUntil([&] { return (ready && frames.matched_readers() >= 1) || peer.Exited(); }, 8.0) && ready &&
              frames.matched_readers() >= 1)
      << "the Cyclone frame reader was never matched; peer exit status " << peer.status();
  auto frame = std::make_unique<msg::StereoFrame>();
  int written = 0;
  for (uint64_t k = 1; k <= 30; ++k) {
    FillFrame(*frame, k);
    written += frames.Write(*frame) ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(33));
  }
  EXPECT_EQ(written, 30);
  EXPECT_EQ(peer.Wait(8.0), 0) << "cyclone_peer: no intact frame, or a broken one (its stderr above)";
}

}  // namespace
}  // namespace verge::dds
