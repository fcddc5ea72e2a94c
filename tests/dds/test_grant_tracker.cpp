// Revision idempotency of grants: later revisions set a new total, 0 revokes,
// repeated or older revisions are ignored.
#include <gtest/gtest.h>

#include "dds/grant_tracker.h"
#include "dds_test_util.h"

namespace verge::dds {
namespace {

using D = GrantTracker::Decision;
using testing::MakeGrant;

TEST(GrantTracker, NewGrantStartsAndRepeatIsIgnored) {
  GrantTracker tracker("vergence");
  const auto grant = MakeGrant("vergence", 1, 0, 5);
  auto first = tracker.Accept(grant, UnixTimeNow());
  EXPECT_EQ(first.decision, D::kStart);
  EXPECT_EQ(first.cycles, 5);
  EXPECT_EQ(tracker.Accept(grant, UnixTimeNow()).decision, D::kIgnoreRepeated);
}

TEST(GrantTracker, LaterRevisionShortensAndZeroRevokes) {
  GrantTracker tracker("vergence");
  const double now = UnixTimeNow();
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 0, 5), now).decision, D::kStart);
  auto shortened = tracker.Accept(MakeGrant("vergence", 1, 1, 2), now);
  EXPECT_EQ(shortened.decision, D::kRevise);
  EXPECT_EQ(shortened.cycles, 2);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 0, 5), now).decision, D::kIgnoreOlder);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 1, 2), now).decision, D::kIgnoreRepeated);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 3, 0), now).decision, D::kRevoke);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 4, 3), now).decision, D::kIgnoreFinished);
  EXPECT_EQ(tracker.revision(MakeGrantId(1000, 1)), 3u);
}

TEST(GrantTracker, SkippedRevisionNumbersStillApply) {
  GrantTracker tracker("vergence");
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 9, 0, 5), UnixTimeNow()).decision, D::kStart);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 9, 7, 4), UnixTimeNow()).decision, D::kRevise);
}

TEST(GrantTracker, OtherTasksAreIgnored) {
  GrantTracker tracker("vergence");
  EXPECT_EQ(tracker.Accept(MakeGrant("anytime-a", 1), UnixTimeNow()).decision, D::kIgnoreOtherTask);
  GrantTracker everyone("");
  EXPECT_EQ(everyone.Accept(MakeGrant("anytime-a", 1), UnixTimeNow()).decision, D::kStart);
}

TEST(GrantTracker, FinishedGrantIgnoresLaterRevisions) {
  GrantTracker tracker("vergence");
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 2, 0, 3), UnixTimeNow()).decision, D::kStart);
  tracker.Finish(MakeGrantId(1000, 2));
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 2, 1, 1), UnixTimeNow()).decision, D::kIgnoreFinished);
}

TEST(GrantTracker, LateJoinerRejectsGrantsUnderWayAndUnknownRevocations) {
  GrantTracker tracker("vergence");
  const double now = UnixTimeNow();
  auto under_way = MakeGrant("vergence", 3, 2, 4);
  under_way.start_unix_s(now - 3.0);  // more than one period (0.7 s) ago
  EXPECT_EQ(tracker.Accept(under_way, now).decision, D::kRejectStale);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 4, 1, 0), now).decision, D::kIgnoreUnknown);
  // A first-seen later revision that is still fresh starts.
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 5, 1, 2), now).decision, D::kStart);
}

TEST(GrantTracker, RemembersABoundedNumberOfGrants) {
  GrantTracker tracker("vergence", 16);
  for (uint64_t seq = 0; seq < 100; ++seq) tracker.Accept(MakeGrant("vergence", seq), UnixTimeNow());
  EXPECT_EQ(tracker.tracked(), 16u);
  EXPECT_FALSE(tracker.revision(MakeGrantId(1000, 0)).has_value());
  EXPECT_TRUE(tracker.revision(MakeGrantId(1000, 99)).has_value());
}

TEST(GrantTracker, EpochsKeepGrantsApart) {
  GrantTracker tracker("vergence");
  auto old_epoch = MakeGrant("vergence", 1);
  auto new_epoch = MakeGrant("vergence", 1);
  new_epoch.id().epoch(2000);
  EXPECT_EQ(tracker.Accept(old_epoch, UnixTimeNow()).decision, D::kStart);
  EXPECT_EQ(tracker.Accept(new_epoch, UnixTimeNow()).decision, D::kStart);
  EXPECT_EQ(ToString(new_epoch.id()), "2000:1");
}

