#include "head/stereo_geometry.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/error.h"

namespace verge {
namespace {
Eigen::Matrix3d RotY(double rad) { return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
// R_x(b) maps +z to (0, -sin b, cos b): positive tilt looks up (-y).
Eigen::Matrix3d RotX(double rad) { return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitX()).toRotationMatrix(); }

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

void CameraIntrinsics::Validate(const std::string& where) const {
  if (width_px <= 0 || height_px <= 0)
    throw InputError(where, "image size must be positive, got " + std::to_string(width_px) + " x " +
                                std::to_string(height_px));
  if (!(focal_px > 0) || !std::isfinite(focal_px))
    throw InputError(where, "focal_px must be positive, got " + Num(focal_px));
  if (!(cx_px >= 0 && cx_px <= width_px - 1 && cy_px >= 0 && cy_px <= height_px - 1))
    throw InputError(where, "principal point (" + Num(cx_px) + ", " + Num(cy_px) + ") lies outside the image");
}

double CameraIntrinsics::horizontal_fov_deg() const { return RadToDeg(2 * std::atan(0.5 * width_px / focal_px)); }

void StereoHeadConfig::Validate(const std::string& where) const {
  camera.Validate(where);
  if (!(baseline_m > 0) || !std::isfinite(baseline_m))
    throw InputError(where, "baseline_m must be positive, got " + Num(baseline_m));
  if (!(vergence_min_deg >= 0 && vergence_min_deg < vergence_max_deg && vergence_max_deg < 180))
    throw InputError(where, "vergence range must satisfy 0 <= min < max < 180 deg, got [" + Num(vergence_min_deg) +
                                ", " + Num(vergence_max_deg) + "]");
  if (!(pan_min_deg < pan_max_deg) || !(tilt_min_deg < tilt_max_deg))
    throw InputError(where, "pan and tilt ranges must be non-empty");
}

StereoHead::StereoHead(StereoHeadConfig config) : config_(config) { config_.Validate("stereo head"); }

Eigen::Matrix3d StereoHead::HeadRotation(const HeadPose& pose) {
  return RotY(DegToRad(pose.pan_deg)) * RotX(DegToRad(pose.tilt_deg));
}

Eigen::Vector3d StereoHead::GazeDirection(const HeadPose& pose) { return HeadRotation(pose) * Eigen::Vector3d::UnitZ(); }

CameraPose StereoHead::PoseOf(Eye eye, const HeadPose& pose) const {
  const Eigen::Matrix3d rh = HeadRotation(pose);
  const double side = (eye == Eye::kLeft) ? -1.0 : 1.0;
  CameraPose cp;
  cp.position_m = rh * Eigen::Vector3d(side * 0.5 * config_.baseline_m, 0, 0);
  // Inward: the left camera (side -1) turns towards +x, the right towards -x.
  cp.rotation = rh * RotY(-side * 0.5 * DegToRad(pose.vergence_deg));
  return cp;
}

std::optional<Eigen::Vector2d> StereoHead::Project(Eye eye, const HeadPose& pose, const Eigen::Vector3d& point_m) const {
  const CameraPose cp = PoseOf(eye, pose);
  const Eigen::Vector3d pc = cp.rotation.transpose() * (point_m - cp.position_m);
  if (pc.z() <= 1e-9) return std::nullopt;
  const auto& k = config_.camera;
  return Eigen::Vector2d(k.cx_px + k.focal_px * pc.x() / pc.z(), k.cy_px + k.focal_px * pc.y() / pc.z());
}

Eigen::Vector3d StereoHead::PixelRay(Eye eye, const HeadPose& pose, double u_px, double v_px) const {
  const auto& k = config_.camera;
  const Eigen::Vector3d rc((u_px - k.cx_px) / k.focal_px, (v_px - k.cy_px) / k.focal_px, 1.0);
  return PoseOf(eye, pose).rotation * rc;
}

HeadPose StereoHead::FixatePoint(const Eigen::Vector3d& point_m) const {
  const double dist = point_m.norm();
  if (!(dist > 0)) throw std::invalid_argument("FixatePoint: the point must not be the head centre");
  const Eigen::Vector3d d = point_m / dist;
  HeadPose pose;
  pose.pan_deg = RadToDeg(std::atan2(d.x(), d.z()));
  const Eigen::Vector3d dp = RotY(-DegToRad(pose.pan_deg)) * d;  // in the panned frame: (0, y, z)
  pose.tilt_deg = RadToDeg(std::atan2(-dp.y(), dp.z()));
  pose.vergence_deg = VergenceForDistance(dist);
  return pose;
}

double StereoHead::VergenceForDistance(double distance_m) const {
  return RadToDeg(2 * std::atan(0.5 * config_.baseline_m / distance_m));
}

double StereoHead::DistanceForVergence(double vergence_deg) const {
  if (vergence_deg <= 0) return std::numeric_limits<double>::infinity();
  return 0.5 * config_.baseline_m / std::tan(0.5 * DegToRad(vergence_deg));
}

double StereoHead::OffsetPxForVergenceError(double error_deg) const {
  return config_.camera.focal_px * std::tan(0.5 * DegToRad(error_deg));
}

double StereoHead::VergenceErrorForOffsetPx(double offset_px) const {
  return RadToDeg(2 * std::atan(offset_px / config_.camera.focal_px));
}

VergenceTruth CalcVergenceTruth(const StereoHead& head, const HeadPose& pose, const Eigen::Vector3d& point_m) {
  VergenceTruth t;
  t.point_m = point_m;
  t.distance_m = point_m.norm();
  const auto l = head.Project(Eye::kLeft, pose, point_m);
  const auto r = head.Project(Eye::kRight, pose, point_m);
  if (!l || !r) throw std::invalid_argument("CalcVergenceTruth: the point is behind a camera");
  t.left_px = *l;
  t.right_px = *r;
  t.offset_px = 0.5 * (l->x() - r->x());
  // The vergence that fixates the point from the current pan/tilt: the one at
  // which its two horizontal image angles cancel. For a point on the gaze axis
  // this is VergenceForDistance(distance); in general it is the current
  // vergence plus the mean horizontal angle error of the two cameras.
  const auto& k = head.camera();
  const double ang_l = std::atan((l->x() - k.cx_px) / k.focal_px);
  const double ang_r = std::atan((r->x() - k.cx_px) / k.focal_px);
  t.vergence_error_deg = RadToDeg(ang_l - ang_r);
  return t;
}

}  // namespace verge
