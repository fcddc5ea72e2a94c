// The stereo renderer: exact perspective, bilinear sampling,
// occlusion, sensor noise and gain/offset.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <random>

#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/texture.h"
#include "test_helpers.h"

namespace verge {
namespace {

// A texture with one Gaussian blob at texel (bx, by): its world point is known.
cv::Mat BlobTexture(int size, double bx, double by, double sigma) {
  cv::Mat t(size, size, CV_8U);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      t.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(
          20 + 220 * std::exp(-((x - bx) * (x - bx) + (y - by) * (y - by)) / (2 * sigma * sigma)));
  return t;
}

Eigen::Vector2d Centroid(const cv::Mat& img, const Eigen::Vector2d& near, int radius) {
  double sw = 0, sx = 0, sy = 0;
  for (int y = int(near.y()) - radius; y <= int(near.y()) + radius; ++y)
    for (int x = int(near.x()) - radius; x <= int(near.x()) + radius; ++x) {
      if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
      const double w = std::max(0, img.at<uint8_t>(y, x) - 25);
      sw += w, sx += w * x, sy += w * y;
    }
  return {sx / sw, sy / sw};
}

TEST(Renderer, ARenderedPointLiesWhereThePinholeModelProjectsItWithinHalfAPixel) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0, 1);
  const StereoHead head;
  StereoRenderer renderer(head, 1);
  RenderOptions clean;
  clean.sensor_noise = false;
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double d = 0.4 + 3.0 * uni(rng), size_m = 0.6 * d;
    const int tex = 512;
    const double bx = 100 + 312 * uni(rng), by = 100 + 312 * uni(rng);
    // Sigma of ~2 image pixels whatever the distance.
    const double texels_per_px = (tex - 1) / size_m * d / head.camera().focal_px;
    Scene scene;
    scene.head = head.config();
    scene.planes.push_back(test::MakePlane("target", {0.2 * (uni(rng) - 0.5), 0.2 * (uni(rng) - 0.5), d}, size_m,
                                           BlobTexture(tex, bx, by, 2.0 * texels_per_px)));
    scene.planes[0].rotation = Eigen::AngleAxisd(DegToRad(40 * (uni(rng) - 0.5)), Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Plane& p = scene.planes[0];
    const Eigen::Vector3d blob = p.centre_m + (bx / (tex - 1) - 0.5) * size_m * p.rotation.col(0) +
                                 (by / (tex - 1) - 0.5) * size_m * p.rotation.col(1);
    const HeadPose pose{10 * (uni(rng) - 0.5), 10 * (uni(rng) - 0.5), head.VergenceForDistance(d) + 4 * (uni(rng) - 0.5)};
    cv::Mat left, right;
    renderer.Render(scene, pose, 0, &left, &right, clean);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const auto uv = head.Project(eye, pose, blob);
      ASSERT_TRUE(uv);
      if (uv->x() < 20 || uv->y() < 20 || uv->x() > 490 || uv->y() > 458) continue;
      const Eigen::Vector2d c = Centroid(eye == Eye::kLeft ? left : right, *uv, 10);
      EXPECT_NEAR(c.x(), uv->x(), 0.5) << "trial " << trial;
      EXPECT_NEAR(c.y(), uv->y(), 0.5) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Renderer, FixatingTheBlobPutsItAtBothImageCentres) {
  const StereoHead head;
  StereoRenderer renderer(head, 1);
  RenderOptions clean;
  clean.sensor_noise = false;
  Scene scene;
  scene.head = head.config();
  scene.planes.push_back(test::MakePlane("target", {0.3, -0.2, 1.5}, 1.0, BlobTexture(512, 200, 300, 4)));
  const Eigen::Vector3d blob(0.3 + (200.0 / 511 - 0.5), -0.2 + (300.0 / 511 - 0.5), 1.5);
  const HeadPose pose = head.FixatePoint(blob);
  cv::Mat left, right;
  renderer.Render(scene, pose, 0, &left, &right, clean);
  const Eigen::Vector2d centre(head.camera().cx_px, head.camera().cy_px);
  EXPECT_LT((Centroid(left, centre, 12) - centre).norm(), 0.5);
  EXPECT_LT((Centroid(right, centre, 12) - centre).norm(), 0.5);
}

// A slow reference: per-pixel ray casting in double precision, nearest plane,
// bilinear sampling of level 0.
int ReferencePixel(const Scene& scene, const StereoHead& head, const HeadPose& pose, Eye eye, int u, int v) {
  const CameraPose cam = head.PoseOf(eye, pose);
  const Eigen::Vector3d r = head.PixelRay(eye, pose, u, v);
  double best = 1e300;
  int value = int(scene.background_grey);
  for (const auto& p : scene.planes) {
    const auto l = p.Intersect(cam.position_m, r, 0);
    if (!l || *l >= best) continue;
    best = *l;
    const Eigen::Vector3d q = cam.position_m + *l * r - p.centre_m;
    const cv::Mat& t = p.mips[0];
    const double x = (q.dot(p.rotation.col(0)) / p.width_m + 0.5) * (t.cols - 2);
    const double y = (q.dot(p.rotation.col(1)) / p.height_m + 0.5) * (t.rows - 2);
    const int x0 = std::min(int(x), t.cols - 2), y0 = std::min(int(y), t.rows - 2);
    const double ax = x - x0, ay = y - y0;
    auto at = [&](int yy, int xx) { return double(t.at<uint8_t>(yy, xx)); };
    value = int(std::lround((1 - ay) * ((1 - ax) * at(y0, x0) + ax * at(y0, x0 + 1)) +
                            ay * ((1 - ax) * at(y0 + 1, x0) + ax * at(y0 + 1, x0 + 1))));
  }
  return value;
}

TEST(Renderer, MatchesARayCastingReferenceIncludingOcclusionOfSlantedPlanes) {
  const StereoHead head;
  StereoRenderer renderer(head, 1);
  RenderOptions ref_opts;
  ref_opts.sensor_noise = false;
  ref_opts.use_mips = false;
  Scene scene;
  scene.head = head.config();
  scene.background_grey = 77;
  scene.planes.push_back(test::MakePlane("near", {0.1, 0.05, 1.0}, 0.5, MakeNaturalTexture({256, 256}, 1)));
  scene.planes[0].rotation = Eigen::AngleAxisd(DegToRad(35), Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.planes.push_back(test::MakePlane("crossing", {-0.05, 0, 1.1}, 0.8, MakeNaturalTexture({512, 512}, 2)));
  scene.planes[1].rotation = Eigen::AngleAxisd(DegToRad(-30), Eigen::Vector3d::UnitY()).toRotationMatrix() *
                             Eigen::AngleAxisd(DegToRad(20), Eigen::Vector3d::UnitX()).toRotationMatrix();
  scene.planes.push_back(test::MakePlane("far", {0, 0, 3.0}, 2.5, MakeNaturalTexture({1024, 1024}, 3)));
  const HeadPose pose{3, -2, 8};
  cv::Mat img[2];
  renderer.Render(scene, pose, 0, &img[0], &img[1], ref_opts);
  int bad = 0, n = 0;
  int owners[4] = {0, 0, 0, 0};
  for (int e = 0; e < 2; ++e)
    for (int v = 0; v < img[e].rows; v += 3)
      for (int u = 0; u < img[e].cols; u += 3) {
        const int ref = ReferencePixel(scene, head, pose, e == 0 ? Eye::kLeft : Eye::kRight, u, v);
        bad += std::abs(int(img[e].at<uint8_t>(v, u)) - ref) > 2;
        ++n;
        owners[ref == 77 ? 3 : 0]++;
      }
  // Pixels on an occlusion or rectangle boundary may differ (sub-pixel position of the edge).
  EXPECT_LT(double(bad) / n, 0.004) << bad << " of " << n;
  EXPECT_GT(owners[3], 0);  // the background is seen somewhere
}

TEST(Renderer, SensorNoiseAndGainOffsetFollowTheSensorSpec) {
  const StereoHead head;
  StereoRenderer renderer(head, 9);
  Scene scene;
  scene.head = head.config();
  scene.planes.push_back(test::MakePlane("flat", {0, 0, 2}, 10, cv::Mat(64, 64, CV_8U, cv::Scalar(100))));
  scene.sensor.noise_sd_grey = 3.0;
  scene.sensor.gain_left = 1.0;
  scene.sensor.gain_right = 1.2;
  scene.sensor.offset_right_grey = -10;
  cv::Mat l1, r1, l2, r2;
  renderer.Render(scene, {}, 0, &l1, &r1);
  renderer.Render(scene, {}, 0, &l2, &r2);
  cv::Scalar ml, sl, mr, sr;
  cv::meanStdDev(l1, ml, sl);
  cv::meanStdDev(r1, mr, sr);
  EXPECT_NEAR(ml[0], 100, 0.3);
  EXPECT_NEAR(mr[0], 1.2 * 100 - 10, 0.3);
  EXPECT_NEAR(sl[0], 3.0, 0.15);
  cv::Mat diff;
  cv::subtract(l1, l2, diff, cv::noArray(), CV_32F);
  cv::Scalar md, sd;
  cv::meanStdDev(diff, md, sd);
  EXPECT_NEAR(sd[0], 3.0 * std::sqrt(2.0), 0.3);  // fresh noise each frame
}

}  // namespace
}  // namespace verge
