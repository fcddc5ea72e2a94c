// A task process killed with SIGKILL is noticed within 2 s: the participant
// lease (loopback.xml) and the writers' liveliness lease (topics.xml).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <vector>

#include "dds/endpoint.h"
#include "dds_test_util.h"
#include "support/child_process.h"

namespace verge::dds {
namespace {

// Alike interop/test_cyclone_interop.cpp on purpose: each file names the helpers it uses.
using Clock = std::chrono::steady_clock;
using testing::TestDomain;
using testing::TestTask;
using testing::WaitUntil;

// A peer discovered before OnPeerEvent was called is replayed to the new
// callback at once (verge top registered its callback after creating its
// participant and, when the peers were found first, listed none).
TEST(DdsParticipant, PeersKnownBeforeOnPeerEventAreReplayedToIt) {
  std::mutex mutex;  // before the participants: their callbacks run until they are gone
  std::vector<PeerEvent> seen;
  ParticipantOptions options;
  options.domain_id = TestDomain();
  options.name = "late-listener";
  Participant late(options);
  const std::string name = "early-peer-" + TestTask("replay");
  options.name = name;
  Participant peer(options);
  auto knows_peer = [&] {
    for (const auto& n : late.peer_names())
      if (n == name) return true;
    return false;
  };
  ASSERT_TRUE(WaitUntil(knows_peer, 10.0)) << "the peer was never discovered";
  late.OnPeerEvent([&](const PeerEvent& e) {  // the replay runs on this thread, inside OnPeerEvent
    std::lock_guard lock(mutex);
    seen.push_back(e);
  });
  bool replayed = false;
  size_t events = 0;
  {
    std::lock_guard lock(mutex);
    events = seen.size();
    for (const auto& e : seen) replayed = replayed || (e.name == name && e.kind == PeerEvent::Kind::kDiscovered);
  }
  EXPECT_TRUE(replayed) << events << " events replayed";
}

TEST(DdsLiveliness, KilledPeerIsNoticedWithinTwoSeconds) {
  ParticipantOptions options;
  options.domain_id = TestDomain();
  options.name = "scheduler";
  Participant scheduler(options);
  const std::string task = TestTask("killed");

  std::mutex mutex;
  std::optional<Clock::time_point> peer_lost, liveliness_lost, instance_gone;
  std::atomic<bool> got_profile{false};
  scheduler.OnPeerEvent([&](const PeerEvent& e) {
    if (e.name == "peer-" + task && e.kind == PeerEvent::Kind::kLost) {
      std::lock_guard lock(mutex);
      peer_lost = Clock::now();
    }
  });
  Reader<msg::PerformanceProfile> reader(scheduler, {
      .on_sample = [&](const msg::PerformanceProfile& p, const SampleMeta&) {
        if (p.task().to_string() == task) got_profile = true;
      },
      .on_instance_gone = [&](const msg::PerformanceProfile& key, InstanceGone) {
        if (key.task().to_string() != task) return;
        std::lock_guard lock(mutex);
        if (!instance_gone) instance_gone = Clock::now();
      },
      .on_liveliness = [&](const LivelinessEvent& e) {
        if (e.alive) return;
        std::lock_guard lock(mutex);
        if (!liveliness_lost) liveliness_lost = Clock::now();
      }});

  verge::testing::ChildProcess peer({DDS_TEST_PEER, std::to_string(options.domain_id), task});  // output: ours
  const bool served = WaitUntil([&] { return got_profile.load(); }, 15.0);
  if (!served) {
    peer.Kill();
    FAIL() << "the peer's profile never arrived";
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto killed_at = Clock::now();
  ASSERT_EQ(::kill(peer.pid(), SIGKILL), 0);
  peer.Kill();  // reap

  EXPECT_TRUE(WaitUntil([&] {
    std::lock_guard lock(mutex);
    return peer_lost && liveliness_lost && instance_gone;
  }, 5.0));
  std::lock_guard lock(mutex);
  auto seconds = [&](const std::optional<Clock::time_point>& t) {
    return t ? std::chrono::duration<double>(*t - killed_at).count() : 99.0;
  };
  EXPECT_LT(seconds(peer_lost), 2.0) << "participant lease";
  EXPECT_LT(seconds(liveliness_lost), 2.0) << "writer liveliness";
  EXPECT_LT(seconds(instance_gone), 2.0) << "profile instance without writers";
  std::printf("noticed after: peer %.3f s, liveliness %.3f s, instance %.3f s\n", seconds(peer_lost),
              seconds(liveliness_lost), seconds(instance_gone));
}

}  // namespace
}  // namespace verge::dds
