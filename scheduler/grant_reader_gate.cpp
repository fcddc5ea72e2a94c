#include "scheduler/grant_reader_gate.h"

#include "common/yaml_util.h"

namespace verge::sched {

GrantReaderGate::GrantReaderGate(double report_after_s, double settle_s)
    : report_after_s_(report_after_s), settle_s_(settle_s) {
  RequireInRange(report_after_s, 0, 1e9, "grant reader gate: report_after_s");
  RequireInRange(settle_s, 0, 1e9, "grant reader gate: settle_s");
}

void GrantReaderGate::Update(const std::string& name, Task& task, double now_s) {
  bool reachable = false;
  if (const auto it = readers_.find(task.participant); it != readers_.end())
    for (const auto& [guid, matched_at] : it->second) reachable = reachable || matched_at + settle_s_ <= now_s;
  if (reachable == task.reachable) return;
  task.reachable = reachable;
  changed_.insert(name);
  if (!reachable) {
    task.waiting_since_s = now_s;
    task.reported = false;
  }
}

void GrantReaderGate::OnProfileWriter(const std::string& task, const std::string& participant, double now_s) {
  if (participant.empty()) return;
  auto [it, inserted] = tasks_.try_emplace(task);
  Task& t = it->second;
  if (!inserted && t.participant == participant) return;
  t.participant = participant;
  if (!t.reachable) {
    // First seen, or another participant while still waiting (a restart): a new wait.
    t.waiting_since_s = now_s;
    t.reported = false;
  }
  Update(task, t, now_s);
}

void GrantReaderGate::OnGrantReader(const std::string& reader_guid, const std::string& participant, bool matched,
                                    double now_s) {
  if (participant.empty()) return;
  if (matched) {
    readers_[participant].try_emplace(reader_guid, now_s);
  } else {
    auto it = readers_.find(participant);
    if (it == readers_.end()) return;
    it->second.erase(reader_guid);
    if (it->second.empty()) readers_.erase(it);
  }
  for (auto& [name, t] : tasks_)
    if (t.participant == participant) Update(name, t, now_s);
}

void GrantReaderGate::Poll(double now_s) {
  for (auto& [name, t] : tasks_)
    if (!t.reachable) Update(name, t, now_s);
}

std::optional<double> GrantReaderGate::next_settle_s() const {
  std::optional<double> next;
  for (const auto& [name, t] : tasks_) {
    if (t.reachable) continue;
    const auto it = readers_.find(t.participant);
    if (it == readers_.end()) continue;
    for (const auto& [guid, matched_at] : it->second)
      if (!next || matched_at + settle_s_ < *next) next = matched_at + settle_s_;
  }
  return next;
}

bool GrantReaderGate::Reachable(const std::string& task) const {
  const auto it = tasks_.find(task);
  return it != tasks_.end() && it->second.reachable;
}

std::vector<std::string> GrantReaderGate::TakeChanged() {
  std::vector<std::string> out(changed_.begin(), changed_.end());
  changed_.clear();
  return out;
}

std::vector<GrantReaderGate::Overdue> GrantReaderGate::TakeOverdue(double now_s) {
  std::vector<Overdue> out;
  for (auto& [name, t] : tasks_) {
    if (t.reachable || t.reported || now_s - t.waiting_since_s < report_after_s_) continue;
    t.reported = true;
    out.push_back({name, now_s - t.waiting_since_s});
  }
  return out;
}

std::optional<double> GrantReaderGate::next_report_s() const {
  std::optional<double> next;
  for (const auto& [name, t] : tasks_) {
    if (t.reachable || t.reported) continue;
    const double due = t.waiting_since_s + report_after_s_;
    if (!next || due < *next) next = due;
  }
  return next;
}

}  // namespace verge::sched
