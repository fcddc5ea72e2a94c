#include "dds/grant_tracker.h"

#include <fmt/format.h>

namespace verge::dds {

GrantKey KeyOf(const msg::GrantId& id) { return GrantKey{id.epoch(), id.seq()}; }

msg::GrantId MakeGrantId(uint64_t epoch, uint64_t seq) {
  msg::GrantId id;
  id.epoch(epoch);
  id.seq(seq);
  return id;
}

std::string ToString(const msg::GrantId& id) { return fmt::format("{}:{}", id.epoch(), id.seq()); }

const char* ToString(GrantTracker::Decision decision) {
  using D = GrantTracker::Decision;
  switch (decision) {
    case D::kStart: return "start";
    case D::kRevise: return "revise";
    case D::kRevoke: return "revoke";
    case D::kIgnoreRepeated: return "ignore-repeated";
    case D::kIgnoreOlder: return "ignore-older";
    case D::kIgnoreFinished: return "ignore-finished";
    case D::kIgnoreOtherTask: return "ignore-other-task";
    case D::kIgnoreUnknown: return "ignore-unknown";
    case D::kRejectStale: return "reject-stale";
  }
  return "?";
}

GrantTracker::GrantTracker(std::string task, size_t capacity)
    : task_(std::move(task)), capacity_(capacity == 0 ? 1 : capacity) {}

void GrantTracker::Remember(const GrantKey& key, const Entry& entry) {
  auto [it, inserted] = entries_.insert_or_assign(key, entry);
  if (!inserted) return;
  order_.push_back(key);
  while (order_.size() > capacity_) {
    entries_.erase(order_.front());
    order_.pop_front();
  }
}

GrantTracker::Result GrantTracker::Accept(const msg::CycleGrant& grant, double now_unix_s) {
  using D = Decision;
  if (!task_.empty() && grant.task().to_string() != task_) {
    return {D::kIgnoreOtherTask, 0, "grant for task '" + grant.task().to_string() + "'"};
  }
  const GrantKey key = KeyOf(grant.id());
  const uint32_t revision = grant.revision();
  std::lock_guard lock(mutex_);
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    if (grant.cycles() == 0) {
      return {D::kIgnoreUnknown, 0, fmt::format("revision {} revokes grant {}, never started", revision,
                                                ToString(grant.id()))};
    }
    // Revision 0 was checked by Validate(); a first-seen later revision (this
    // task joined late) must still be fresh to be worth starting.
    const double late_s = now_unix_s - grant.start_unix_s();
    if (revision > 0 && late_s > grant.period_s()) {
      return {D::kRejectStale, 0, fmt::format("revision {} of grant {} under way for {:.3f} s", revision,
                                              ToString(grant.id()), late_s)};
    }
    Remember(key, Entry{revision, grant.cycles(), false});
    return {D::kStart, grant.cycles(), ""};
  }
  Entry& entry = it->second;
  if (entry.finished) return {D::kIgnoreFinished, 0, fmt::format("grant {} already finished", ToString(grant.id()))};
  if (revision == entry.revision) {
    return {D::kIgnoreRepeated, 0, fmt::format("revision {} of grant {} again", revision, ToString(grant.id()))};
  }
  if (revision < entry.revision) {
    return {D::kIgnoreOlder, 0, fmt::format("revision {} of grant {} after revision {}", revision,
                                            ToString(grant.id()), entry.revision)};
  }
  entry.revision = revision;
  entry.cycles = grant.cycles();
  if (grant.cycles() == 0) {
    entry.finished = true;
    return {D::kRevoke, 0, ""};
  }
  return {D::kRevise, grant.cycles(), ""};
}

void GrantTracker::Finish(const msg::GrantId& id) {
  std::lock_guard lock(mutex_);
  const GrantKey key = KeyOf(id);
  auto it = entries_.find(key);
  if (it != entries_.end()) {
    it->second.finished = true;
  } else {
    Remember(key, Entry{0, 0, true});
  }
}

std::optional<uint32_t> GrantTracker::revision(const msg::GrantId& id) const {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(KeyOf(id));
  if (it == entries_.end()) return std::nullopt;
  return it->second.revision;
}

size_t GrantTracker::tracked() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace verge::dds
