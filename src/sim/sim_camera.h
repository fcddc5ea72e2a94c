// The simulated StereoCamera: renders the scene for the head pose at each
// frame's exposure time, on the frame times and latencies of a CameraTiming,
// driving an EventLoop (virtual clock for training, real time for sim_head).
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "common/event_loop.h"
#include "head/stereo_camera.h"
#include "head/stereo_geometry.h"
#include "sim/camera_timing.h"
#include "sim/renderer.h"
#include "sim/scene.h"

namespace verge {

class SimStereoCamera final : public StereoCamera {
 public:
  // The head's pose at clock time t_s (e.g. from the drives' positions).
  using PoseAt = std::function<HeadPose(double t_s)>;

  // `scene` must outlive the camera (or be replaced by SetScene()).
  SimStereoCamera(EventLoop& loop, const Scene& scene, CameraTiming timing, PoseAt pose_at, uint64_t seed);

  // The first frame whose exposure starts at or after t_s: runs the loop to
  // its mid-exposure time (samples the pose there), then to its ready time,
  // and renders it. nullopt, with the clock at deadline_s, if it would be
  // ready after deadline_s.
  std::optional<StereoPair> WaitForPairExposedAfter(double t_s, double deadline_s) override;

  double FirstReadyAfter(double t_s) const override {
    return timing_.ReadyS(timing_.FirstFrameStartingAtOrAfter(t_s));
  }

  void SetScene(const Scene& scene) { scene_ = &scene; }
  const Scene& scene() const { return *scene_; }
  const CameraTiming& timing() const { return timing_; }
  const StereoHead& head() const { return head_; }
  // Ground truth for the last delivered pair (evaluation only; nullopt when the
  // gaze hit no plane). The learner must never read it.
  const std::optional<VergenceTruth>& last_truth() const { return last_truth_; }
  const HeadPose& last_pose() const { return last_pose_; }
  RenderOptions& render_options() { return options_; }

 private:
  EventLoop& loop_;
  const Scene* scene_;
  CameraTiming timing_;
  PoseAt pose_at_;
  StereoHead head_;
  StereoRenderer renderer_;
  RenderOptions options_;
  std::optional<VergenceTruth> last_truth_;
  HeadPose last_pose_;
};

}  // namespace verge
