// Scenes with depth: clutter (the truth is the first surface on the gaze axis,
// the renderer's occlusion agrees, the geometry follows from the seed) and
// real_depth (the homography render, the gaze point and offset from the
// ground-truth disparity against direct geometry).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "sim/depth_scene.h"
#include "sim/renderer.h"
#include "test_helpers.h"

namespace verge {
namespace {

ClutterSpec SmallTextures() {
  ClutterSpec c;  // the defaults are the documented generator; only the textures are small here
  c.surface_texture_px = 64;
  c.wall_texture_px = 64;
  return c;
}

Scene ClutterTextures(const ClutterSpec& c, uint64_t seed) {
  SceneSpec base = DefaultSceneSpec(NoiseClass::kNatural);
  std::mt19937_64 rng(seed);
  return MakeClutterTextures(base, c, {}, 0, rng);
}

// The nearest hit of the gaze axis by marching in 1 mm steps and testing
// containment in each rectangle: independent of Plane::Intersect's algebra.
std::optional<double> MarchGaze(const Scene& s) {
  for (double z = 0.001; z < 20; z += 0.001) {
    const Eigen::Vector3d p(0, 0, z);
    for (const auto& pl : s.planes) {
      const Eigen::Vector3d q = p - pl.centre_m;
      if (std::abs(q.dot(pl.rotation.col(2))) <= 0.0005 && std::abs(q.dot(pl.rotation.col(0))) <= 0.5 * pl.width_m &&
          std::abs(q.dot(pl.rotation.col(1))) <= 0.5 * pl.height_m)
        return z;
    }
  }
  return std::nullopt;
}

TEST(Clutter, TruthIsTheFirstSurfaceOnTheGazeAxis) {
  const ClutterSpec c = SmallTextures();
  const Scene textures = ClutterTextures(c, 1);
  int on_surface = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    const Scene s = DrawClutterScene(textures, c, rng);
    const auto g = s.GazePoint(HeadPose{});
    ASSERT_TRUE(g) << "seed " << seed;  // the wall always covers the axis
    const auto marched = MarchGaze(s);
    ASSERT_TRUE(marched);
    EXPECT_NEAR(g->z(), *marched, 0.002) << "seed " << seed;
    EXPECT_NEAR(s.target_distance_m, g->norm(), 1e-9);
    on_surface += s.target_index != 0;
  }
  // Objects in front of the wall are on the axis in a fair share of the trials.
  std::printf("[clutter] the gaze meets a surface before the wall in %d of 60 trials\n", on_surface);
  EXPECT_GT(on_surface, 10);
}

TEST(Clutter, TheRendererShowsTheSurfaceTheTruthNames) {
  // Flat, distinct grey per plane. The pixel where the truth projects must
  // show the plane that a ray cast from that camera to the truth point meets
  // first: the truth's own plane unless the point is hidden from that eye
  // (half-occlusion, counted), so the renderer's per-pixel occlusion agrees
  // with the geometry.
  const ClutterSpec c = SmallTextures();
  Scene textures = ClutterTextures(c, 2);
  for (size_t i = 0; i < textures.planes.size(); ++i)
    textures.planes[i].mips = test::Mips(cv::Mat(64, 64, CV_8U, cv::Scalar(20 + 30 * double(i))));
  const StereoHead head(textures.head);
  StereoRenderer renderer(head, 1);
  RenderOptions clean;
  clean.sensor_noise = false;
  int checked = 0, seen_by_both = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    const Scene s = DrawClutterScene(textures, c, rng);
    HeadPose pose;
    pose.vergence_deg = head.VergenceForDistance(s.target_distance_m) - 2.0;
    const auto t = s.Truth(head, pose);
    ASSERT_TRUE(t);
    cv::Mat img[2];
    renderer.Render(s, pose, 0, &img[0], &img[1], clean);
    bool both = true;
    for (int e = 0; e < 2; ++e) {
      const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
      const Eigen::Vector2d px = e == 0 ? t->left_px : t->right_px;
      const cv::Point p(int(std::lround(px.x())), int(std::lround(px.y())));
      // Skip points within a pixel of a silhouette (rounding decides there).
      bool uniform = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) uniform &= img[e].at<uint8_t>(p.y + dy, p.x + dx) == img[e].at<uint8_t>(p);
      if (!uniform) continue;
      const Eigen::Vector3d o = head.PoseOf(eye, pose).position_m, dir = t->point_m - o;
      int first = -1;
      double best = 2.0;
      for (size_t i = 0; i < s.planes.size(); ++i) {
        const auto l = s.planes[i].Intersect(o, dir, 0.0);
        if (l && *l < best) best = *l, first = int(i);
      }
      ASSERT_GE(first, 0);
      EXPECT_EQ(img[e].at<uint8_t>(p), uint8_t(20 + 30 * first)) << "seed " << seed << " eye " << e;
      both &= first == s.target_index;
      ++checked;
    }
    seen_by_both += both;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(seen_by_both, 45);  // half-occlusion of the fixated point is the exception
}

