// Stereo-head geometry: two pinhole cameras on a pan/tilt platform with a
// symmetric vergence axis (paper section 2, Figure 2).
//
// Frames (right-handed, metres):
//   world = the head frame at pan = tilt = 0, origin at the midpoint of the
//   baseline (the centre of pan and tilt): x right, y down, z forward.
//   camera = x right in the image (+u), y down (+v), z along the optical axis.
//
// Angles:
//   pan_deg > 0 turns the gaze to the right (towards +x), about the world y axis.
//   tilt_deg > 0 turns the gaze up (towards -y), about the panned x axis.
//   vergence_deg is the TOTAL vergence angle: each camera turns inward by half
//   of it, the left camera to the right and the right camera to the left.
//   vergence_deg = 0 means parallel optical axes.
//
// Pixels: pixel (i, j) has its centre at u = i, v = j; the principal point is
// the image centre by default, u = (width - 1) / 2, v = (height - 1) / 2.
//
// Sign convention of the per-image offset (the same as MatchResult::p_px):
//   offset_px = (u_left - u_right) / 2, half the left-right disparity of a
//   point. offset_px > 0 means the point lies to the right of the centre in the
//   left image and to the left of it in the right image: the head is
//   under-converged and the vergence angle must INCREASE. The vergence error
//   is error_deg = vergence that fixates the point - current vergence, so that
//   sign(error_deg) == sign(offset_px), and for a point on the gaze axis
//   offset_px = focal_px * tan(error_deg / 2) exactly.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace verge {

struct CameraIntrinsics {
  int width_px = 512;
  int height_px = 480;
  double focal_px = 620.0;   // about 45 deg horizontal field at 512 px
  double cx_px = 255.5;      // principal point (pixel-centre coordinates)
  double cy_px = 239.5;

  // Throws InputError naming `where` unless sizes and focal length are positive
  // and the principal point lies inside the image.
  void Validate(const std::string& where) const;
  double horizontal_fov_deg() const;
};

struct HeadPose {
  double pan_deg = 0.0;
  double tilt_deg = 0.0;
  double vergence_deg = 0.0;  // total vergence angle
};

struct StereoHeadConfig {
  CameraIntrinsics camera;
  double baseline_m = 0.15;
  double vergence_min_deg = 0.0;
  double vergence_max_deg = 30.0;
  double pan_min_deg = -90.0, pan_max_deg = 90.0;
  double tilt_min_deg = -45.0, tilt_max_deg = 45.0;

  // Throws InputError naming `where` on a non-positive baseline, empty ranges
  // or bad intrinsics.
  void Validate(const std::string& where) const;
};

enum class Eye { kLeft = 0, kRight = 1 };

// A camera's pose: X_world = rotation * X_camera + position_m.
struct CameraPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

class StereoHead {
 public:
  explicit StereoHead(StereoHeadConfig config = {});

  const StereoHeadConfig& config() const { return config_; }
  const CameraIntrinsics& camera() const { return config_.camera; }
  double baseline_m() const { return config_.baseline_m; }

  // The platform rotation R_y(pan) * R_x(tilt) (head frame -> world).
  static Eigen::Matrix3d HeadRotation(const HeadPose& pose);
  CameraPose PoseOf(Eye eye, const HeadPose& pose) const;
  // The gaze (cyclopean) axis: from the baseline midpoint (the world origin)
  // along the head's z axis.
  static Eigen::Vector3d GazeDirection(const HeadPose& pose);

  // Pinhole projection of a world point, in pixels; nullopt when the point is
  // not in front of the camera (z_camera <= 1e-9 m). Not clipped to the image.
  std::optional<Eigen::Vector2d> Project(Eye eye, const HeadPose& pose, const Eigen::Vector3d& point_m) const;
  // The world-frame direction (not normalised; z_camera = 1) of pixel (u, v).
  Eigen::Vector3d PixelRay(Eye eye, const HeadPose& pose, double u_px, double v_px) const;

  // The pose whose gaze axis passes through `point_m` and whose vergence
  // fixates it: the point then projects to the principal point of both images.
  // Precondition: the point is not at the origin.
  HeadPose FixatePoint(const Eigen::Vector3d& point_m) const;

  // Symmetric vergence geometry for a point on the gaze axis at distance_m
  // from the baseline midpoint: vergence = 2 atan(baseline / (2 distance)).
  double VergenceForDistance(double distance_m) const;
  // Inverse of VergenceForDistance; +infinity for vergence_deg <= 0.
  double DistanceForVergence(double vergence_deg) const;
  // Image shift of an on-axis point for a total vergence error:
  // offset_px = focal_px * tan(error_deg / 2), and its inverse.
  double OffsetPxForVergenceError(double error_deg) const;
  double VergenceErrorForOffsetPx(double offset_px) const;

 private:
  StereoHeadConfig config_;
};

// Ground truth for evaluation only (the learner never sees it).
struct VergenceTruth {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // the fixated scene point
  double distance_m = 0.0;          // of that point from the baseline midpoint
  double vergence_error_deg = 0.0;  // vergence that fixates the point - current
  double offset_px = 0.0;           // (u_left - u_right) / 2, p_px's convention
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
};

// The truth for `point_m` (normally the first scene point on the gaze axis) at
// the given pose. Precondition: the point is in front of both cameras.
VergenceTruth CalcVergenceTruth(const StereoHead& head, const HeadPose& pose, const Eigen::Vector3d& point_m);

constexpr double kDegPerRad = 57.29577951308232;
inline double DegToRad(double deg) { return deg / kDegPerRad; }
inline double RadToDeg(double rad) { return rad * kDegPerRad; }

}  // namespace verge
