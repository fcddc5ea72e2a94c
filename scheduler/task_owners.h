// TaskOwners: which DDS participant serves each task (defence in depth on an
// open DDS domain without DDS Security; docs/SCHEDULER.md, "Task owners").
//
// The participant whose profile for a task the scheduler accepted first owns
// the task. Profiles, requests and outcomes naming the task from any other
// participant are conflicts: the scheduler logs and counts them, and they
// reach neither the core (planning) nor the grant-reader gate. A profile of
// a conflicting participant is a claim: when the owner leaves (its
// participant said goodbye or its lease expired), the latest claimant still
// alive takes the task over, and the scheduler replays the profiles it held
// back for it (a process restarted faster than the old one's lease). A task
// that left (its overall profile disposed) has no owner any more.
//
// Pure bookkeeping: no DDS, one thread. Participants are GUID prefixes
// (SampleMeta::participant); "" (unknown) is never a conflict.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace verge::sched {

class TaskOwners {
 public:
  // Another participant than `participant` owns `task`.
  bool Conflicts(const std::string& task, const std::string& participant) const;
  // `participant` owns `task` from now on, unless another does already.
  void Own(const std::string& task, const std::string& participant);
  // A conflicting profile of `participant` for `task`: it becomes the latest claimant.
  void Claim(const std::string& task, const std::string& participant);

  struct Handover {
    std::string task;
    std::string from;  // the owner that left
    std::string to;    // the claimant that owns it now; "" none (the task is free)
  };
  // `participant` left: the tasks it owned go to their latest claimant (or
  // are freed); its claims are dropped.
  std::vector<Handover> OnParticipantGone(const std::string& participant);
  // The task left: no owner, no claimants.
  void Release(const std::string& task);

  std::optional<std::string> owner(const std::string& task) const;
  std::vector<std::string> claimants(const std::string& task) const;  // oldest first

 private:
  std::map<std::string, std::string> owners_;                  // task -> participant
  std::map<std::string, std::vector<std::string>> claimants_;  // task -> participants, latest last
};

}  // namespace verge::sched