TEST(Clutter, ANearerSurfaceOccludesAFartherOne) {
  const cv::Mat grey(64, 64, CV_8U, cv::Scalar(0));
  Scene s;
  s.planes.push_back(test::MakePlane("wall", {0, 0, 4}, 10, grey + 200));
  s.planes.push_back(test::MakePlane("far", {0, 0, 2}, 0.5, grey + 120));
  s.planes.push_back(test::MakePlane("near", {0.05, 0, 1}, 0.2, grey + 40));
  EXPECT_NEAR(s.GazePoint(HeadPose{})->z(), 1.0, 1e-12);
  s.planes[2].centre_m.x() = 0.2;  // moved off the axis: the far one is seen
  EXPECT_NEAR(s.GazePoint(HeadPose{})->z(), 2.0, 1e-12);
  // The nearer plane wins per pixel whatever the list order.
  std::swap(s.planes[1], s.planes[2]);
  s.planes[1].centre_m.x() = 0.05;
  EXPECT_NEAR(s.GazePoint(HeadPose{})->z(), 1.0, 1e-12);
  const StereoHead head;
  StereoRenderer renderer(head, 1);
  RenderOptions clean;
  clean.sensor_noise = false;
  cv::Mat l, r;
  renderer.Render(s, HeadPose{0, 0, head.VergenceForDistance(1.0)}, 0, &l, &r, clean);
  EXPECT_EQ(l.at<uint8_t>(240, 256), 40);  // the fixated near plane
  EXPECT_EQ(l.at<uint8_t>(240, 256 - 60), 120);  // left of it: the far plane
  EXPECT_EQ(l.at<uint8_t>(20, 20), 200);  // the corner: the wall
}

TEST(Clutter, TheGeometryFollowsFromTheSeedWithinItsRanges) {
  const ClutterSpec c = SmallTextures();
  const Scene textures = ClutterTextures(c, 3);
  auto draw = [&](uint64_t seed) {
    std::mt19937_64 rng(seed);
    return DrawClutterScene(textures, c, rng);
  };
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const Scene a = draw(seed), b = draw(seed), other = draw(seed + 1000);
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (size_t i = 0; i < a.planes.size(); ++i) {
      EXPECT_EQ(a.planes[i].centre_m, b.planes[i].centre_m);
      EXPECT_EQ(a.planes[i].rotation, b.planes[i].rotation);
      EXPECT_EQ(a.planes[i].width_m, b.planes[i].width_m);
    }
    EXPECT_NE(a.planes[0].centre_m.z(), other.planes[0].centre_m.z());
    const int n = int(a.planes.size()) - 1;
    EXPECT_GE(n, c.surfaces_min);
    EXPECT_LE(n, c.surfaces_max);
    const double wall = a.planes[0].centre_m.z();
    EXPECT_GE(wall, c.wall_distance_m.lo);
    EXPECT_LE(wall, c.wall_distance_m.hi);
    for (int i = 1; i <= n; ++i) {
      const Plane& p = a.planes[size_t(i)];
      EXPECT_GE(p.centre_m.z(), c.surface_distance_m.lo);
      EXPECT_LE(p.centre_m.z(), std::min(c.surface_distance_m.hi, wall - 0.2) + 1e-12);
      EXPECT_LE(std::abs(std::atan2(p.centre_m.x(), p.centre_m.z())), DegToRad(c.surface_spread_deg) + 1e-12);
      EXPECT_GE(p.width_m, c.surface_size_m.lo);
      EXPECT_LE(p.height_m, c.surface_size_m.hi);
    }
  }
}

