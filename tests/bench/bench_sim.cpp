// Simulator speed: a 512 x 480 stereo pair (target plane, background
// plane, sensor noise) must render in at most 2.5 ms median on one core.
// Baseline for comparison: cv::warpPerspective per plane + cv::randn. The
// clutter scene (7 planes) must render at least 2x faster than that baseline
// in the same run.
// Figures: docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <random>

#include "head/stereo_geometry.h"
#include "sim/camera_timing.h"
#include "sim/depth_scene.h"
#include "sim/renderer.h"
#include "sim/scene.h"

namespace {

struct Fixture {
  verge::Scene scene;
  verge::HeadPose pose;
  explicit Fixture(double distance_m, double yaw_deg = 0) {
    verge::SceneSpec spec = verge::DefaultSceneSpec(verge::NoiseClass::kNatural);
    spec.target.size_deg = 20;  // target and background both visible
    spec.target.yaw_deg = {yaw_deg, yaw_deg};
    std::mt19937_64 rng(3);
    scene = verge::Instantiate(spec, rng, distance_m);
    const verge::StereoHead head(scene.head);
    pose.vergence_deg = head.VergenceForDistance(distance_m) + 1.0;
  }
};

// Renders `scene` at `pose` with our renderer, one pair per iteration.
void RenderLoop(benchmark::State& state, const verge::Scene& scene, const verge::HeadPose& pose) {
  const verge::StereoHead head(scene.head);
  verge::StereoRenderer renderer(head, 1);
  cv::Mat left, right;
  for (auto _ : state) {
    renderer.Render(scene, pose, 0.0, &left, &right);
    benchmark::DoNotOptimize(left.data);
    benchmark::DoNotOptimize(right.data);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["planes"] = double(scene.planes.size());
}

void BM_RenderStereoPair(benchmark::State& state) {
  const Fixture f(state.range(0) / 10.0, double(state.range(1)));
  RenderLoop(state, f.scene, f.pose);
}
// Args: target distance in dm, target slant in deg.
BENCHMARK(BM_RenderStereoPair)->Args({10, 0})->Args({3, 0})->Args({60, 0})->Args({15, 30})->Unit(benchmark::kMillisecond);

// The naive way, for comparison: warpPerspective per plane and camera, a mask
// composite (painter's order: farthest plane centre first) and randn noise.
void WarpPerspectivePair(const verge::Scene& scene, const verge::StereoHead& head, const verge::HeadPose& pose,
                         cv::RNG& rng, cv::Mat out[2]) {
  const auto& k = head.camera();
  const cv::Size size(k.width_px, k.height_px);
  static thread_local cv::Mat warped, mask, noise;
  noise.create(size, CV_16S);
  const cv::Mat kmat = (cv::Mat_<double>(3, 3) << k.focal_px, 0, k.cx_px, 0, k.focal_px, k.cy_px, 0, 0, 1);
  for (int e = 0; e < 2; ++e) {
    const auto cam = head.PoseOf(e == 0 ? verge::Eye::kLeft : verge::Eye::kRight, pose);
    std::vector<size_t> order(scene.planes.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return (scene.planes[a].centre_m - cam.position_m).norm() > (scene.planes[b].centre_m - cam.position_m).norm();
    });
    out[e] = cv::Mat(size, CV_8U, cv::Scalar(110));
    for (const size_t pi : order) {
      const auto& p = scene.planes[pi];
      const cv::Mat& tex = p.mips[0];
      // Texture pixel -> world -> image.
      cv::Mat h(3, 3, CV_64F);
      const Eigen::Matrix3d rt = cam.rotation.transpose();
      const Eigen::Vector3d ex = rt * p.rotation.col(0) * (p.width_m / (tex.cols - 2));
      const Eigen::Vector3d ey = rt * p.rotation.col(1) * (p.height_m / (tex.rows - 2));
      const Eigen::Vector3d c0 = rt * (p.centre_m - cam.position_m) - 0.5 * (tex.cols - 2) * ex - 0.5 * (tex.rows - 2) * ey;
      for (int r = 0; r < 3; ++r) {
        h.at<double>(r, 0) = ex[r];
        h.at<double>(r, 1) = ey[r];
        h.at<double>(r, 2) = c0[r];
      }
      const cv::Mat hm = kmat * h;
      cv::warpPerspective(tex, warped, hm, size, cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
      cv::warpPerspective(cv::Mat(tex.size(), CV_8U, cv::Scalar(255)), mask, hm, size, cv::INTER_NEAREST);
      warped.copyTo(out[e], mask);
    }
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::add(out[e], noise, out[e], cv::noArray(), CV_8U);
  }
}

void BaselineLoop(benchmark::State& state, const verge::Scene& scene, const verge::HeadPose& pose) {
  const verge::StereoHead head(scene.head);
  cv::Mat out[2];
  cv::RNG rng(1);
  for (auto _ : state) {
    WarpPerspectivePair(scene, head, pose, rng, out);
    benchmark::DoNotOptimize(out[0].data);
  }
  state.counters["planes"] = double(scene.planes.size());
}

void BM_RenderStereoPairWarpPerspectiveBaseline(benchmark::State& state) {
  const Fixture f(1.0);
  BaselineLoop(state, f.scene, f.pose);
}
BENCHMARK(BM_RenderStereoPairWarpPerspectiveBaseline)->Unit(benchmark::kMillisecond);

// A clutter scene of the default scenario's generator (ClutterSpec defaults,
// natural 1/f textures) with 6 surfaces and the wall, verged 1 deg short of the
// first surface on the gaze axis.
struct ClutterFixture {
  verge::Scene scene;
  verge::HeadPose pose;
  ClutterFixture() {
    const verge::ClutterSpec c;
    std::mt19937_64 rng(3);
    const verge::Scene textures = verge::MakeClutterTextures(verge::DefaultSceneSpec(), c, {}, 0, rng);
    for (uint64_t seed = 1;; ++seed) {  // the first draw with all six surfaces
      std::mt19937_64 g(seed);
      scene = verge::DrawClutterScene(textures, c, g);
      if (int(scene.planes.size()) == 1 + c.surfaces_max) break;
    }
    pose.vergence_deg = verge::StereoHead(scene.head).VergenceForDistance(scene.target_distance_m) + 1.0;
  }
};

void BM_RenderClutterPair(benchmark::State& state) {
  static const ClutterFixture f;
  RenderLoop(state, f.scene, f.pose);
}
BENCHMARK(BM_RenderClutterPair)->Unit(benchmark::kMillisecond);

void BM_RenderClutterPairWarpPerspectiveBaseline(benchmark::State& state) {
  static const ClutterFixture f;
  BaselineLoop(state, f.scene, f.pose);
}
BENCHMARK(BM_RenderClutterPairWarpPerspectiveBaseline)->Unit(benchmark::kMillisecond);

// A real_depth pair (the Aloe photos warped by each camera's homography, noise).
void BM_RenderRealDepthPair(benchmark::State& state) {
  const std::string dir = verge::DefaultTextureDir();
  if (!std::filesystem::exists(dir + "/aloeGT.png")) {
    state.SkipWithError("aloeGT.png not in the texture folder (tools/setup.sh)");
    return;
  }
  const auto photo = verge::LoadDepthPhoto(verge::RealDepthSpec{}, dir, verge::StereoHead().baseline_m(), "aloe");
  std::mt19937_64 rng(1);
  const verge::Scene scene = verge::DrawRealDepthScene(verge::DefaultSceneSpec(), photo, verge::RealDepthSpec{}, rng);
  const verge::HeadPose pose{0, 0, verge::StereoHead(scene.head).VergenceForDistance(scene.target_distance_m) + 1.0};
  RenderLoop(state, scene, pose);
}
BENCHMARK(BM_RenderRealDepthPair)->Unit(benchmark::kMillisecond);

void BM_SimulateTimingCycles(benchmark::State& state) {
  const verge::CameraTiming camera;
  for (auto _ : state) {
    verge::DriveModel drive(verge::DefaultVergenceDrive(), 2);
    auto s = verge::SimulateCycles(10000, camera, drive, verge::kHostComputeS, 3);
    benchmark::DoNotOptimize(s.data());
  }
}
BENCHMARK(BM_SimulateTimingCycles)->Unit(benchmark::kMillisecond);

}  // namespace
