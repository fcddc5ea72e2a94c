#include "vergence_component/dds_camera.h"

#include <cmath>
#include <cstring>

#include "common/log.h"

namespace verge::component {

DdsStereoCamera::DdsStereoCamera(EventLoop& loop, const ClockMap& clock, dds::Participant& participant,
                                 double sync_tolerance_s, dds::ClockSkewMonitor* skew)
    : PushedStereoCamera(loop), clock_(clock), sync_tolerance_s_(sync_tolerance_s), skew_(skew) {
  reader_ = std::make_unique<dds::Reader<dds::msg::StereoFrame>>(
      participant, dds::Reader<dds::msg::StereoFrame>::Options{
                       .on_sample = [this](const dds::msg::StereoFrame& f, const dds::SampleMeta&) { OnFrame(f); }});
}

DdsStereoCamera::~DdsStereoCamera() { reader_.reset(); }

void DdsStereoCamera::OnFrame(const dds::msg::StereoFrame& f) {
  const double arrival = UnixTimeNow();
  if (skew_) {
    skew_->Observe({"camera", "verge/stereo_frame", "exposure_unix_s", 0.5},
                   0.5 * (f.left_exposure_unix_s() + f.right_exposure_unix_s()), arrival);
  }
  const double skew = std::abs(f.left_exposure_unix_s() - f.right_exposure_unix_s());
  if (skew > sync_tolerance_s_) {
    const uint64_t n = ++unsynchronised_;
    if (n <= 10 || n % 1000 == 0) {
      log::Get("camera")->warn("unsynchronised pair rejected seq={} skew_s={:.4f} tolerance_s={} rejected={}",
                               f.sequence_number(), skew, sync_tolerance_s_, n);
    }
    return;
  }
  const int w = static_cast<int>(dds::msg::kFrameWidth), h = static_cast<int>(dds::msg::kFrameHeight);
  StereoPair pair;
  pair.left.create(h, w, CV_8UC1);
  pair.right.create(h, w, CV_8UC1);
  std::memcpy(pair.left.data, f.left().data(), f.left().size());
  std::memcpy(pair.right.data, f.right().data(), f.right().size());
  pair.exposure_s = clock_.ToLoop(0.5 * (f.left_exposure_unix_s() + f.right_exposure_unix_s()));
  const double now = UnixTimeNow();
  pair.ready_s = clock_.ToLoop(now);
  pair.sequence = f.sequence_number();
  last_arrival_unix_s_ = now;
  Push(std::move(pair));
}

}  // namespace verge::component
