// TaskOwners: the participant whose profile made a task serves it; others
// are conflicts until it leaves; the latest claimant then takes over.
#include <gtest/gtest.h>

#include "scheduler/task_owners.h"

namespace verge::sched {
namespace {

TEST(TaskOwners, TheFirstOwnerKeepsTheTaskAgainstOtherParticipants) {
  TaskOwners owners;
  EXPECT_FALSE(owners.Conflicts("vergence", "real"));  // nobody owns it yet
  owners.Own("vergence", "real");
  owners.Own("vergence", "rogue");  // too late
  EXPECT_EQ(owners.owner("vergence"), "real");
  EXPECT_FALSE(owners.Conflicts("vergence", "real"));
  EXPECT_TRUE(owners.Conflicts("vergence", "rogue"));
  EXPECT_FALSE(owners.Conflicts("vergence", ""));  // unknown participant: not judged
  EXPECT_FALSE(owners.Conflicts("other", "rogue"));
}

TEST(TaskOwners, AForgerLeavingChangesNothing) {
  TaskOwners owners;
  owners.Own("vergence", "real");
  owners.Claim("vergence", "rogue");
  EXPECT_EQ(owners.claimants("vergence"), std::vector<std::string>{"rogue"});
  EXPECT_TRUE(owners.OnParticipantGone("rogue").empty());
  EXPECT_EQ(owners.owner("vergence"), "real");
  EXPECT_TRUE(owners.claimants("vergence").empty());
}

TEST(TaskOwners, WhenTheOwnerLeavesTheLatestClaimantTakesOver) {
  TaskOwners owners;
  owners.Own("vergence", "old");
  owners.Own("anytime", "old");
  owners.Claim("vergence", "a");
  owners.Claim("vergence", "b");
  owners.Claim("vergence", "a");  // a claimed last
  owners.Claim("vergence", "old");  // the owner is no claimant
  EXPECT_EQ(owners.claimants("vergence"), (std::vector<std::string>{"b", "a"}));
  const auto handovers = owners.OnParticipantGone("old");
  ASSERT_EQ(handovers.size(), 2u);
  EXPECT_EQ(handovers[0].task, "anytime");
  EXPECT_EQ(handovers[0].to, "");
  EXPECT_EQ(handovers[1].task, "vergence");
  EXPECT_EQ(handovers[1].from, "old");
  EXPECT_EQ(handovers[1].to, "a");
  EXPECT_EQ(owners.owner("vergence"), "a");
  EXPECT_FALSE(owners.owner("anytime").has_value());
  EXPECT_TRUE(owners.Conflicts("vergence", "b"));
  owners.Release("vergence");
  EXPECT_FALSE(owners.Conflicts("vergence", "b"));
}

TEST(TaskOwners, ClaimantsAreBounded) {
  TaskOwners owners;
  owners.Own("t", "owner");
  for (int i = 0; i < 100; ++i) owners.Claim("t", std::string("p").append(std::to_string(i)));
  const auto c = owners.claimants("t");
  ASSERT_EQ(c.size(), 8u);
  EXPECT_EQ(c.back(), "p99");
}

}  // namespace
}  // namespace verge::sched
