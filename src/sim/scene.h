// The simulated world: textured rectangular planes (a target in front of a
// background, optional occluders), camera sensor properties, and the paper's
// noise classes as scene options (section 4: "self-similar scenes", "poorly
// structured scenes", "highly non-stationary scenes"). See docs/SIMULATOR.md.
//
// A SceneSpec is what a scene file (deploy/scenes/*.yaml) says, with ranges
// for the random parts; Instantiate() draws one concrete Scene from it.
#pragma once

#include <opencv2/core.hpp>
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "head/stereo_geometry.h"

namespace YAML {
class Node;
}

namespace verge {

// How a plane's texture is made.
struct TextureSpec {
  enum class Kind { kNatural, kPeriodic, kPhoto, kFlat };
  Kind kind = Kind::kNatural;
  int size_px = 1024;        // side of the square procedural texture
  uint64_t seed = 1;         // 0: drawn per instance
  double beta = 2.0;         // natural: power spectrum ~ 1/f^beta
  double sd_grey = 45.0;     // natural: contrast (grey-level standard deviation)
  double period_px = 24.0;   // periodic: stripe period in texture pixels
  std::string file;          // photo: file name (absolute, or in the texture folder)
  double contrast = 1.0;     // scales contrast about the mean (low-contrast class: ~0.1)
  double grey = 128.0;       // flat: the constant grey level
};

// A closed interval to draw from; lo == hi is a fixed value.
struct Range {
  double lo = 0.0, hi = 0.0;
  double Draw(std::mt19937_64& rng) const {
    return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(rng);
  }
};

// Reads node[key] as a number (lo == hi) or a [min, max] pair; `fallback` when
// absent. InputError naming `where` and the key otherwise.
Range GetRange(const YAML::Node& node, const std::string& key, const std::string& where, Range fallback);

// Non-stationary scenes: the target moves between cycles (paper section 4).
struct MotionSpec {
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // constant drift
  double depth_sway_m = 0.0;     // + amplitude of a sinusoidal motion in depth
  double depth_sway_rel = 0.0;   // + amplitude as a fraction of the plane's distance (z of its centre)
  double sway_period_s = 2.0;
  bool moving() const { return velocity_m_s.squaredNorm() > 0 || depth_sway_m > 0 || depth_sway_rel > 0; }
};

struct PlaneSpec {
  std::string name;
  Eigen::Vector3d centre_m = Eigen::Vector3d(0, 0, 8);
  double width_m = 20.0, height_m = 16.0;
  double yaw_deg = 0.0;    // rotation about the vertical axis (a plane slanted in depth)
  double pitch_deg = 0.0;  // rotation about the horizontal axis
  TextureSpec texture;
  MotionSpec motion;
};

// The target plane: placed on the initial gaze axis (pan = tilt = 0) at a
// random distance, facing the head, optionally slanted.
struct TargetSpec {
  Range distance_m{0.3, 6.0};
  // Size: either an angular size (the plane grows with distance so that it
  // always covers the same part of the view) or metres.
  double size_deg = 0.0;            // > 0: width = height = 2 d tan(size/2)
  double width_m = 1.0, height_m = 1.0;
  Range yaw_deg{0, 0};              // slant about the vertical axis
  Range pitch_deg{0, 0};
  Range lateral_m{0, 0};            // offset of the centre from the gaze axis (x)
  TextureSpec texture;
  MotionSpec motion;
};

// Sensor model of the two cameras (gain/offset differences, noise).
struct SensorSpec {
  double noise_sd_grey = 2.0;   // additive Gaussian sensor noise
  double gain_left = 1.0, gain_right = 1.0;
  double offset_left_grey = 0.0, offset_right_grey = 0.0;
};

enum class NoiseClass { kNatural, kLowContrast, kPeriodic, kMoving };
const char* ToString(NoiseClass c);

struct SceneSpec {
  std::string name = "default";
  NoiseClass noise_class = NoiseClass::kNatural;  // informational label (the specs below realise it)
  StereoHeadConfig head;
  double background_grey = 110.0;   // where no plane is seen
  SensorSpec sensor;
  TargetSpec target;
  std::vector<PlaneSpec> planes;    // background and other planes
  std::string texture_dir;          // where photo textures are looked up
};

// One concrete plane of a scene, with its texture as a mip pyramid (level 0 =
// full size, each level padded by one replicated row and column for bilinear
// sampling).
struct Plane {
  std::string name;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: texture x, texture y, normal away from head
  double width_m = 1.0, height_m = 1.0;
  std::vector<cv::Mat> mips;  // CV_8UC1, padded
  MotionSpec motion;

