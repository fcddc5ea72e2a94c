#include "sim/sim_camera.h"

namespace verge {

SimStereoCamera::SimStereoCamera(EventLoop& loop, const Scene& scene, CameraTiming timing, PoseAt pose_at,
                                 uint64_t seed)
    : loop_(loop),
      scene_(&scene),
      timing_(timing),
      pose_at_(std::move(pose_at)),
      head_(scene.head),
      renderer_(head_, seed) {}

std::optional<StereoPair> SimStereoCamera::WaitForPairExposedAfter(double t_s, double deadline_s) {
  const int64_t frame = timing_.FirstFrameStartingAtOrAfter(t_s);
  const double mid_s = timing_.MidExposureS(frame);
  const double ready_s = timing_.ReadyS(frame);
  if (ready_s > deadline_s) {
    loop_.RunUntil([] { return false; }, deadline_s);
    return std::nullopt;
  }
  // The pose and the world are sampled at mid-exposure (the loop runs the
  // drives' events up to then); the pair becomes available at ready_s.
  if (mid_s > loop_.Now()) loop_.RunUntil([&] { return loop_.Now() >= mid_s; }, mid_s);
  const HeadPose pose = pose_at_(mid_s);
  if (ready_s > loop_.Now()) loop_.RunUntil([&] { return loop_.Now() >= ready_s; }, ready_s);
  StereoPair pair;
  renderer_.Render(*scene_, pose, mid_s, &pair.left, &pair.right, options_);
  pair.exposure_s = mid_s;
  pair.ready_s = ready_s;
  pair.sequence = static_cast<uint64_t>(frame);
  last_pose_ = pose;
  last_truth_ = scene_->Truth(head_, pose, mid_s);
  return pair;
}

}  // namespace verge
