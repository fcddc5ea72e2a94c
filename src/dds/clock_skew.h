// Run-time check of the peers' clocks from the timestamps their samples carry
// (time synchronisation). Every sample type names a time on its
// writer's clock: a grant when it was issued, a profile when it was computed,
// an outcome when its grant finished, a request when it was sent, a frame its
// exposure. For each stream (peer, topic, field) the monitor keeps
//
//   offset = min over the window of (local receive time - sample stamp)
//
// One-way delivery takes >= 0 s, so with synchronised clocks the minimum is a
// little above 0 (shared memory: tens of microseconds; plus a camera's
// pipeline latency for frames). A minimum below -tolerance means the peer's
// clock is ahead of ours by at least that much (a stamp from the future
// cannot be explained by delay: one sample suffices); a minimum above
// max_delay_s + tolerance over at least min_samples samples means the peer's
// clock is behind (or every delivery was that slow, which matters as much).
// The minimum over a window, not the mean, keeps a loaded host's sporadic
// scheduling delays out of the estimate.
//
// Beyond the tolerance the monitor logs a warning naming the stream, the
// offset and the tolerance, at most once per warn_interval_s per stream (the
// rest are counted), and an info line when the stream is back within. It
// decides nothing: the validators' max_clock_skew_s (validate.h) still
// rejects samples stamped implausibly far in the future.
//
// Thread-safe: Observe() may be called from every DDS listener thread. All
// times are the caller's (receive times included), so tests feed synthetic
// ones.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace verge::dds {

inline constexpr double kDefaultClockSkewToleranceS = 0.020;

struct ClockSkewOptions {
  double tolerance_s = kDefaultClockSkewToleranceS;  // 0: the monitor is off
  double window_s = 30.0;         // local seconds of samples the minimum is taken over
  int min_samples = 3;            // samples in the window before a "behind" verdict
  double warn_interval_s = 10.0;  // at most one warning per stream per interval
  size_t max_window_samples = 512;
};

// One stream of timestamps and what is normal for it.
struct ClockSkewStream {
  std::string peer;   // who stamped it: "scheduler", a task name, "camera"
  std::string topic;  // "verge/cycle_grant"
  std::string field;  // "issued_at_unix_s"
  // The stamp may normally precede the sample's receipt by up to this much
  // besides delivery (a camera pipeline's latency). Infinity: only stamps
  // from the future are checked (e.g. profiles: transient-local samples
  // reach a late-joining reader with their original, old stamp).
  double max_delay_s = 0.0;
};

inline constexpr double kOnlyFutureStamps = std::numeric_limits<double>::infinity();

struct ClockSkewEstimate {
  double offset_s = 0;    // min(receive - stamp) over the window
  double skew_s = 0;      // beyond the plausible range [0, max_delay_s]: < 0 peer ahead, > 0 behind, 0 within
  size_t window_samples = 0;
  uint64_t samples = 0;   // every sample observed on the stream
  uint64_t beyond = 0;    // observations that found the offset beyond the tolerance
  uint64_t warnings = 0;  // warnings issued (the rest of `beyond` was rate-limited)
  bool within = true;     // the latest verdict
};

class ClockSkewMonitor {
 public:
  using WarningHandler = std::function<void(const ClockSkewStream&, const ClockSkewEstimate&, double tolerance_s)>;

  explicit ClockSkewMonitor(ClockSkewOptions options = {});

  // Records one sample: its stamp on the peer's clock and when it arrived on
  // ours (Unix seconds both). Returns true when this call issued a warning.
  bool Observe(const ClockSkewStream& stream, double stamp_unix_s, double receive_unix_s);
  // Observes with the receive time UnixTimeNow().
  bool ObserveNow(const ClockSkewStream& stream, double stamp_unix_s);

  std::optional<ClockSkewEstimate> Estimate(const std::string& peer, const std::string& topic,
                                            const std::string& field) const;
  uint64_t warnings() const;
  uint64_t samples() const;
  // One line per stream, for a component's stop log:
  // "scheduler:verge/cycle_grant.issued_at_unix_s offset_ms=0.081 samples=40 warnings=0"
  std::vector<std::string> Summary() const;
  // Replaces the log output (tests); the counters are kept either way.
  void OnWarning(WarningHandler handler);
  const ClockSkewOptions& options() const { return options_; }

 private:
  struct State {
    ClockSkewStream stream;
    std::deque<std::pair<double, double>> window;  // (receive, receive - stamp)
    ClockSkewEstimate estimate;
    double last_warning_receive = -std::numeric_limits<double>::infinity();
  };
  using Key = std::tuple<std::string, std::string, std::string>;

  ClockSkewOptions options_;
  mutable std::mutex mutex_;
  std::map<Key, State> streams_;
  WarningHandler on_warning_;
  uint64_t warnings_ = 0, samples_ = 0;
};

// Checks a tolerance given in a configuration file or flag ("where" names it):
// 0 (off) or in [1e-4, 60] seconds. Throws InputError.
double CheckClockSkewTolerance(double tolerance_s, const std::string& where);

}  // namespace verge::dds
