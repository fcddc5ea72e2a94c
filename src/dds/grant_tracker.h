// Idempotent delivery of CycleGrant revisions (issue 6): a grant id is the
// scheduler epoch and a sequence number; each later revision of the same id
// sets a new total of cycles (a shortened grant) and 0 revokes it; a repeated
// or older revision is ignored. The task's reader feeds every validated grant
// to Accept() and acts only on kStart, kRevise and kRevoke.
#pragma once

#include <compare>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "dds/topics.h"

namespace verge::dds {

struct GrantKey {
  uint64_t epoch = 0;
  uint64_t seq = 0;
  auto operator<=>(const GrantKey&) const = default;
};
GrantKey KeyOf(const msg::GrantId& id);
msg::GrantId MakeGrantId(uint64_t epoch, uint64_t seq);
std::string ToString(const msg::GrantId& id);  // "epoch:seq"

class GrantTracker {
 public:
  enum class Decision {
    kStart,           // a new grant: execute `cycles`
    kRevise,          // a later revision: the new total is `cycles` (> 0)
    kRevoke,          // a later revision with 0 cycles: stop
    kIgnoreRepeated,  // the same revision again
    kIgnoreOlder,     // an older revision than one already applied
    kIgnoreFinished,  // the grant was finished or revoked
    kIgnoreOtherTask, // addressed to another task
    kIgnoreUnknown,   // a revocation of a grant never started
    kRejectStale,     // a first-seen revision of a grant under way for more than a period
  };
  struct Result {
    Decision decision;
    int cycles = 0;      // the total to execute for kStart/kRevise
    std::string reason;  // why it was ignored or rejected
    bool acts() const {
      return decision == Decision::kStart || decision == Decision::kRevise || decision == Decision::kRevoke;
    }
  };

  // `task`: the task this tracker serves ("" = every task, e.g. the
  // scheduler's own bookkeeping). Remembers the last `capacity` grants.
  explicit GrantTracker(std::string task, size_t capacity = 4096);

  // Thread-safe. `grant` must have passed Validate().
  Result Accept(const msg::CycleGrant& grant, double now_unix_s);
  // The executor finished the grant: any later revision is ignored.
  void Finish(const msg::GrantId& id);
  // The latest accepted revision of `id`, if remembered.
  std::optional<uint32_t> revision(const msg::GrantId& id) const;
  size_t tracked() const;

 private:
  struct Entry {
    uint32_t revision = 0;
    int cycles = 0;
    bool finished = false;
  };
  void Remember(const GrantKey& key, const Entry& entry);

  std::string task_;
  size_t capacity_;
  mutable std::mutex mutex_;
  std::map<GrantKey, Entry> entries_;
  std::deque<GrantKey> order_;  // insertion order, for eviction
};

const char* ToString(GrantTracker::Decision decision);

}  // namespace verge::dds
