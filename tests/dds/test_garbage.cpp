// A raw participant (plain Fast DDS API, none of verge_dds's writers) writes
// garbage on the project's topics: garbage-valued samples of the right type,
// and payloads of random bytes under the right type name. Readers reject or
// drop every one, count them, never crash, and keep serving good samples.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <atomic>
#include <limits>
#include <random>

#include "dds/endpoint.h"
#include "dds_test_util.h"

namespace verge::dds {
namespace {

using testing::MakeGrant;
using testing::RandomBytesType;
using testing::RawParticipant;
using testing::TestDomain;
using testing::TestTask;
using testing::WaitUntil;

class Garbage {
 public:
  explicit Garbage(uint32_t seed) : rng_(seed) {}
  double Number() {
    static const double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      0.0, -1.0, 1e300, -1e300, 0.5, 12.0, 1e9};
    switch (rng_() % 4) {
      case 0: return kSpecial[rng_() % 10];
      case 1: return UnixTimeNow() + std::normal_distribution<double>(0, 100)(rng_);
      case 2: return std::normal_distribution<double>(0, 1e6)(rng_);
      default: return std::uniform_real_distribution<double>(0, 1)(rng_);
    }
  }
  template <class I>
  I Integer() {
    return static_cast<I>(rng_() % 3 == 0 ? rng_() % 8 : rng_());
  }
  std::string Text() {
    std::string s(rng_() % 70, '\0');
    for (auto& c : s) c = static_cast<char>(rng_() % 3 == 0 ? 'a' + rng_() % 26 : rng_() % 256);
    return s;
  }
  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
};

// Alike GarbageOutcome and the other Garbage* on purpose: one random value a field of each message.
msg::CycleGrant GarbageGrant(Garbage& g) {
  msg::CycleGrant s;
  s.id().epoch(g.Integer<uint64_t>());
  s.id().seq(g.Integer<uint64_t>());
  s.revision(g.Integer<uint32_t>());
  s.task(g.Text());
  s.cycles(g.Integer<uint16_t>());
  s.start_unix_s(g.Number());
  s.period_s(g.Number());
  s.deadline_unix_s(g.Number());
  s.issued_at_unix_s(g.Number());
  return s;
}

msg::PerformanceProfile GarbageProfile(Garbage& g) {
  msg::PerformanceProfile p;
  p.task(g.Text());
  p.policy(g.Text());
  p.condition(g.Text());
  p.serving(g.rng()() % 2);
  p.computed_at_unix_s(g.Number());
  p.column_px(g.Number());
  const int budgets = static_cast<int>(g.rng()() % 70);
  for (int i = 0; i < budgets; ++i) {
    msg::BudgetStats b;
    b.k(g.Integer<uint16_t>());
    b.success_rate(g.Number());
    b.success_ci_low(g.Number());
    b.success_ci_high(g.Number());
    b.sigma_c(g.Number());
    b.accuracy_hist_min_bin(g.Integer<int32_t>());
    b.accuracy_bin_cols(g.Number());
    b.accuracy_hist(std::vector<uint32_t>(g.rng()() % 20, g.Integer<uint32_t>()));
    b.cycle_mean_s(g.Number());
    b.dropped_fraction(g.Number());
    b.trials(g.Integer<uint32_t>());
    p.budgets().push_back(b);
  }
  return p;
}

msg::TaskOutcome GarbageOutcome(Garbage& g) {
  msg::TaskOutcome o;
  o.grant_id().epoch(g.Integer<uint64_t>());
  o.task(g.Text());
  o.cycles_executed(g.Integer<uint16_t>());
  o.cycles_dropped(g.Integer<uint16_t>());
  o.final_p_px(g.Number());
  o.utility(g.Number());
  o.finished_at_unix_s(g.Number());
  o.failure(g.Text());
  return o;
}

TEST(DdsGarbage, GarbageValuedSamplesAreRejectedAndCounted) {
  ParticipantOptions options;
  options.domain_id = TestDomain();
  options.name = "scheduler";
  Participant scheduler(options);
  std::atomic<int> bad_passed{0};
  // Every sample that reaches a callback must be valid.
  Reader<msg::CycleGrant> grants(scheduler, {.on_sample = [&](const msg::CycleGrant& s, const SampleMeta&) {
    if (!Validate(s, {}).empty()) ++bad_passed;
  }});
  Reader<msg::PerformanceProfile> profiles(scheduler, {.on_sample = [&](const msg::PerformanceProfile& s,
                                                                        const SampleMeta&) {
    if (!Validate(s, {}).empty()) ++bad_passed;
  }});
  Reader<msg::TaskOutcome> outcomes(scheduler, {.on_sample = [&](const msg::TaskOutcome& s, const SampleMeta&) {
    if (!Validate(s, {}).empty()) ++bad_passed;
  }});

  RawParticipant raw;
  auto* grant_writer = raw.Writer(fdds::TypeSupport(new msg::CycleGrantPubSubType()), TopicTraits<msg::CycleGrant>::kTopic,
                                  "cycle_grant.writer");
  auto* profile_writer = raw.Writer(fdds::TypeSupport(new msg::PerformanceProfilePubSubType()),
                                    TopicTraits<msg::PerformanceProfile>::kTopic, "performance_profile.writer");
  auto* outcome_writer = raw.Writer(fdds::TypeSupport(new msg::TaskOutcomePubSubType()),
                                    TopicTraits<msg::TaskOutcome>::kTopic, "task_outcome.writer");
  ASSERT_TRUE(grant_writer && profile_writer && outcome_writer);
  ASSERT_TRUE(RawParticipant::WaitMatched(grant_writer, 10.0) && RawParticipant::WaitMatched(profile_writer, 10.0) &&
              RawParticipant::WaitMatched(outcome_writer, 10.0));

  Garbage garbage(12345);
  constexpr int kEach = 300;
  int written[3] = {0, 0, 0};
  for (int i = 0; i < kEach; ++i) {
    auto g = GarbageGrant(garbage);
    written[0] += grant_writer->write(&g) ? 1 : 0;
    auto p = GarbageProfile(garbage);
    written[1] += profile_writer->write(&p) ? 1 : 0;
    auto o = GarbageOutcome(garbage);
    written[2] += outcome_writer->write(&o) ? 1 : 0;
  }
  auto seen = [](const auto& reader) { auto s = reader.stats(); return s.accepted + s.rejected; };
  // Grants and outcomes are keep-all: every written sample is judged. Profiles
  // are keep-last per key (random keys): most are judged, all are counted.
  EXPECT_TRUE(WaitUntil([&] {
    return seen(grants) >= static_cast<uint64_t>(written[0]) && seen(outcomes) >= static_cast<uint64_t>(written[2]);
  }, 20.0)) << seen(grants) << "/" << written[0] << " " << seen(outcomes) << "/" << written[2];
  EXPECT_GT(written[0], kEach / 2);
  EXPECT_EQ(bad_passed.load(), 0);
  EXPECT_GT(grants.stats().rejected, static_cast<uint64_t>(written[0] * 9 / 10));
  EXPECT_GT(outcomes.stats().rejected, static_cast<uint64_t>(written[2] * 9 / 10));
  EXPECT_GT(profiles.stats().rejected, 0u);
  EXPECT_FALSE(grants.stats().last_rejection.empty());

  // Still serving: a good grant after the flood goes through.
  std::atomic<bool> good{false};
  const std::string task = TestTask();
  Reader<msg::CycleGrant> after(scheduler, {.on_sample = [&](const msg::CycleGrant& s, const SampleMeta&) {
    if (s.task().to_string() == task) good = true;
  }});
  ASSERT_TRUE(after.WaitForWriters(1, 10.0));
  ASSERT_TRUE(WaitUntil([&] {
    fdds::PublicationMatchedStatus status;
    grant_writer->get_publication_matched_status(status);
    return status.current_count >= 2;
  }, 10.0));
  auto ok = MakeGrant(task, 1);
  ASSERT_TRUE(grant_writer->write(&ok));
  EXPECT_TRUE(WaitUntil([&] { return good.load(); }, 5.0));
}

// Random bytes under the type name of CycleGrant: the decoder must not crash
// the reader, whatever the bytes say.
TEST(DdsGarbage, RandomPayloadsAreDroppedWithoutCrashing) {
  ParticipantOptions options;
  options.domain_id = TestDomain();
  options.name = "component";
  Participant component(options);
  const std::string task = TestTask();
  std::atomic<int> good{0}, other{0};
  Reader<msg::CycleGrant> grants(component, {.on_sample = [&](const msg::CycleGrant& s, const SampleMeta&) {
    (s.task().to_string() == task ? good : other)++;
  }});
  RawParticipant raw;
  auto* writer = raw.Writer(fdds::TypeSupport(new RandomBytesType(msg::CycleGrantPubSubType().getName(),
                                                                    msg::CycleGrantPubSubType().m_typeSize, false)),
                            TopicTraits<msg::CycleGrant>::kTopic, "cycle_grant.writer");
  ASSERT_NE(writer, nullptr);
  ASSERT_TRUE(RawParticipant::WaitMatched(writer, 10.0));
  const uint64_t undecodable_before = UndecodableSamples<msg::CycleGrant>();
  std::mt19937 rng(7);
  constexpr int kPayloads = 300;
  RandomBytesType::Sample sample;
  for (int i = 0; i < kPayloads; ++i) {
    sample.bytes.resize(rng() % msg::CycleGrantPubSubType().m_typeSize);
    for (auto& b : sample.bytes) b = static_cast<uint8_t>(rng());
    // Half of them with a valid CDR little-endian header, so that decoding
    // gets past the encapsulation and into the fields.
    if (i % 2 == 0 && sample.bytes.size() >= 4) {
      sample.bytes[0] = 0;
      sample.bytes[1] = 1;
      sample.bytes[2] = 0;
      sample.bytes[3] = 0;
    }
    ASSERT_TRUE(writer->write(&sample));
  }
  // Then a real grant in the same byte stream.
  msg::CycleGrant real = MakeGrant(task, 1);
  msg::CycleGrantPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&real, &payload));
  sample.bytes.assign(payload.data, payload.data + payload.length);
  ASSERT_TRUE(writer->write(&sample));
  EXPECT_TRUE(WaitUntil([&] { return good.load() == 1; }, 10.0)) << "the real grant after the garbage";
  const auto stats = grants.stats();
  const uint64_t undecodable = UndecodableSamples<msg::CycleGrant>() - undecodable_before;
  EXPECT_EQ(other.load(), 0) << "garbage reached the callback";
  EXPECT_GE(undecodable + stats.rejected, static_cast<uint64_t>(kPayloads * 9 / 10))
      << "undecodable " << undecodable << ", rejected " << stats.rejected;
  std::printf("random payloads: %llu undecodable, %llu decoded but rejected\n",
              static_cast<unsigned long long>(undecodable), static_cast<unsigned long long>(stats.rejected));
}

}  // namespace
}  // namespace verge::dds
