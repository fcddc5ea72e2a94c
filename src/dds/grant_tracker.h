// Idempotent delivery of CycleGrant revisions: a grant id is the
// scheduler epoch and a sequence number; each later revision of the same id
// sets a new total of cycles (a shortened grant) and 0 revokes it; a repeated
// or older revision is ignored. The task's reader feeds every validated grant
// to Accept() and acts only on kStart, kRevise and kRevoke.
//
// Defence in depth on an open DDS domain (no DDS Security), for a task
// process (docs/COMPONENTS.md, "Whose grants are served"):
//  - GrantTracker remembers the writer of the first revision it accepted of
//    each grant; a later revision from another writer is refused
//    (kRejectForeignWriter), so a copy of a real grant cannot revoke it;
//  - GrantSourcePin names the one DDS participant whose grants are served:
//    the first participant with the configured name (`scheduler`) whose
//    grant writer matched; another claimant is a conflict (logged, counted)
//    until the pinned one leaves;
//  - CheckGrantLimits() bounds what one grant may ask: its period, its
//    length in time, how far ahead it starts, how many wait.
#pragma once

#include <compare>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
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
    kRejectForeignWriter,  // a later revision from another writer than the grant's first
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

  // Thread-safe. `grant` must have passed Validate(). `writer`: the GUID of
  // the DDS writer it came from (SampleMeta::writer); "" skips the writer check.
  Result Accept(const msg::CycleGrant& grant, double now_unix_s, const std::string& writer = "");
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
    std::string writer;  // of the first accepted revision ("" unknown)
  };
  void Remember(const GrantKey& key, const Entry& entry);

  std::string task_;
  size_t capacity_;
  mutable std::mutex mutex_;
  std::map<GrantKey, Entry> entries_;
  std::deque<GrantKey> order_;  // insertion order, for eviction
};

const char* ToString(GrantTracker::Decision decision);

// Bounds on one grant a task accepts (the vergence component's `grants:`
// keys). Times are wall seconds, as in the grant.
struct GrantLimits {
  double period_s = 0.7;           // the period a grant must have (executor.tick_period_s / time_scale)
  double period_tolerance = 0.05;  // relative: |period_s - expected| <= tolerance * expected
  double max_duration_s = 120.0;   // cycles * period_s at most
  double max_start_ahead_s = 60.0; // start_unix_s at most this far after receipt
  size_t max_pending = 16;         // grants waiting (not under way) at most
};
// "" when `grant` (a new one, or a revision with its new total) keeps within
// `limits`, else the reason naming the key, e.g.
//   "grants.period_tolerance: period_s 30.000 s is not 0.700 s +- 5%".
// `pending`: grants waiting now; a revision (`is_revision`) adds none.
std::string CheckGrantLimits(const msg::CycleGrant& grant, const GrantLimits& limits, double now_unix_s,
                             size_t pending, bool is_revision);

// A GUID prefix as 24 lower-case hex digits, the form of
// SampleMeta::participant, MatchEvent::participant and PeerEvent::guid_prefix;
// also accepts Fast DDS's dotted print ("01.0f.a2...."), dropping the dots.
std::string NormaliseGuidPrefix(const std::string& prefix);

// The DDS participant whose grants a task serves. Thread-safe; times none.
//   pin.OnPeer(name, prefix, alive)        every PeerEvent
//   pin.OnWriter(prefix, writer, matched)  every grant writer (un)matched
//   pin.Check(meta.participant)            "" to accept a grant, else why not
class GrantSourcePin {
 public:
  // `name`: the participant name of the scheduler (ParticipantOptions::name).
  explicit GrantSourcePin(std::string name);

  void OnPeer(const std::string& name, const std::string& prefix, bool alive);
  void OnWriter(const std::string& prefix, const std::string& writer_guid, bool matched);
  std::string Check(const std::string& prefix);

  std::optional<std::string> pinned() const;  // its GUID prefix
  uint64_t conflicts() const;                 // claimants seen while another was pinned
  const std::string& name() const { return name_; }

 private:
  void TryPinLocked(const std::string& prefix);
  std::string NameOfLocked(const std::string& prefix) const;

  std::string name_;
  mutable std::mutex mutex_;
  std::map<std::string, std::string> names_;                 // prefix -> participant name (alive peers)
  std::map<std::string, std::set<std::string>> writers_;     // prefix -> its matched grant writers
  std::optional<std::string> pinned_;
  std::set<std::string> conflicting_;  // claimants already logged
  uint64_t conflicts_ = 0;
};

}  // namespace verge::dds
