// GrantReaderGate: which tasks the scheduler's grant writer can reach.
//
// The grant topic is volatile: a grant written before the grant writer has
// matched a task's grant reader never reaches that reader. A task announces
// itself with its profile, typically a few milliseconds after creating its
// grant reader, and Fast DDS discovers the two endpoints in no fixed order,
// so a grant planned on the first profile could miss the reader (seen once in
// 8 runs of the fault tests: docs/RELIABILITY.md, "Faults: processes").
//
// The gate joins the two topics by DDS participant: the GUID prefix that
// dds/endpoint.h reports with every sample and match (SampleMeta::participant,
// MatchEvent::participant). A task is *reachable* while the grant writer has
// matched at least one grant reader of the participant that wrote the task's
// latest accepted profile. The scheduler grants reachable tasks only
// (SchedulerCore::SetGrantReader). A task whose reader goes away (its process
// died, or it deleted the reader) is not granted again until a reader of its
// participant matches; a task whose profiles now come from another
// participant (a process restarted faster than the old one's lease) waits
// for a reader of the new one, not the old one's (lost, not yet unmatched).
// A reader counts once it has been matched for `settle_s` (the scheduler:
// grant_reader_settle_s, 0.25 s): see the constructor.
// Only profiles move a task: they make it a task for the core, and an
// accepted request or outcome naming a task may come from anyone.
//
// Bound: waiting for a reader is never silent. An unreachable task that has
// waited `report_after_s` is returned once by TakeOverdue() (the scheduler
// logs a warning and counts it); it still gets no grant until a reader
// matches, since a grant it cannot receive would be a lost outcome. A wait
// starts when the task's first profile arrives, when it loses its last
// reader, and when its profiles start coming from another participant.
//
// Pure bookkeeping: no DDS, one thread, times on the caller's clock.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace verge::sched {

class GrantReaderGate {
 public:
  // `report_after_s` >= 0 and `settle_s` >= 0, on the clock of the times
  // passed below. A matched reader counts only `settle_s` after its match:
  // the writer's side of a match can come before the reader's, and a
  // volatile reader drops what it receives before it knows the writer
  // (eProsima/Fast-DDS#2641); the settle gives the reader's side time.
  explicit GrantReaderGate(double report_after_s, double settle_s = 0);

  // An accepted profile of `task` came from a writer of `participant`.
  // An empty participant is ignored (as in OnGrantReader).
  void OnProfileWriter(const std::string& task, const std::string& participant, double now_s);
  // The grant writer matched (`matched`) or lost the reader `reader_guid` of `participant`.
  void OnGrantReader(const std::string& reader_guid, const std::string& participant, bool matched, double now_s);

  // Re-evaluates every task at `now_s` (a settle may have passed).
  void Poll(double now_s);
  // When the next settle passes; nullopt if none is pending.
  std::optional<double> next_settle_s() const;

  bool Reachable(const std::string& task) const;
  // Tasks whose reachability changed since the last call, each once, in name order.
  std::vector<std::string> TakeChanged();

  struct Overdue {
    std::string task;
    double waited_s = 0;
  };
  // Unreachable tasks whose current wait reached `report_after_s` and was
  // not reported yet; each wait is reported once.
  std::vector<Overdue> TakeOverdue(double now_s);
  // When the next unreported wait becomes overdue; nullopt if none.
  std::optional<double> next_report_s() const;

 private:
  struct Task {
    std::string participant;  // of its latest accepted profile
    bool reachable = false;
    double waiting_since_s = 0;
    bool reported = false;
  };
  void Update(const std::string& name, Task& task, double now_s);

  double report_after_s_;
  double settle_s_;
  std::map<std::string, Task> tasks_;
  std::map<std::string, std::map<std::string, double>> readers_;  // participant -> its matched grant readers, matched at
  std::set<std::string> changed_;
};

}  // namespace verge::sched