// ---- real_depth ----

// A synthetic pair of flat photos with disparity `d` everywhere.
std::shared_ptr<DepthPhoto> SyntheticPhoto(float d) {
  auto p = std::make_shared<DepthPhoto>();
  const cv::Mat tex = test::Mips(cv::Mat(cv::Size(400, 300), CV_8U, cv::Scalar(90)))[0];
  p->left_mips = {tex};
  p->right_mips = {tex};
  p->disparity = cv::Mat(300, 400, CV_32F, cv::Scalar(d));
  p->max_disparity_px = d;
  p->focal_px = 1000;
  p->baseline_m = 0.15;
  return p;
}

TEST(RealDepth, TheGazePointOfAConstantDisparityIsAtFbOverD) {
  auto photo = SyntheticPhoto(50);
  DepthPhotoView v{photo, 150.0, 149.5};
  auto g = DepthPhotoGazePoint(v, HeadPose{});
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->z(), 1000 * 0.15 / 50, 1e-9);
  // A nearer surface (d = 80) from column 180 on: the axis point of
  // disparity q projects to u = cx + q / 2, so it reaches that surface at
  // q = 80 (u = 190) before the far one.
  photo->disparity.colRange(180, 400).setTo(80);
  photo->max_disparity_px = 80;
  g = DepthPhotoGazePoint(v, HeadPose{});
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->z(), 1000 * 0.15 / 80, 1e-9);
  // Unknown ground truth where the axis crosses: no truth.
  photo->disparity.colRange(185, 195).setTo(0);
  EXPECT_FALSE(DepthPhotoGazePoint(v, HeadPose{}));
  // A nearer surface (d = 60) in columns 150..179 only: the axis points of
  // disparity q in (50, 60) project to u in (175, 180), behind it as the left
  // camera sees it (hidden, so unknown), before reaching the far surface.
  photo->disparity.setTo(50);
  photo->disparity.colRange(150, 180).setTo(60);
  EXPECT_FALSE(DepthPhotoGazePoint(v, HeadPose{}));
  EXPECT_THROW(DepthPhotoGazePoint(v, HeadPose{5, 0, 0}), std::invalid_argument);
}

// The Aloe pair from the texture folder or opencv-doc; skips the test if absent.
std::shared_ptr<const DepthPhoto> Aloe() {
  static std::shared_ptr<const DepthPhoto> photo = [] () -> std::shared_ptr<const DepthPhoto> {
    for (const std::string& dir : {DefaultTextureDir(), std::string("/usr/share/doc/opencv-doc/examples/data")}) {
      if (std::filesystem::exists(dir + "/aloeGT.png") && std::filesystem::exists(dir + "/aloeL.jpg"))
        return LoadDepthPhoto(RealDepthSpec{}, dir, StereoHead().baseline_m(), "aloe");
    }
    return nullptr;
  }();
  return photo;
}

