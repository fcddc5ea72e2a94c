// The StereoCamera of the vergence component over the StereoFrame topic
// (sim_head, or any camera process that publishes pairs). Each validated
// sample is copied out of the reader's loan into a pair whose exposure time
// is mapped from Unix time to the loop clock; the two exposures must agree
// within `sync_tolerance_s` (else the pair is rejected and counted). With a
// ClockSkewMonitor, every frame's exposure time is checked against its
// arrival (peer "camera"; up to 0.5 s of camera pipeline is normal).
#pragma once

#include <atomic>
#include <memory>

#include "dds/clock_skew.h"
#include "dds/endpoint.h"
#include "cameras/video_camera.h"
#include "common/clock_map.h"
#include "common/signals.h"

namespace verge::component {

class DdsStereoCamera final : public PushedStereoCamera {
 public:
  DdsStereoCamera(EventLoop& loop, const ClockMap& clock, dds::Participant& participant,
                  double sync_tolerance_s = 0.005, dds::ClockSkewMonitor* skew = nullptr);
  ~DdsStereoCamera() override;
  uint64_t rejected_unsynchronised() const { return unsynchronised_.load(); }
  // Unix time when the newest sample arrived (benchmarks), 0 before.
  double last_arrival_unix_s() const { return last_arrival_unix_s_.load(); }

 private:
  void OnFrame(const dds::msg::StereoFrame& frame);

  const ClockMap& clock_;
  double sync_tolerance_s_;
  dds::ClockSkewMonitor* skew_;
  std::atomic<uint64_t> unsynchronised_{0};
  std::atomic<double> last_arrival_unix_s_{0.0};
  std::unique_ptr<dds::Reader<dds::msg::StereoFrame>> reader_;
};

}  // namespace verge::component
