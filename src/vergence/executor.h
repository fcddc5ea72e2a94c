// The interruptible executor of a budget of perception-action cycles
// (paper section 3).
//
// Cycles are scheduled at regular ticks (default every 0.7 s) from the start
// time. A cycle: acquire a stereo pair exposed after the previous move
// finished, foveate and match, ask the policy for an adjustment, command the
// vergence axis (relative move), wait for target reached. A cycle whose
// predecessor's move has not finished by its tick is dropped, and the budget
// shrinks by one: s_r counts ticks left, so a dropped cycle uses one up. After
// the last tick one more stereo match gives the result (the reward).
//
// Faults: a fault the axis reports while its move is under way (EMCY, bus
// off, drive heartbeat lost) ends the budget at once; a refused set-point
// (other than a software limit) ends it too. BudgetOutcome::failure names the
// cause, and no motor command follows. Frame faults (timeout, black,
// saturated, blank) only invalidate their cycle: no command is issued from it.
//
// The budget can be shortened (or lengthened) while the executor runs with
// SetBudget(): the short-cut behaviour of section 5.2.
//
// Everything runs on the caller's EventLoop: on a virtual clock the
// executor, the camera model and the CAN drive emulators advance together.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/event_loop.h"
#include "head/head_axis.h"
#include "head/stereo_camera.h"
#include "vergence/policy.h"
#include "vision/stereo_match.h"

namespace verge {

using MatchFn = std::function<MatchResult(const cv::Mat& left, const cv::Mat& right)>;

struct ExecutorConfig {
  double tick_period_s = 0.7;       // paper: cycles scheduled every 0.7 s
  double host_compute_s = 0.030;    // modelled host time per cycle (virtual clock only; sim/camera_timing.h kHostComputeS)
  double frame_timeout_s = 0.3;     // no frame by then: the cycle is invalid
  double setpoint_timeout_s = 0.05; // set-point acknowledge timeout
  double move_timeout_s = 4.0;      // a move not reached by then is a fault
  bool simulate_drops = true;       // false: wait for every move (training option)
  // Frames whose mean grey level is outside [min, max] or whose standard
  // deviation is below min_stddev are black/saturated/blank: invalid.
  double frame_min_mean = 4.0, frame_max_mean = 251.0, frame_min_stddev = 0.5;
};

struct CycleRecord {
  int tick = 0;                 // tick index within the budget
  bool dropped = false;         // its predecessor's move was not finished at the tick
  bool valid = false;           // a usable frame and match were obtained
  std::string invalid_reason;   // why not (frame timeout, black frame, axis fault, ...)
  double tick_s = 0, frame_exposure_s = 0, frame_ready_s = 0, move_done_s = 0;
  uint64_t frame_sequence = 0;  // the camera's sequence number of the cycle's pair (0: none or unknown)
  // The cycle's duration as the paper measures it (Table 1, Figure 6): from
  // its pair at the host to the next pair exposed after the move completed
  // (cycles begin at frame times); move completion minus exposure when the
  // camera cannot tell its frame times.
  double duration_s = 0;
  Observation obs;
  double adjustment_deg = 0.0;  // commanded change of total vergence
  AxisResult axis = AxisResult::kOk;
};

struct BudgetOutcome {
  int budget_initial = 0, budget_final = 0;  // final != initial if shortened
  int executed = 0, dropped = 0, invalid = 0;
  std::vector<CycleRecord> cycles;
  bool final_valid = false;
  MatchResult final_match;
  Observation final_obs;
  double start_s = 0, end_s = 0;
  std::string failure;  // non-empty when a fault ended the budget early
};

// Called after every tick (executed, dropped or invalid), e.g. for telemetry.
using CycleObserver = std::function<void(const CycleRecord&)>;

class BudgetExecutor {
 public:
  BudgetExecutor(EventLoop& loop, StereoCamera& camera, HeadAxis& vergence_axis, MatchFn match,
                 ExecutorConfig config = {});

  // Runs `budget` cycles with `policy`, the first tick at `start_s` (now if in
  // the past). `head_still_since_s`: the head has not moved since then, so the
  // first cycle may use a frame exposed after it (the latest frame).
  BudgetOutcome Run(int budget, VergencePolicy& policy, double start_s, double head_still_since_s,
                    const CycleObserver& observer = nullptr);
  // Sets a new total of cycles for the budget being run (never below the
  // ticks already started). Call on the loop's thread (e.g. via Post()).
  void SetBudget(int new_total) { pending_budget_ = new_total; }

  const ExecutorConfig& config() const { return config_; }
  // Validates a frame (size, type, black/saturated); "" if usable.
  std::string CheckFrame(const StereoPair& pair) const;

 private:
  class BudgetRun;  // one budget being run (executor.cpp)
  // Acquires a pair exposed after `after_s` and matches it.
  bool Perceive(double after_s, double deadline_s, CycleRecord& rec, MatchResult& match);

  EventLoop& loop_;
  StereoCamera& camera_;
  HeadAxis& axis_;
  MatchFn match_;
  ExecutorConfig config_;
  std::optional<int> pending_budget_;
};

}  // namespace verge
