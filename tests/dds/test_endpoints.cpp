// Two participants in one process on the loopback profile: what the
// scheduler and the vergence component rely on from DDS.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

#include "dds/endpoint.h"
#include "dds/participant.h"
#include "dds_test_util.h"

namespace verge::dds {
namespace {

using testing::MakeGrant;
using testing::MakeProfile;
using testing::TestDomain;
using testing::TestTask;
using testing::WaitUntil;

ParticipantOptions Options(const std::string& name) {
  ParticipantOptions options;
  options.domain_id = TestDomain();
  options.name = name;
  return options;
}

TEST(DdsEndpoints, LateJoiningReaderReceivesEveryProfileOnce) {
  Participant publisher_side(Options("component"));
  Writer<msg::PerformanceProfile> writer(publisher_side);
  const std::vector<std::string> tasks = {TestTask("vergence"), TestTask("a"), TestTask("b")};
  const std::vector<std::string> policies = {"specialised", "iterated-1", "shortcut-5", "theta-m"};
  const std::vector<std::string> conditions = {"", "pbin=0,nb=1", "pbin=3,nb=0"};
  std::map<std::tuple<std::string, std::string, std::string>, double> latest;
  // Two versions of every instance: keep-last 1 per key must leave the newer.
  for (int version = 0; version < 2; ++version) {
    for (const auto& task : tasks) {
      for (const auto& policy : policies) {
        for (const auto& condition : conditions) {
          auto profile = MakeProfile(task, policy, condition, 10);
          profile.computed_at_unix_s(UnixTimeNow() - 10.0 + version);
          ASSERT_TRUE(writer.Write(profile));
          latest[{task, policy, condition}] = profile.computed_at_unix_s();
        }
      }
    }
  }
  ASSERT_EQ(latest.size(), 36u);

  // The scheduler joins after everything was published.
  Participant late(Options("scheduler"));
  std::mutex mutex;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> received;
  const std::string marker = TestTask("marker");
  bool marker_seen = false;
  Reader<msg::PerformanceProfile> reader(late, {.on_sample = [&](const msg::PerformanceProfile& p, const SampleMeta&) {
    std::lock_guard lock(mutex);
    if (p.task().to_string() == marker) {
      marker_seen = true;
      return;
    }
    received[{p.task().to_string(), p.policy().to_string(), p.condition().to_string()}].push_back(
        p.computed_at_unix_s());
  }});
  ASSERT_TRUE(WaitUntil([&] { std::lock_guard lock(mutex); return received.size() == latest.size(); }, 10.0))
      << "received " << received.size() << " of " << latest.size() << " profiles";
  // Any duplicate has arrived once a profile written after all of them has:
  // the writer is reliable and its samples arrive in order.
  writer.Write(MakeProfile(marker, "specialised", "", 10));
  WaitUntil([&] { std::lock_guard lock(mutex); return marker_seen; }, 10.0);
  std::lock_guard lock(mutex);
  EXPECT_EQ(received.size(), latest.size());
  for (const auto& [key, times] : received) {
    ASSERT_EQ(times.size(), 1u) << std::get<0>(key) << "/" << std::get<1>(key) << "/" << std::get<2>(key) << " " << std::fixed << times[0] << " " << times.back() << " latest " << latest.at(key);
    EXPECT_DOUBLE_EQ(times[0], latest.at(key));
  }
  EXPECT_EQ(reader.stats().rejected, 0u);
}

// The GUID prefix of `participant` as Fast DDS holds it, in hex.
std::string GuidPrefixHex(const Participant& participant) {
  const auto& prefix = participant.core()->participant()->guid().guidPrefix;
  std::string out;
  char buffer[3];
  for (const auto byte : prefix.value) {
    std::snprintf(buffer, sizeof buffer, "%02x", static_cast<unsigned>(byte));
    out += buffer;
  }
  return out;
}

TEST(DdsEndpoints, ThousandGrantsInARowNoneLostOrDuplicated) {
  Participant scheduler(Options("scheduler"));
  Participant component(Options("component"));
  const std::string task = TestTask("vergence");
  const std::string marker = TestTask("marker");
  std::mutex mutex;
  std::vector<uint64_t> seqs;
  std::set<std::string> sample_participants;  // SampleMeta::participant
  std::atomic<bool> marker_seen{false};
  Reader<msg::CycleGrant> reader(component, {.on_sample = [&](const msg::CycleGrant& g, const SampleMeta& meta) {
    if (g.task().to_string() == marker) marker_seen = true;
    if (g.task().to_string() != task) return;
    std::lock_guard lock(mutex);
    seqs.push_back(g.id().seq());
    sample_participants.insert(meta.participant);
  }});
  std::vector<MatchEvent> matches;
  Writer<msg::CycleGrant> writer(scheduler, {.on_matched = [&](const MatchEvent& e) {
    std::lock_guard lock(mutex);
    matches.push_back(e);
  }});
  ASSERT_TRUE(writer.WaitForReaders(1, 10.0));
  constexpr int kGrants = 1000;
  for (int i = 0; i < kGrants; ++i) ASSERT_TRUE(writer.Write(MakeGrant(task, static_cast<uint64_t>(i)))) << i;
  EXPECT_TRUE(writer.WaitForAcknowledgments(10.0));
  ASSERT_TRUE(WaitUntil([&] { std::lock_guard lock(mutex); return seqs.size() >= kGrants; }, 20.0));
  // Any duplicate has arrived once a grant written after all of them has (a
  // reliable writer: in order).
  writer.Write(MakeGrant(marker, kGrants));
  WaitUntil([&] { return marker_seen.load(); }, 10.0);
  std::lock_guard lock(mutex);
  ASSERT_EQ(seqs.size(), static_cast<size_t>(kGrants));
  for (int i = 0; i < kGrants; ++i) ASSERT_EQ(seqs[i], static_cast<uint64_t>(i)) << "out of order or lost";
  // Each side names the other's participant by its GUID prefix (what the scheduler's grant reader gate joins on).
  EXPECT_EQ(sample_participants, std::set<std::string>{GuidPrefixHex(scheduler)});
  const std::string reader_guid = detail::HandleToString(reader.raw()->get_instance_handle());
  const auto match = std::find_if(matches.begin(), matches.end(),
                                  [&](const MatchEvent& m) { return m.matched && m.peer == reader_guid; });
  ASSERT_NE(match, matches.end()) << "no match event for the reader " << reader_guid;
  EXPECT_EQ(match->participant, GuidPrefixHex(component));
  EXPECT_EQ(writer.failed(), 0u);
  EXPECT_EQ(reader.stats().rejected, 0u);
}

TEST(DdsEndpoints, RequestOutcomeTelemetryRoundTrip) {
  Participant a(Options("task"));
  Participant b(Options("scheduler"));
  const std::string task = TestTask();
  std::atomic<int> requests{0}, outcomes{0}, telemetry{0};
  Reader<msg::CycleRequest> request_reader(b, {.on_sample = [&](const msg::CycleRequest& r, const SampleMeta&) {
    if (r.task().to_string() == task && r.wanted_cycles() == 3) ++requests;
  }});
  Reader<msg::TaskOutcome> outcome_reader(b, {.on_sample = [&](const msg::TaskOutcome& o, const SampleMeta&) {
    if (o.task().to_string() == task && o.grant_id().seq() == 7) ++outcomes;
  }});
  Reader<msg::VergenceTelemetry> telemetry_reader(
      b, {.on_sample = [&](const msg::VergenceTelemetry& t, const SampleMeta&) {
        if (t.task().to_string() == task) ++telemetry;
      }});
  Writer<msg::CycleRequest> request_writer(a);
  Writer<msg::TaskOutcome> outcome_writer(a);
  Writer<msg::VergenceTelemetry> telemetry_writer(a);
  ASSERT_TRUE(request_writer.WaitForReaders(1, 10.0));
  ASSERT_TRUE(outcome_writer.WaitForReaders(1, 10.0));
  ASSERT_TRUE(telemetry_writer.WaitForReaders(1, 10.0));
  // Best effort: a sample sent before the reader matched the writer is lost.
  ASSERT_TRUE(telemetry_reader.WaitForWriters(1, 10.0));
  EXPECT_TRUE(request_writer.Write(testing::MakeRequest(task)));
  EXPECT_TRUE(outcome_writer.Write(testing::MakeOutcome(task, 7)));
  EXPECT_TRUE(telemetry_writer.Write(testing::MakeTelemetry(task)));
  EXPECT_TRUE(WaitUntil([&] { return requests == 1 && outcomes == 1 && telemetry == 1; }, 5.0))
      << requests << " " << outcomes << " " << telemetry;
}

// 512 x 480 stereo pairs at 30 Hz for 3 s, loaned (zero copy): every frame
// arrives, in order, with its pixels intact.
TEST(DdsEndpoints, StereoFrameRoundTripAt30HzWithoutLoss) {
  Participant head(Options("sim_head"));
  Participant component(Options("component"));
  std::mutex mutex;
  std::vector<uint64_t> sequences;
  std::vector<double> latencies_s;
  int corrupt = 0;
  Reader<msg::StereoFrame> reader(component, {.on_sample = [&](const msg::StereoFrame& f, const SampleMeta&) {
    const double latency = UnixTimeNow() - f.left_exposure_unix_s();
    // Pixels follow a pattern of the sequence number; check a few rows.
    const auto seq = f.sequence_number();
    bool ok = true;
    for (size_t i = 0; i < f.left().size(); i += 4099) {
      ok = ok && f.left()[i] == static_cast<uint8_t>(i + seq) && f.right()[i] == static_cast<uint8_t>(i * 3 + seq);
    }
    std::lock_guard lock(mutex);
    sequences.push_back(seq);
    latencies_s.push_back(latency);
    if (!ok) ++corrupt;
  }});
  Writer<msg::StereoFrame> writer(head);
  ASSERT_TRUE(writer.WaitForReaders(1, 10.0));
  ASSERT_TRUE(reader.WaitForWriters(1, 10.0));  // best effort: both sides must have matched
  constexpr int kFrames = 90;
  const auto period = std::chrono::microseconds(33333);
  auto next = std::chrono::steady_clock::now();
  for (int n = 0; n < kFrames; ++n) {
    next += period;
    std::this_thread::sleep_until(next);
    ASSERT_TRUE(writer.WriteLoaned([&](msg::StereoFrame& f) {
      const double now = UnixTimeNow();
      f.sequence_number(static_cast<uint64_t>(n));
      f.left_exposure_unix_s(now);
      f.right_exposure_unix_s(now);
      f.width(msg::kFrameWidth);
      f.height(msg::kFrameHeight);
      for (size_t i = 0; i < f.left().size(); ++i) {
        f.left()[i] = static_cast<uint8_t>(i + n);
        f.right()[i] = static_cast<uint8_t>(i * 3 + n);
      }
    }));
  }
  ASSERT_TRUE(WaitUntil([&] { std::lock_guard lock(mutex); return sequences.size() >= kFrames; }, 5.0));
  std::lock_guard lock(mutex);
  ASSERT_EQ(sequences.size(), static_cast<size_t>(kFrames));
  for (int n = 0; n < kFrames; ++n) EXPECT_EQ(sequences[n], static_cast<uint64_t>(n));
  EXPECT_EQ(corrupt, 0);
  std::sort(latencies_s.begin(), latencies_s.end());
  // Generous bound for a loaded two-core machine; the benchmark has the figures.
  EXPECT_LT(latencies_s[latencies_s.size() / 2], 0.010) << "median latency";
  EXPECT_EQ(reader.stats().rejected, 0u);
}

}  // namespace
}  // namespace verge::dds
