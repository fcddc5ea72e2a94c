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

}  // namespace
}  // namespace verge::dds
