// GrantReaderGate (no DDS): a task is reachable only while the grant writer
// has matched a grant reader of its latest profile's participant. The core's
// side (SchedulerConfig::require_grant_reader) is in test_scheduler_core.cpp.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"
#include "scheduler/grant_reader_gate.h"

namespace verge::sched {
namespace {

// Participants (GUID prefixes) and endpoint GUIDs as dds/endpoint.h reports
// them (MatchEvent::participant, MatchEvent::peer).
const std::string kComponent = "010f3a2b11220000aabbccdd";
const std::string kRestarted = "010f3a2b11220000aabbccee";
const std::string kObserver = "010f3a2b1122000011111111";
std::string Endpoint(const std::string& participant, const std::string& entity) { return participant + entity; }
const std::string kGrantReader = Endpoint(kComponent, "00000207");

// The race of docs/RELIABILITY.md: the profile arrives before the grant
// writer matched the reader created just before it. Reachable only once both are known.
TEST(SchedulerGrantReaderGate, ProfileBeforeItsReaderMatchedIsNotReachableUntilTheMatch) {
  GrantReaderGate gate(2.0);
  gate.OnProfileWriter("vergence", kComponent, 0.0);
  EXPECT_FALSE(gate.Reachable("vergence"));
  EXPECT_TRUE(gate.TakeChanged().empty());  // unknown -> unreachable is no change
  gate.OnGrantReader(Endpoint(kObserver, "00000207"), kObserver, true, 0.01);  // someone else's reader
  EXPECT_FALSE(gate.Reachable("vergence"));
  gate.OnGrantReader(kGrantReader, kComponent, true, 0.02);
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
  EXPECT_TRUE(gate.TakeChanged().empty());
  EXPECT_FALSE(gate.Reachable("other"));
}

// The writer's side of a match can come before the reader's (a volatile
// reader drops what arrives before it knows the writer): with a settle, a
// reader counts only that long after its match; Poll() and next_settle_s()
// let the caller act when it passes. A reader lost and matched again settles anew.
TEST(SchedulerGrantReaderGate, AMatchedReaderCountsOnlyOnceItHasSettled) {
  GrantReaderGate gate(2.0, 0.25);
  gate.OnProfileWriter("vergence", kComponent, 0.0);
  EXPECT_FALSE(gate.next_settle_s().has_value());
  gate.OnGrantReader(kGrantReader, kComponent, true, 1.0);
  EXPECT_FALSE(gate.Reachable("vergence"));
  ASSERT_TRUE(gate.next_settle_s().has_value());
  EXPECT_DOUBLE_EQ(*gate.next_settle_s(), 1.25);
  gate.Poll(1.2);
  EXPECT_FALSE(gate.Reachable("vergence"));
  EXPECT_TRUE(gate.TakeChanged().empty());
  gate.Poll(1.25);
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
  EXPECT_FALSE(gate.next_settle_s().has_value());
  // Matched again (a repeated match event) does not restart the settle.
  gate.OnGrantReader(kGrantReader, kComponent, true, 2.0);
  EXPECT_TRUE(gate.Reachable("vergence"));
  gate.OnGrantReader(kGrantReader, kComponent, false, 3.0);
  EXPECT_FALSE(gate.Reachable("vergence"));
  gate.OnGrantReader(kGrantReader, kComponent, true, 4.0);
  EXPECT_FALSE(gate.Reachable("vergence"));
  gate.Poll(4.25);
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_THROW(GrantReaderGate(2.0, -1.0), InputError);
}

TEST(SchedulerGrantReaderGate, ReaderMatchedBeforeTheProfileIsReachableAtOnce) {
  GrantReaderGate gate(2.0);
  gate.OnGrantReader(kGrantReader, kComponent, true, 0.0);
  gate.OnProfileWriter("vergence", kComponent, 0.1);
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
  EXPECT_FALSE(gate.next_report_s().has_value());
  // More profiles from the same participant change nothing.
  gate.OnProfileWriter("vergence", kComponent, 0.2);
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_TRUE(gate.TakeChanged().empty());
}

TEST(SchedulerGrantReaderGate, UnmatchedReaderMakesTheTaskUnreachableUntilAReaderMatchesAgain) {
  GrantReaderGate gate(2.0);
  gate.OnGrantReader(kGrantReader, kComponent, true, 0.0);
  const std::string second_reader = Endpoint(kComponent, "00000407");
  gate.OnGrantReader(second_reader, kComponent, true, 0.0);
  gate.OnProfileWriter("vergence", kComponent, 0.0);
  gate.TakeChanged();
  gate.OnGrantReader(kGrantReader, kComponent, false, 1.0);  // one of two readers left
  EXPECT_TRUE(gate.Reachable("vergence"));
  gate.OnGrantReader(second_reader, kComponent, false, 1.5);  // the last one: the component died
  EXPECT_FALSE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
  gate.OnGrantReader(second_reader, kComponent, false, 1.6);  // a repeated loss is nothing
  EXPECT_TRUE(gate.TakeChanged().empty());
  gate.OnGrantReader(kGrantReader, kComponent, true, 3.0);
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
}

// A component restarted faster than the old one's lease: its new profiles
// come from a new participant whose reader has not matched yet, while the old
// (dead) participant's reader is still matched. The task waits for the new one.
TEST(SchedulerGrantReaderGate, ProfilesFromANewParticipantWaitForItsReaderNotTheOldOne) {
  GrantReaderGate gate(2.0);
  gate.OnGrantReader(kGrantReader, kComponent, true, 0.0);
  gate.OnProfileWriter("vergence", kComponent, 0.0);
  ASSERT_TRUE(gate.Reachable("vergence"));
  gate.TakeChanged();
  gate.OnProfileWriter("vergence", kRestarted, 5.0);
  EXPECT_FALSE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
  ASSERT_TRUE(gate.next_report_s().has_value());
  EXPECT_DOUBLE_EQ(*gate.next_report_s(), 7.0);  // the wait starts at the new profile
  gate.OnGrantReader(Endpoint(kRestarted, "00000207"), kRestarted, true, 5.1);
  EXPECT_TRUE(gate.Reachable("vergence"));
  gate.OnGrantReader(kGrantReader, kComponent, false, 6.0);  // the old lease expires: no matter
  EXPECT_TRUE(gate.Reachable("vergence"));
  EXPECT_EQ(gate.TakeChanged(), std::vector<std::string>{"vergence"});
}

// Bounded: a wait is reported once after report_after_s, the task still unreachable.
TEST(SchedulerGrantReaderGate, AWaitLongerThanTheBoundIsReportedOncePerWait) {
  GrantReaderGate gate(2.0);
  gate.OnProfileWriter("lonely", kComponent, 10.0);
  gate.OnProfileWriter("other", kObserver, 11.0);
  ASSERT_TRUE(gate.next_report_s().has_value());
  EXPECT_DOUBLE_EQ(*gate.next_report_s(), 12.0);
  EXPECT_TRUE(gate.TakeOverdue(11.9).empty());
  auto overdue = gate.TakeOverdue(12.5);
  ASSERT_EQ(overdue.size(), 1u);
  EXPECT_EQ(overdue[0].task, "lonely");
  EXPECT_DOUBLE_EQ(overdue[0].waited_s, 2.5);
  EXPECT_FALSE(gate.Reachable("lonely"));
  EXPECT_DOUBLE_EQ(*gate.next_report_s(), 13.0);  // "other" next
  overdue = gate.TakeOverdue(20.0);
  ASSERT_EQ(overdue.size(), 1u);
  EXPECT_EQ(overdue[0].task, "other");
  EXPECT_TRUE(gate.TakeOverdue(30.0).empty());  // each wait once
  EXPECT_FALSE(gate.next_report_s().has_value());
  // Matched, then lost: a new wait, reported again.
  gate.OnGrantReader(kGrantReader, kComponent, true, 31.0);
  EXPECT_TRUE(gate.Reachable("lonely"));
  EXPECT_TRUE(gate.TakeOverdue(40.0).empty());
  gate.OnGrantReader(kGrantReader, kComponent, false, 41.0);
  EXPECT_TRUE(gate.TakeOverdue(42.9).empty());
  overdue = gate.TakeOverdue(43.0);
  ASSERT_EQ(overdue.size(), 1u);
  EXPECT_EQ(overdue[0].task, "lonely");
}

TEST(SchedulerGrantReaderGate, EmptyParticipantsAreIgnored) {
  GrantReaderGate gate(1.0);
  gate.OnProfileWriter("t", "", 0);
  gate.OnGrantReader(kGrantReader, "", true, 0);
  EXPECT_FALSE(gate.Reachable("t"));
  EXPECT_FALSE(gate.next_report_s().has_value());
  EXPECT_THROW(GrantReaderGate(-1.0), std::exception);
}

}  // namespace
}  // namespace verge::sched
