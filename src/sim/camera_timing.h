// Cycle timing, split the way the paper's hardware splits it (section 3,
// Figure 3). A perception-action cycle, measured from one pair's arrival at
// the host to the next one's:
//
//   host compute (kHostComputeS)             -- the host (the executor models it)
//   + motion + settling of the vergence axis -- the drive side (sim/drive_model.h)
//   + wait for the first frame whose exposure starts after the move finished
//   + pipeline latency (+ delivery jitter)   -- the camera side (CameraTiming)
//
// Frames start exposing at phase_s + k * frame_period_s (30 Hz, paper section
// 2), so cycles begin at discrete frame times: Figure 6's concentration at
// multiples of 33 ms. The camera side is deterministic but for the host's
// delivery jitter (interrupt and transfer latency of a non-real-time host),
// which makes measured durations spread around those multiples: Table 1's
// minima (0.614 .. 0.631 s) lie 2..19 ms below 19 frames (0.633 s).
//
// Every model models only its own part; SimulateCycles() composes them as the
// executor does on the event loop, for `verge sim timing` and tests.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/drive_model.h"

namespace verge {

struct CameraTimingConfig {
  double frame_period_s = 1.0 / 30.0;
  double phase_s = 0.0;               // exposure start of frame 0
  double exposure_s = 0.010;          // shutter time; exposure_s of a pair = start + exposure / 2
  double pipeline_latency_s = 2.0 / 30.0;  // exposure start -> pair preprocessed (read-out frame + video processor)
  double delivery_jitter_s = 0.020;   // + U(0, jitter) until the host has it (non-real-time host)
  uint64_t seed = 1;                  // the per-frame jitter is a fixed function of (seed, frame)
};

// The camera side. Frame k: exposure starts at ExposureStartS(k), the pair is
// at the host at ReadyS(k). Pure functions of k (no state), so that any number
// of readers agree on a frame's times.
class CameraTiming {
 public:
  explicit CameraTiming(CameraTimingConfig config = {});
  const CameraTimingConfig& config() const { return config_; }

  // The first frame whose exposure starts at or after t_s.
  int64_t FirstFrameStartingAtOrAfter(double t_s) const;
  double ExposureStartS(int64_t frame) const { return config_.phase_s + frame * config_.frame_period_s; }
  double MidExposureS(int64_t frame) const { return ExposureStartS(frame) + 0.5 * config_.exposure_s; }
  double ReadyS(int64_t frame) const;

 private:
  CameraTimingConfig config_;
};

// Host compute per cycle: the foveal stereo match and the choice of the action
// (paper section 3: deterministic on a real-time host). A documented constant
// of the timing model; the executor may measure its own instead.
inline constexpr double kHostComputeS = 0.030;

// The paper's Table 1 (seconds), by adjustment size.
struct Table1Row {
  double adjustment_deg, min_s, max_s;
};
inline constexpr Table1Row kPaperTable1[] = {
    {0.1, 0.614, 1.635}, {0.2, 0.614, 1.740}, {0.5, 0.631, 1.233},
    {1.0, 0.628, 1.230}, {2.0, 0.618, 0.899}, {5.0, 0.631, 1.234},
};
// The paper's action set (section 4.1), degrees of total vergence.
inline constexpr double kVergenceActionsDeg[] = {0.1, 0.2, 0.5, 1.0, 2.0, 5.0};

struct CycleSample {
  double adjustment_deg = 0;  // signed
  double duration_s = 0;      // ready -> next ready
  double motion_s = 0, settle_s = 0;  // the drive side of it
  bool slow_move = false;
  int64_t frame = 0;          // the frame that started the cycle
};

struct CycleStats {
  double adjustment_deg = 0;
  int count = 0;
  double min_s = 0, max_s = 0, mean_s = 0;
  double frac_over_schedule = 0;  // fraction longer than the schedule interval
};

// Simulates `n` consecutive cycles: each picks an adjustment uniformly from
// kVergenceActionsDeg with a random sign (kept inside the vergence range
// [vergence_min_deg, vergence_max_deg]), computes for host_compute_s, moves
// the drive, and waits for the first frame exposed after the move finished.
std::vector<CycleSample> SimulateCycles(int n, const CameraTiming& camera, DriveModel& vergence_drive,
                                        double host_compute_s, uint64_t seed, double vergence_min_deg = 0.0,
                                        double vergence_max_deg = 30.0);

// Per adjustment size (|adjustment_deg| of kVergenceActionsDeg, in order).
std::vector<CycleStats> SummariseCycles(const std::vector<CycleSample>& samples, double schedule_s = 0.7);

}  // namespace verge
