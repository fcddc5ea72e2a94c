#include "scheduler/task_owners.h"

#include <algorithm>

namespace verge::sched {

bool TaskOwners::Conflicts(const std::string& task, const std::string& participant) const {
  if (participant.empty()) return false;
  const auto it = owners_.find(task);
  return it != owners_.end() && it->second != participant;
}

void TaskOwners::Own(const std::string& task, const std::string& participant) {
  if (participant.empty()) return;
  owners_.try_emplace(task, participant);
}

void TaskOwners::Claim(const std::string& task, const std::string& participant) {
  if (participant.empty() || !Conflicts(task, participant)) return;
  auto& list = claimants_[task];
  list.erase(std::remove(list.begin(), list.end(), participant), list.end());
  list.push_back(participant);
  constexpr size_t kMaxClaimants = 8;  // bounded, whoever floods
  if (list.size() > kMaxClaimants) list.erase(list.begin());
}

std::vector<TaskOwners::Handover> TaskOwners::OnParticipantGone(const std::string& participant) {
  std::vector<Handover> out;
  for (auto it = claimants_.begin(); it != claimants_.end();) {
    auto& list = it->second;
    list.erase(std::remove(list.begin(), list.end(), participant), list.end());
    it = list.empty() ? claimants_.erase(it) : std::next(it);
  }
  for (auto it = owners_.begin(); it != owners_.end();) {
    if (it->second != participant) {
      ++it;
      continue;
    }
    Handover h{it->first, participant, ""};
    if (auto c = claimants_.find(it->first); c != claimants_.end()) {
      h.to = c->second.back();
      c->second.pop_back();
      if (c->second.empty()) claimants_.erase(c);
      it->second = h.to;
      ++it;
    } else {
      it = owners_.erase(it);
    }
    out.push_back(std::move(h));
  }
  return out;
}

void TaskOwners::Release(const std::string& task) {
  owners_.erase(task);
  claimants_.erase(task);
}

std::optional<std::string> TaskOwners::owner(const std::string& task) const {
  const auto it = owners_.find(task);
  if (it == owners_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> TaskOwners::claimants(const std::string& task) const {
  const auto it = claimants_.find(task);
  return it == claimants_.end() ? std::vector<std::string>{} : it->second;
}

}  // namespace verge::sched
