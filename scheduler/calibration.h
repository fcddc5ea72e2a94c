// Calibration tracking: for each task and budget k, the success
// rate its profile predicted against the outcomes observed. A task is flagged
// when, for some k with at least `min_outcomes` outcomes, the observed rate
// differs from the mean predicted rate by more than `margin` plus 1.96
// standard errors of a rate (sampling noise at the predicted rate).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace verge::sched {

struct CalibrationEntry {
  std::string task;
  int k = 0;
  int64_t outcomes = 0;
  int64_t successes = 0;
  double predicted_sum = 0.0;  // sum of the predicted r of each outcome's grant
  double running_rate = 0.0;   // exponentially weighted observed success rate
  double observed_rate() const { return outcomes ? double(successes) / double(outcomes) : 0.0; }
  double predicted_rate() const { return outcomes ? predicted_sum / double(outcomes) : 0.0; }
  double error() const { return observed_rate() - predicted_rate(); }
};

class CalibrationTracker {
 public:
  // `running_alpha`: weight of the newest outcome in running_rate.
  CalibrationTracker(double margin = 0.1, int64_t min_outcomes = 30, double running_alpha = 0.05);

  // Records one outcome. Returns true when this outcome newly flags the task.
  bool Record(const std::string& task, int k, double predicted_success, bool success);
  void Forget(const std::string& task);

  bool flagged(const std::string& task) const;
  std::vector<std::string> flagged_tasks() const;
  // Entries of `task` (every task if empty), by task then k.
  std::vector<CalibrationEntry> entries(const std::string& task = "") const;
  // The worst |error| among the entries with enough outcomes; 0 if none.
  double worst_error(const std::string& task) const;
  double margin() const { return margin_; }

 private:
  bool Off(const CalibrationEntry& e) const;
  double margin_;
  int64_t min_outcomes_;
  double alpha_;
  std::map<std::pair<std::string, int>, CalibrationEntry> entries_;
  std::map<std::string, bool> flagged_;
};

}  // namespace verge::sched