// A copy of a real grant from another writer (a second participant, or a
// second writer in the same one) neither revises nor revokes it.
TEST(GrantTracker, LaterRevisionsOnlyFromTheWriterOfTheFirst) {
  GrantTracker tracker("vergence");
  const double now = UnixTimeNow();
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 0, 5), now, "writer-a").decision, D::kStart);
  const auto forged = tracker.Accept(MakeGrant("vergence", 1, 1, 0), now, "writer-b");
  EXPECT_EQ(forged.decision, D::kRejectForeignWriter);
  EXPECT_FALSE(forged.acts());
  EXPECT_NE(forged.reason.find("writer-b"), std::string::npos) << forged.reason;
  EXPECT_NE(forged.reason.find("writer-a"), std::string::npos) << forged.reason;
  EXPECT_EQ(tracker.revision(MakeGrantId(1000, 1)), 0u);  // unchanged
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 1, 3), now, "writer-b").decision, D::kRejectForeignWriter);
  // The grant's own writer still revises and revokes it.
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 1, 3), now, "writer-a").decision, D::kRevise);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 1, 2, 0), now, "writer-a").decision, D::kRevoke);
  // A first-seen later revision pins its own writer.
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 2, 3, 2), now, "writer-c").decision, D::kStart);
  EXPECT_EQ(tracker.Accept(MakeGrant("vergence", 2, 4, 0), now, "writer-a").decision, D::kRejectForeignWriter);
  EXPECT_STREQ(ToString(D::kRejectForeignWriter), "reject-foreign-writer");
}

GrantLimits Limits() {
  return GrantLimits{.period_s = 0.7, .period_tolerance = 0.05, .max_duration_s = 20.0, .max_start_ahead_s = 30.0,
                     .max_pending = 4};
}

TEST(GrantLimits, PeriodLengthStartAheadAndQueueAreBoundedNamingTheKey) {
  const double now = UnixTimeNow();
  auto g = MakeGrant("vergence", 1, 0, 5);
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, false), "");
  g.period_s(0.7 * 1.04);
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, false), "");
  g.period_s(30.0);  // in range for Validate(), frozen for 30 s a cycle
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, false),
            "grants.period_tolerance: period_s 30.000 s is not 0.700 s +- 5% (executor.tick_period_s / time_scale)");
  g.period_s(0.7 * 1.06);
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, false).rfind("grants.period_tolerance:", 0), 0u);
  g.period_s(0.7);
  g.cycles(1000);  // 700 s
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, false),
            "grants.max_duration_s: 1000 cycles x 0.700 s = 700.0 s, more than 20.0 s");
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, true).rfind("grants.max_duration_s:", 0), 0u);  // revisions too
  g.cycles(5);
  g.start_unix_s(now + 3600);
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, false), "grants.max_start_ahead_s: starts 3600.0 s ahead, more than 30.0 s");
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 0, true), "");  // a revision keeps its grant's start
  g.start_unix_s(now);
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 3, false), "");
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 4, false), "grants.max_pending: 4 grants already waiting");
  EXPECT_EQ(CheckGrantLimits(g, Limits(), now, 4, true), "");  // a revision adds no grant
}

TEST(GrantSourcePin, NormalisesThePeerEventsPrefix) {
  EXPECT_EQ(NormaliseGuidPrefix("01.0F.a2.00.00.00.00.00.00.00.00.ff"), "010fa20000000000000000ff");
  EXPECT_EQ(NormaliseGuidPrefix("010fa20000000000000000ff"), "010fa20000000000000000ff");
}

TEST(GrantSourcePin, ServesTheFirstMatchedSchedulerOnlyUntilItLeaves) {
  GrantSourcePin pin("scheduler");
  const std::string real = "aa0000000000000000000001", rogue = "bb0000000000000000000002",
                    twin = "cc0000000000000000000003";
  EXPECT_NE(pin.Check(real), "");  // nobody known yet
  pin.OnPeer("rogue", "bb.00.00.00.00.00.00.00.00.00.00.02", true);
  pin.OnWriter(rogue, "w-rogue", true);
  EXPECT_FALSE(pin.pinned().has_value());  // not named as configured
  pin.OnPeer("scheduler", "aa.00.00.00.00.00.00.00.00.00.00.01", true);
  pin.OnWriter(real, "w-real", true);
  ASSERT_EQ(pin.pinned(), real);
  EXPECT_EQ(pin.Check(real), "");
  const std::string why = pin.Check(rogue);
  EXPECT_EQ(why, "from participant 'rogue' (" + rogue + "), not the scheduler participant 'scheduler' (" + real + ")");
  // A second participant with the same name is a conflict, never served.
  pin.OnPeer("scheduler", twin, true);
  pin.OnWriter(twin, "w-twin", true);
  pin.OnWriter(twin, "w-twin2", true);
  EXPECT_EQ(pin.conflicts(), 1u);
  EXPECT_EQ(pin.pinned(), real);
  EXPECT_NE(pin.Check(twin), "");
  // The rogue leaving changes nothing; the pinned one leaving hands over to
  // the other matched scheduler (a restarted scheduler).
  pin.OnPeer("rogue", rogue, false);
  EXPECT_EQ(pin.pinned(), real);
  pin.OnPeer("scheduler", real, false);
  EXPECT_EQ(pin.pinned(), twin);
  EXPECT_EQ(pin.Check(twin), "");
  EXPECT_NE(pin.Check(real), "");
}

}  // namespace
}  // namespace verge::dds
