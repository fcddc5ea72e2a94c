#include "dds/grant_tracker.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/log.h"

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
    case D::kRejectForeignWriter: return "reject-foreign-writer";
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

GrantTracker::Result GrantTracker::Accept(const msg::CycleGrant& grant, double now_unix_s, const std::string& writer) {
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
    Remember(key, Entry{revision, grant.cycles(), false, writer});
    return {D::kStart, grant.cycles(), ""};
  }
  Entry& entry = it->second;
  if (!writer.empty() && !entry.writer.empty() && writer != entry.writer) {
    return {D::kRejectForeignWriter, 0, fmt::format("revision {} of grant {} from writer {}, not {} (its first revision's)",
                                                    revision, ToString(grant.id()), writer, entry.writer)};
  }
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
    Remember(key, Entry{0, 0, true, ""});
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

std::string CheckGrantLimits(const msg::CycleGrant& grant, const GrantLimits& limits, double now_unix_s,
                             size_t pending, bool is_revision) {
  const double period = grant.period_s();
  if (!(std::abs(period - limits.period_s) <= limits.period_tolerance * limits.period_s)) {
    return fmt::format("grants.period_tolerance: period_s {:.3f} s is not {:.3f} s +- {:.0f}% "
                       "(executor.tick_period_s / time_scale)",
                       period, limits.period_s, limits.period_tolerance * 100.0);
  }
  const double duration = grant.cycles() * period;
  if (duration > limits.max_duration_s) {
    return fmt::format("grants.max_duration_s: {} cycles x {:.3f} s = {:.1f} s, more than {:.1f} s", grant.cycles(),
                       period, duration, limits.max_duration_s);
  }
  if (is_revision) return "";
  const double ahead = grant.start_unix_s() - now_unix_s;
  if (ahead > limits.max_start_ahead_s) {
    return fmt::format("grants.max_start_ahead_s: starts {:.1f} s ahead, more than {:.1f} s", ahead,
                       limits.max_start_ahead_s);
  }
  if (pending >= limits.max_pending) {
    return fmt::format("grants.max_pending: {} grants already waiting", pending);
  }
  return "";
}

std::string NormaliseGuidPrefix(const std::string& prefix) {
  std::string out;
  out.reserve(24);
  for (char c : prefix) {
    if (c == '.') continue;
    out += static_cast<char>((c >= 'A' && c <= 'F') ? c - 'A' + 'a' : c);
  }
  return out;
}

namespace {
std::shared_ptr<spdlog::logger> PinLog() {
  static auto log = log::Get("grants");
  return log;
}
}  // namespace

GrantSourcePin::GrantSourcePin(std::string name) : name_(std::move(name)) {}

std::string GrantSourcePin::NameOfLocked(const std::string& prefix) const {
  const auto it = names_.find(prefix);
  return it == names_.end() ? std::string() : it->second;
}

// Pins `prefix` when nothing is pinned and it is named as configured; counts
// (and logs once) a claimant of the name while another is pinned.
void GrantSourcePin::TryPinLocked(const std::string& prefix) {
  if (NameOfLocked(prefix) != name_) return;
  if (!pinned_) {
    pinned_ = prefix;
    conflicting_.erase(prefix);
    PinLog()->info("grant source pinned participant={} guid={}", name_, prefix);
    return;
  }
  if (*pinned_ == prefix || !conflicting_.insert(prefix).second) return;
  ++conflicts_;
  PinLog()->warn("grant source conflict participant={} guid={} pinned={} note=\"a second participant named '{}' "
                 "offers grants; only the pinned one is served\"",
                 name_, prefix, *pinned_, name_);
}

void GrantSourcePin::OnPeer(const std::string& name, const std::string& prefix, bool alive) {
  const std::string p = NormaliseGuidPrefix(prefix);
  std::lock_guard lock(mutex_);
  if (alive) {
    names_[p] = name;
    if (writers_.count(p)) TryPinLocked(p);
    return;
  }
  names_.erase(p);
  writers_.erase(p);
  conflicting_.erase(p);
  if (pinned_ != p) return;
  PinLog()->warn("grant source left participant={} guid={}", name_, p);
  pinned_.reset();
  for (const auto& [other, writers] : writers_) {
    if (pinned_) break;
    TryPinLocked(other);
  }
}

void GrantSourcePin::OnWriter(const std::string& prefix, const std::string& writer_guid, bool matched) {
  std::lock_guard lock(mutex_);
  if (matched) {
    writers_[prefix].insert(writer_guid);
    TryPinLocked(prefix);
    return;
  }
  const auto it = writers_.find(prefix);
  if (it == writers_.end()) return;
  it->second.erase(writer_guid);
  if (it->second.empty()) writers_.erase(it);
}

std::string GrantSourcePin::Check(const std::string& prefix) {
  std::lock_guard lock(mutex_);
  if (!pinned_) TryPinLocked(prefix);  // a sample before its writer's match event
  if (pinned_ == prefix) return "";
  const std::string name = NameOfLocked(prefix);
  const std::string who = fmt::format("participant '{}' ({})", name.empty() ? "?" : name, prefix);
  if (!pinned_) return fmt::format("from {}: no participant named '{}' matched yet", who, name_);
  return fmt::format("from {}, not the scheduler participant '{}' ({})", who, name_, *pinned_);
}

std::optional<std::string> GrantSourcePin::pinned() const {
  std::lock_guard lock(mutex_);
  return pinned_;
}

uint64_t GrantSourcePin::conflicts() const {
  std::lock_guard lock(mutex_);
  return conflicts_;
}

}  // namespace verge::dds