TEST(RealDepth, TheGroundTruthIsTheLeftViewsDisparityInPixels) {
  // aloeGT.png against the photos: 15 x 15 patches of the left photo with
  // ground truth and texture, matched along the same row of the right photo
  // (normalised cross-correlation, parabolic sub-pixel peak). The measured
  // disparity x_left - x_right equals the ground-truth value x 1: the map is
  // the left view's, in full-size pixels (disparity_scale 1).
  const auto photo = Aloe();
  if (!photo) GTEST_SKIP() << "aloeGT.png not found (package opencv-doc)";
  const cv::Mat& l = photo->left_mips[0];
  const cv::Mat& r = photo->right_mips[0];
  std::mt19937 rng(1);
  constexpr int h = 7;
  int n = 0, within = 0, within_if_right = 0;
  while (n < 200) {
    const int x = std::uniform_int_distribution<int>(330, 1200)(rng), y = std::uniform_int_distribution<int>(20, 1089)(rng);
    const float gt = photo->disparity.at<float>(y, x);
    if (!(gt > 0)) continue;
    const cv::Mat patch = l(cv::Rect(x - h, y - h, 2 * h + 1, 2 * h + 1));
    cv::Scalar mean, sd;
    cv::meanStdDev(patch, mean, sd);
    if (sd[0] < 12) continue;
    const int x0 = x - 320;
    cv::Mat score;
    cv::matchTemplate(r(cv::Rect(x0 - h, y - h, 320 + 2 * h + 1, 2 * h + 1)), patch, score, cv::TM_CCOEFF_NORMED);
    double best;
    cv::Point at;
    cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
    if (best < 0.9 || at.x == 0 || at.x == score.cols - 1) continue;
    const float a = score.at<float>(0, at.x - 1), b = score.at<float>(0, at.x), c = score.at<float>(0, at.x + 1);
    const double xr = x0 + at.x + 0.5 * (a - c) / (a - 2 * b + c);
    ++n;
    within += std::abs((x - xr) - gt) <= 1.0;
    // Were it the right view's map, the value at the matched right pixel would agree as often.
    within_if_right += std::abs((x - xr) - photo->disparity.at<float>(y, int(std::lround(xr)))) <= 1.0;
  }
  std::printf("[aloe] measured disparity within 1 px of the ground truth at %d of %d left pixels (%d if read at the right pixel)\n",
              within, n, within_if_right);
  EXPECT_GE(within, 170);
  EXPECT_GT(within, within_if_right);
}

TEST(RealDepth, AtVergenceZeroTheRenderIsThePhotoAtHalfScale) {
  const auto photo = Aloe();
  if (!photo) GTEST_SKIP() << "aloeL.jpg / aloeGT.png not found (package opencv-doc)";
  const cv::Mat full = photo->left_mips[0];
  Scene s;
  s.depth_photo = DepthPhotoView{photo, 0.5 * (full.cols - 1), 0.5 * (full.rows - 1)};
  const StereoHead head;
  StereoRenderer renderer(head, 1);
  RenderOptions clean;
  clean.sensor_noise = false;
  cv::Mat l, r;
  renderer.Render(s, HeadPose{}, 0, &l, &r, clean);
  // f_photo = 2 f_out and both principal points at the centres: output (u, v)
  // is photo (cx + 2 (u - 255.5), cy + 2 (v - 239.5)) = (2u + 129.5, 2v + 75.5),
  // i.e. (u + 64.75, v + 37.75) of the half-size mip. Bilinear there, by hand:
  const cv::Mat& half = photo->left_mips[1];
  double sum = 0;
  for (int v = 0; v < l.rows; ++v)
    for (int u = 0; u < l.cols; ++u) {
      const int x = u + 64, y = v + 37;
      const double want = 0.25 * 0.25 * half.at<uint8_t>(y, x) + 0.75 * 0.25 * half.at<uint8_t>(y, x + 1) +
                          0.25 * 0.75 * half.at<uint8_t>(y + 1, x) + 0.75 * 0.75 * half.at<uint8_t>(y + 1, x + 1);
      sum += std::abs(l.at<uint8_t>(v, u) - want);
    }
  EXPECT_LT(sum / double(l.total()), 0.6);  // rounding and warpPerspective's 1/32 px fixed point
  // Against the full-size photo averaged over the 2 x 2 block at (2u + 129, 2v + 75):
  // pyrDown's Gaussian blurs more than the box, but the alignment is exact: no
  // shift of the comparison does better.
  cv::Mat expect;
  cv::resize(full(cv::Rect(129, 75, 1024, 960)), expect, l.size(), 0, 0, cv::INTER_AREA);
  cv::Mat diff;
  cv::absdiff(l, expect, diff);
  EXPECT_LT(cv::mean(diff)[0], 6.0);
  auto mad = [&](int dx, int dy) {
    const cv::Rect roi(8, 8, l.cols - 16, l.rows - 16);
    cv::Mat d;
    cv::absdiff(l(roi), expect(roi + cv::Point(dx, dy)), d);
    return cv::mean(d)[0];
  };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      EXPECT_LT(mad(0, 0), mad(dx, dy)) << dx << "," << dy;
    }
  cv::Mat expect_r;
  cv::resize(photo->right_mips[0](cv::Rect(129, 75, 1024, 960)), expect_r, r.size(), 0, 0, cv::INTER_AREA);
  cv::absdiff(r, expect_r, diff);
  EXPECT_LT(cv::mean(diff)[0], 6.0);
}