  // The centre at clock time t_s (moving targets).
  Eigen::Vector3d CentreAt(double t_s) const;
  // Ray (origin o, direction r) hits the plane rectangle at o + lambda r with
  // lambda > 0? Returns lambda.
  std::optional<double> Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& r, double t_s) const;
};

// A rectified photograph pair with ground-truth disparity (the real_depth
// class, sim/depth_scene.h). The virtual head's cameras sit where the photos
// were taken: the left at (-b/2, 0, 0), the right at (+b/2, 0, 0) of the head
// frame, axes parallel at vergence 0, both with focal length focal_px and the
// same principal point; a left-photo pixel with disparity d (px) then shows a
// point at depth z = focal_px * baseline_m / d.
struct DepthPhoto {
  std::string name;                  // the left photo's file name
  std::vector<cv::Mat> left_mips;    // CV_8UC1, level 0 = the photo, then cv::pyrDown levels (unpadded)
  std::vector<cv::Mat> right_mips;
  cv::Mat disparity;                 // CV_32FC1, left view, photo pixels; 0 = unknown
  double max_disparity_px = 0.0;
  double focal_px = 1240.0;          // of the photos (a choice, docs/SIMULATOR.md)
  double baseline_m = 0.15;          // the head's baseline
};

// One trial's view of a DepthPhoto: where the photos' principal point lies
// (drawn per trial; the gaze axis projects there at vergence 0).
struct DepthPhotoView {
  std::shared_ptr<const DepthPhoto> photo;
  double cx_px = 0.0, cy_px = 0.0;  // principal point in level-0 photo pixels
};

struct Scene {
  std::string name;
  NoiseClass noise_class = NoiseClass::kNatural;
  StereoHeadConfig head;
  double background_grey = 110.0;
  SensorSpec sensor;
  std::vector<Plane> planes;  // planes[target_index] is the target
  int target_index = 0;
  double target_distance_m = 0.0;  // as drawn
  // Set for a real_depth scene: the renderer warps the photographs instead of
  // drawing planes (which are then ignored), and the gaze point comes from
  // the ground-truth disparity (DepthPhotoGazePoint, sim/depth_scene.h).
  std::optional<DepthPhotoView> depth_photo;

  // The first scene point on the gaze axis of `pose` at time t_s (nullopt if
  // the gaze hits nothing), and the ground truth for it.
  std::optional<Eigen::Vector3d> GazePoint(const HeadPose& pose, double t_s = 0.0) const;
  std::optional<VergenceTruth> Truth(const StereoHead& head, const HeadPose& pose, double t_s = 0.0) const;
};

// Parses a scene file. Throws InputError naming the file and key on a missing
// or malformed key, an unknown key, or a value out of range (negative
// distance, zero focal length, a photo texture that cannot be read, ...).
SceneSpec LoadSceneFile(const std::string& path, const std::string& texture_dir);
SceneSpec ParseScene(const std::string& yaml_text, const std::string& name, const std::string& texture_dir);
// Checks a spec built in code (the same checks as the parser).
void ValidateSceneSpec(const SceneSpec& spec, const std::string& where);

// Built-in specs (no files, procedural textures only) for tests and defaults.
SceneSpec DefaultSceneSpec(NoiseClass noise_class = NoiseClass::kNatural);

// Draws one concrete scene. `distance_m`, when given, overrides the target's
// distance range. Photo textures are read here (InputError when unreadable).
Scene Instantiate(const SceneSpec& spec, std::mt19937_64& rng, std::optional<double> distance_m = std::nullopt);

// A scene with `spec`'s name, class, head, background and sensor and no planes.
Scene EmptyScene(const SceneSpec& spec);
// A plane's rotation (columns: texture x, texture y, normal away from the
// head) for a yaw about the vertical axis, then a pitch about the horizontal one.
Eigen::Matrix3d PlaneRotation(double yaw_deg, double pitch_deg);

// A texture's mip pyramid as a Plane holds it (level 0 = full size, then
// cv::pyrDown levels down to < 32 px or 8 levels, each padded by one replicated
// row and column for bilinear sampling).
std::vector<cv::Mat> BuildMips(const cv::Mat& tex);

// Makes the texture of a spec (procedural or photo); InputError naming `where`.
cv::Mat MakeTexture(const TextureSpec& spec, const std::string& texture_dir, uint64_t seed, const std::string& where);

// The default folder of photographs: $VERGE_TEXTURE_DIR, else the data folder's
// textures/ (an installed tree), else <build>/data/textures.
std::string DefaultTextureDir();

}  // namespace verge
