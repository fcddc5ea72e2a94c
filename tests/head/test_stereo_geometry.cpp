// Stereo-head geometry: pinhole projection, fixation, the sign
// conventions shared with MatchResult::p_px.
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <random>

#include "common/error.h"
#include "head/stereo_geometry.h"

namespace verge {
namespace {

// An independent pinhole model: explicit rotation matrices and cv::projectPoints.
Eigen::Vector2d ReferenceProject(const StereoHeadConfig& c, const HeadPose& pose, Eye eye, const Eigen::Vector3d& p) {
  auto ry = [](double deg) {
    const double a = DegToRad(deg);
    Eigen::Matrix3d m;
    m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return m;
  };
  auto rx = [](double deg) {
    const double a = DegToRad(deg);
    Eigen::Matrix3d m;
    m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
    return m;
  };
  const double side = eye == Eye::kLeft ? -1 : 1;
  const Eigen::Matrix3d rh = ry(pose.pan_deg) * rx(pose.tilt_deg);
  const Eigen::Matrix3d r = rh * ry(-side * pose.vergence_deg / 2);  // world <- camera
  const Eigen::Vector3d o = rh * Eigen::Vector3d(side * c.baseline_m / 2, 0, 0);
  const Eigen::Matrix3d rcw = r.transpose();
  const Eigen::Vector3d t = -rcw * o;
  cv::Mat rmat(3, 3, CV_64F), rvec, tvec = (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rmat.at<double>(i, j) = rcw(i, j);
  cv::Rodrigues(rmat, rvec);
  cv::Mat k = (cv::Mat_<double>(3, 3) << c.camera.focal_px, 0, c.camera.cx_px, 0, c.camera.focal_px, c.camera.cy_px, 0, 0, 1);
  std::vector<cv::Point3d> in{{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, rvec, tvec, k, cv::noArray(), out);
  return {out[0].x, out[0].y};
}

TEST(StereoGeometry, ProjectionAgreesWithAnIndependentPinholeModelWithinHalfAPixel) {
  StereoHead head;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ang(-20, 20), verg(0, 30), xy(-1, 1), z(0.3, 6);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const HeadPose pose{ang(rng), ang(rng), verg(rng)};
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const auto uv = head.Project(eye, pose, p);
      const Eigen::Vector3d pc = head.PoseOf(eye, pose).rotation.transpose() * (p - head.PoseOf(eye, pose).position_m);
      if (pc.z() < 0.05) {
        EXPECT_EQ(uv.has_value(), pc.z() > 1e-9);
        continue;
      }
      ASSERT_TRUE(uv);
      const Eigen::Vector2d ref = ReferenceProject(head.config(), pose, eye, p);
      EXPECT_NEAR(uv->x(), ref.x(), 0.5);
      EXPECT_NEAR(uv->y(), ref.y(), 0.5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000);
}

TEST(StereoGeometry, FixatingAPointPutsItAtTheCentreOfBothImages) {
  StereoHead head;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> x(-2, 2), y(-1.5, 1.5), z(0.3, 6);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const HeadPose pose = head.FixatePoint(p);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const auto uv = head.Project(eye, pose, p);
      ASSERT_TRUE(uv);
      EXPECT_NEAR(uv->x(), head.camera().cx_px, 1e-6);
      EXPECT_NEAR(uv->y(), head.camera().cy_px, 1e-6);
    }
    const VergenceTruth t = CalcVergenceTruth(head, pose, p);
    EXPECT_NEAR(t.vergence_error_deg, 0, 1e-9);
    EXPECT_NEAR(t.offset_px, 0, 1e-9);
  }
}

TEST(StereoGeometry, PanRightAndTiltUpMoveTheGazeAsDocumented) {
  EXPECT_GT(StereoHead::GazeDirection({10, 0, 0}).x(), 0);   // pan > 0: right (+x)
  EXPECT_LT(StereoHead::GazeDirection({0, 10, 0}).y(), 0);   // tilt > 0: up (-y)
  StereoHead head;
  const HeadPose pose = head.FixatePoint({0.5, -0.3, 2.0});
  EXPECT_GT(pose.pan_deg, 0);
  EXPECT_GT(pose.tilt_deg, 0);
}

TEST(StereoGeometry, VergenceDistanceAndImageShiftConversionsAreConsistent) {
  StereoHead head;
  EXPECT_NEAR(head.VergenceForDistance(0.3), 28.07, 0.01);  // 0.3 m needs about 28 deg
  EXPECT_NEAR(head.VergenceForDistance(6.0), 1.432, 0.001);
  for (double d : {0.3, 0.7, 1.5, 6.0}) EXPECT_NEAR(head.DistanceForVergence(head.VergenceForDistance(d)), d, 1e-9);
  for (double e : {-5.0, -0.1, 0.0, 0.2, 5.0})
    EXPECT_NEAR(head.VergenceErrorForOffsetPx(head.OffsetPxForVergenceError(e)), e, 1e-9);
  EXPECT_NEAR(head.OffsetPxForVergenceError(1.0), 620 * std::tan(DegToRad(0.5)), 1e-9);
}

TEST(StereoGeometry, SignOfTheTrueOffsetFollowsTheSignOfTheVergenceError) {
  // Under-converged (vergence too small): the point lies right of centre in the
  // left image, left of it in the right image, offset > 0, error > 0.
  StereoHead head;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> dist(0.3, 6), err(-8, 8), ang(-20, 20);
  for (int i = 0; i < 1000; ++i) {
    const double d = dist(rng), e = err(rng);
    const HeadPose fix{ang(rng), ang(rng), head.VergenceForDistance(d)};
    const Eigen::Vector3d p = d * StereoHead::GazeDirection(fix);
    HeadPose pose = fix;
    pose.vergence_deg -= e;  // the truth must then report error e
    const VergenceTruth t = CalcVergenceTruth(head, pose, p);
    EXPECT_NEAR(t.vergence_error_deg, e, 1e-9);
    EXPECT_NEAR(t.offset_px, head.OffsetPxForVergenceError(e), 1e-6);  // on-axis: f tan(e/2) exactly
    if (std::abs(e) > 1e-6) {
      EXPECT_EQ(t.offset_px > 0, e > 0);
      EXPECT_EQ(t.left_px.x() > head.camera().cx_px, e > 0);
      EXPECT_EQ(t.right_px.x() < head.camera().cx_px, e > 0);
    }
  }
}

TEST(StereoGeometry, BadConfigurationIsRejectedWithAMessageNamingTheInput) {
  StereoHeadConfig c;
  c.camera.focal_px = 0;
  try {
    StereoHead h(c);
    FAIL() << "zero focal length accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("focal_px"), std::string::npos) << e.what();
  }
  c = {};
  c.baseline_m = -0.1;
  EXPECT_THROW(StereoHead{c}, InputError);
  c = {};
  c.camera.cx_px = 600;
  EXPECT_THROW(StereoHead{c}, InputError);
}

}  // namespace
}  // namespace verge