TEST(RealDepth, TheTrueOffsetFromTheGroundTruthAgreesWithDirectGeometry) {
  const auto photo = Aloe();
  if (!photo) GTEST_SKIP() << "aloeGT.png not found (package opencv-doc)";
  const StereoHead head;
  const auto& k = head.camera();
  SceneSpec base = DefaultSceneSpec();
  int cases = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    const Scene s = DrawRealDepthScene(base, photo, RealDepthSpec{}, rng);
    const DepthPhotoView& v = *s.depth_photo;
    for (double err : {-4.0, -1.0, 0.0, 2.5}) {
      HeadPose pose;
      pose.vergence_deg = std::max(0.0, head.VergenceForDistance(s.target_distance_m) - err);
      const auto t = s.Truth(head, pose);
      ASSERT_TRUE(t);
      // Direct: the left output pixel of the truth -> left photo pixel (its
      // homography) -> right photo pixel (minus the ground-truth disparity
      // there) -> right output pixel (the inverse of the right homography).
      const cv::Matx33d hl = DepthPhotoHomography(v, k, head.PoseOf(Eye::kLeft, pose).rotation, 0);
      const cv::Matx33d hr = DepthPhotoHomography(v, k, head.PoseOf(Eye::kRight, pose).rotation, 0);
      const cv::Vec3d pl = hl * cv::Vec3d(t->left_px.x(), t->left_px.y(), 1);
      const double xl = pl[0] / pl[2], yl = pl[1] / pl[2];
      EXPECT_NEAR(yl, v.cy_px, 1e-6);
      const int x0 = int(std::floor(xl)), y0 = int(std::floor(yl));
      const double fx = xl - x0, fy = yl - y0;
      const cv::Mat& d = photo->disparity;
      const double disp = (1 - fy) * ((1 - fx) * d.at<float>(y0, x0) + fx * d.at<float>(y0, x0 + 1)) +
                          fy * ((1 - fx) * d.at<float>(y0 + 1, x0) + fx * d.at<float>(y0 + 1, x0 + 1));
      const cv::Vec3d pr = hr.inv() * cv::Vec3d(xl - disp, yl, 1);
      EXPECT_NEAR(pr[0] / pr[2], t->right_px.x(), 0.02);
      EXPECT_NEAR(pr[1] / pr[2], t->right_px.y(), 1e-6);
      // Closed form: offset = f_out tan(atan(D / (2 f_photo)) - vergence / 2).
      const double closed = k.focal_px * std::tan(std::atan(disp / (2 * photo->focal_px)) - 0.5 * DegToRad(pose.vergence_deg));
      EXPECT_NEAR(t->offset_px, closed, 0.01);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 48);
}

TEST(RealDepth, ViewsAreRedrawnFromTheSeedUntilTheGazeHasGroundTruth) {
  const auto photo = Aloe();
  if (!photo) GTEST_SKIP() << "aloeGT.png not found (package opencv-doc)";
  const SceneSpec base = DefaultSceneSpec();
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 a(seed), b(seed);
    const Scene sa = DrawRealDepthScene(base, photo, RealDepthSpec{}, a);
    const Scene sb = DrawRealDepthScene(base, photo, RealDepthSpec{}, b);
    EXPECT_EQ(sa.depth_photo->cx_px, sb.depth_photo->cx_px);
    EXPECT_EQ(sa.depth_photo->cy_px, sb.depth_photo->cy_px);
    EXPECT_TRUE(sa.GazePoint(HeadPose{}));
    EXPECT_LE(std::abs(sa.depth_photo->cx_px - 640.5), RealDepthSpec{}.window_x_px);
    // Lab distances: the Aloe disparities (12..211 px) at f b = 186 m px.
    EXPECT_GT(sa.target_distance_m, 0.8);
    EXPECT_LT(sa.target_distance_m, 16);
  }
}

}  // namespace
}  // namespace verge
