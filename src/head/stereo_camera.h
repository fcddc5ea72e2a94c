// The hardware boundary for the stereo camera pair.
//
// sim_head's renderer (src/sim) and real cameras through cv::VideoCapture
// implement it. A frame carries its exposure time on the caller's clock so that
// the perception-action cycle can insist on a frame exposed after its last
// move finished (paper section 2: the next pair is acquired on completion).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <optional>

namespace verge {

struct StereoPair {
  cv::Mat left;   // CV_8UC1
  cv::Mat right;  // CV_8UC1, same size as left
  double exposure_s = 0.0;  // mid-exposure time on the loop's clock
  double ready_s = 0.0;     // when the pair became available (after pipeline latency)
  uint64_t sequence = 0;
};

class StereoCamera {
 public:
  virtual ~StereoCamera() = default;
  // The first pair exposed at or after `t_s`, waiting (driving the clock) at
  // most until `deadline_s`. nullopt: no such frame in time (a frame timeout).
  virtual std::optional<StereoPair> WaitForPairExposedAfter(double t_s, double deadline_s) = 0;
  // When the first pair exposed at or after `t_s` will be ready, if the camera
  // knows (a fixed frame clock); NaN otherwise. Used to measure cycle
  // durations the paper's way: from one pair at the host to the next one.
  virtual double FirstReadyAfter(double t_s) const { return std::numeric_limits<double>::quiet_NaN(); }
};

}  // namespace verge
