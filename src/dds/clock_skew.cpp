#include "dds/clock_skew.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/clock.h"
#include "common/error.h"
#include "common/log.h"

namespace verge::dds {

ClockSkewMonitor::ClockSkewMonitor(ClockSkewOptions options) : options_(options) {}

bool ClockSkewMonitor::ObserveNow(const ClockSkewStream& stream, double stamp_unix_s) {
  return Observe(stream, stamp_unix_s, UnixTimeNow());
}

bool ClockSkewMonitor::Observe(const ClockSkewStream& stream, double stamp_unix_s, double receive_unix_s) {
  if (options_.tolerance_s <= 0 || !std::isfinite(stamp_unix_s) || !std::isfinite(receive_unix_s)) return false;
  WarningHandler handler;
  ClockSkewEstimate report;
  bool warn = false, recovered = false;
  ClockSkewStream named;
  {
    std::lock_guard lock(mutex_);
    ++samples_;
    auto [it, fresh] = streams_.try_emplace(Key{stream.peer, stream.topic, stream.field});
    State& s = it->second;
    if (fresh) s.stream = stream;
    s.stream.max_delay_s = stream.max_delay_s;
    auto& w = s.window;
    w.emplace_back(receive_unix_s, receive_unix_s - stamp_unix_s);
    while (w.size() > 1 && (w.front().first < receive_unix_s - options_.window_s || w.size() > options_.max_window_samples))
      w.pop_front();
    double offset = w.front().second;
    for (const auto& [t, d] : w) offset = std::min(offset, d);
    ClockSkewEstimate& e = s.estimate;
    ++e.samples;
    e.offset_s = offset;
    e.window_samples = w.size();
    const double tol = options_.tolerance_s;
    e.skew_s = 0;
    if (offset < 0) {
      e.skew_s = offset;  // the peer's stamps lie in our future
    } else if (offset > s.stream.max_delay_s) {
      e.skew_s = offset - s.stream.max_delay_s;
    }
    const bool ahead = e.skew_s < -tol;
    const bool behind = e.skew_s > tol && w.size() >= static_cast<size_t>(std::max(1, options_.min_samples));
    const bool was_within = e.within;
    if (ahead || behind) {
      e.within = false;
      ++e.beyond;
      if (receive_unix_s - s.last_warning_receive >= options_.warn_interval_s) {
        s.last_warning_receive = receive_unix_s;
        ++e.warnings;
        ++warnings_;
        warn = true;
      }
    } else if (std::abs(e.skew_s) <= tol) {
      e.within = true;
      recovered = !was_within;
    }
    report = e;
    named = s.stream;
    handler = on_warning_;
  }
  if (warn) {
    if (handler) {
      handler(named, report, options_.tolerance_s);
    } else {
      log::Get("clock")->warn(
          "peer clock offset beyond tolerance peer={} topic={} field={} offset_ms={:.3f} skew_ms={:.3f} "
          "tolerance_ms={:.3f} direction={} window_samples={} samples={} beyond={} warnings={}",
          named.peer, named.topic, named.field, report.offset_s * 1e3, report.skew_s * 1e3, options_.tolerance_s * 1e3,
          report.skew_s < 0 ? "ahead" : "behind", report.window_samples, report.samples, report.beyond,
          report.warnings);
    }
  } else if (recovered && !handler) {
    log::Get("clock")->info("peer clock offset back within tolerance peer={} topic={} field={} offset_ms={:.3f} "
                            "tolerance_ms={:.3f}",
                            named.peer, named.topic, named.field, report.offset_s * 1e3, options_.tolerance_s * 1e3);
  }
  return warn;
}

std::optional<ClockSkewEstimate> ClockSkewMonitor::Estimate(const std::string& peer, const std::string& topic,
                                                            const std::string& field) const {
  std::lock_guard lock(mutex_);
  auto it = streams_.find(Key{peer, topic, field});
  if (it == streams_.end()) return std::nullopt;
  return it->second.estimate;
}

uint64_t ClockSkewMonitor::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

uint64_t ClockSkewMonitor::samples() const {
  std::lock_guard lock(mutex_);
  return samples_;
}

std::vector<std::string> ClockSkewMonitor::Summary() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [key, s] : streams_) {
    out.push_back(fmt::format("stream={}:{}.{} offset_ms={:.3f} samples={} beyond={} warnings={}", s.stream.peer,
                              s.stream.topic, s.stream.field, s.estimate.offset_s * 1e3, s.estimate.samples,
                              s.estimate.beyond, s.estimate.warnings));
  }
  return out;
}

void ClockSkewMonitor::OnWarning(WarningHandler handler) {
  std::lock_guard lock(mutex_);
  on_warning_ = std::move(handler);
}

double CheckClockSkewTolerance(double tolerance_s, const std::string& where) {
  if (!std::isfinite(tolerance_s) || (tolerance_s != 0 && (tolerance_s < 1e-4 || tolerance_s > 60))) {
    throw InputError(where, fmt::format("{} is not 0 (off) or a tolerance in [0.0001, 60] seconds", tolerance_s));
  }
  return tolerance_s;
}

}  // namespace verge::dds
