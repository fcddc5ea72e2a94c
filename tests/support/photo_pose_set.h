// A set of rendered stereo pairs for matcher measurements on photographs and
// natural textures: the eight photographs of
// deploy/scenarios/textured.yaml and eight natural 1/f targets, each pair
// with the target at a random distance (0.3..6 m), the gaze up to 6 deg off
// its centre in x and y and a chosen true per-image offset. Used by
// tests/sim/test_matcher_on_renders.cpp and tools/studies/reliability_study.cpp.
#pragma once

#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace verge {

class PhotoPoseSet {
 public:
  static const std::vector<std::string>& Photos() {
    static const std::vector<std::string> kPhotos = {"baboon.jpg", "fruits.jpg",       "building.jpg", "home.jpg",
                                                     "messi5.jpg", "starry_night.jpg", "board.jpg",    "pic1.png"};
    return kPhotos;
  }
  // The first photograph missing from `dir`, or "" when all are there.
  static std::string MissingPhoto(const std::string& dir) {
    for (const auto& p : Photos())
      if (!std::filesystem::exists(std::filesystem::path(dir) / p)) return p;
    return {};
  }

  PhotoPoseSet(const std::string& texture_dir, uint64_t seed, uint64_t render_seed) : rng_(seed) {
    for (const auto& p : Photos()) {
      SceneSpec s = DefaultSceneSpec(NoiseClass::kNatural);
      s.target.texture.kind = TextureSpec::Kind::kPhoto;
      s.target.texture.file = p;
      s.texture_dir = texture_dir;
      scenes_.push_back(Instantiate(s, rng_, 1.0));
    }
    for (int i = 0; i < 8; ++i) scenes_.push_back(Instantiate(DefaultSceneSpec(NoiseClass::kNatural), rng_, 1.0));
    head_.emplace(scenes_[0].head);
    renderer_.emplace(*head_, render_seed);
  }

  PhotoPoseSet(const PhotoPoseSet&) = delete;  // the renderer refers to head_
  PhotoPoseSet& operator=(const PhotoPoseSet&) = delete;

  static constexpr int kScenes = 16;  // 0..7 photographs, 8..15 natural textures
  static bool IsPhoto(int scene) { return scene < 8; }
  double Uniform() { return uni_(rng_); }

  // Renders scene `scene` (0..15) at a random distance and gaze point with a
  // true offset drawn uniformly in +-max_offset_px; the truth as rendered, or
  // nothing when that pose is outside the vergence range or the gaze misses
  // the target.
  std::optional<VergenceTruth> Render(int scene, double max_offset_px, cv::Mat* left, cv::Mat* right) {
    Scene s = scenes_[static_cast<size_t>(scene)];
    Plane& t = s.planes[static_cast<size_t>(s.target_index)];
    const double d = 0.3 + 5.7 * Uniform();
    const double ax = 12 * (Uniform() - 0.5), ay = 12 * (Uniform() - 0.5);
    t.centre_m *= d;
    t.width_m *= d;
    t.height_m *= d;
    t.centre_m -= t.rotation.col(0) * (d * std::tan(DegToRad(ax))) + t.rotation.col(1) * (d * std::tan(DegToRad(ay)));
    const double o = max_offset_px * (2 * Uniform() - 1);
    const HeadPose pose{0, 0, head_->VergenceForDistance(d) - head_->VergenceErrorForOffsetPx(o)};
    const auto& cfg = head_->config();
    if (pose.vergence_deg < cfg.vergence_min_deg || pose.vergence_deg > cfg.vergence_max_deg) return std::nullopt;
    renderer_->Render(s, pose, 0, left, right);
    return s.Truth(*head_, pose);
  }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uni_{0, 1};
  std::vector<Scene> scenes_;
  std::optional<StereoHead> head_;
  std::optional<StereoRenderer> renderer_;
};

}  // namespace verge
