#include "scheduler/calibration.h"

#include <algorithm>
#include <cmath>

namespace verge::sched {

CalibrationTracker::CalibrationTracker(double margin, int64_t min_outcomes, double running_alpha)
    : margin_(margin), min_outcomes_(min_outcomes), alpha_(running_alpha) {}

bool CalibrationTracker::Off(const CalibrationEntry& e) const {
  // Off by more than the margin beyond sampling noise (1.96 standard errors
  // of the observed rate), so that a well-calibrated task is rarely flagged.
  if (e.outcomes < min_outcomes_) return false;
  const double p = std::clamp(e.predicted_rate(), 0.0, 1.0);
  const double noise = 1.96 * std::sqrt(p * (1 - p) / double(e.outcomes));
  return std::abs(e.error()) > margin_ + noise;
}

bool CalibrationTracker::Record(const std::string& task, int k, double predicted, bool success) {
  CalibrationEntry& e = entries_[{task, k}];
  e.task = task;
  e.k = k;
  const double obs = success ? 1.0 : 0.0;
  e.running_rate = e.outcomes == 0 ? obs : (1.0 - alpha_) * e.running_rate + alpha_ * obs;
  ++e.outcomes;
  if (success) ++e.successes;
  e.predicted_sum += predicted;
  bool off = false;
  for (auto it = entries_.lower_bound({task, -1}); it != entries_.end() && it->first.first == task; ++it)
    off = off || Off(it->second);
  const bool was = flagged_[task];
  flagged_[task] = off;
  return off && !was;
}

void CalibrationTracker::Forget(const std::string& task) {
  entries_.erase(entries_.lower_bound({task, -1}), entries_.lower_bound({task + '\0', -1}));
  flagged_.erase(task);
}

bool CalibrationTracker::flagged(const std::string& task) const {
  const auto it = flagged_.find(task);
  return it != flagged_.end() && it->second;
}

std::vector<std::string> CalibrationTracker::flagged_tasks() const {
  std::vector<std::string> out;
  for (const auto& [t, f] : flagged_)
    if (f) out.push_back(t);
  return out;
}

std::vector<CalibrationEntry> CalibrationTracker::entries(const std::string& task) const {
  std::vector<CalibrationEntry> out;
  for (const auto& [key, e] : entries_)
    if (task.empty() || key.first == task) out.push_back(e);
  return out;
}

double CalibrationTracker::worst_error(const std::string& task) const {
  double worst = 0;
  for (const auto& e : entries(task))
    if (e.outcomes >= min_outcomes_) worst = std::max(worst, std::abs(e.error()));
  return worst;
}

}  // namespace verge::sched
