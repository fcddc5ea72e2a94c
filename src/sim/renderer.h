// Stereo rendering of a Scene for a head pose: exact perspective of every
// textured plane with bilinear sampling, per-pixel occlusion (the nearest
// plane wins), then the camera's gain/offset and additive sensor noise.
//
// How it meets the 2.5 ms budget for a 512 x 480 pair (docs/BENCHMARKS.md):
//  - per plane and camera, texture coordinates times inverse depth are affine
//    in (u, v) (a homography whose third row is 1/z), so a row costs two
//    multiply-adds per coordinate and one division per pixel, in a loop the
//    compiler vectorises;
//  - the pixels of a row where a plane can be seen form one interval (solved
//    from five linear inequalities), so only that span is touched;
//  - occlusion: two planes' 1/z are linear in u too, so the nearer plane
//    changes only at span ends and crossings; each run of pixels owned by one
//    plane (found per row from those few break points) is sampled with integer fixed-point (8-bit fraction) bilinear
//    interpolation from the mip level whose texels are about pixel-sized;
//  - sensor noise comes from a precomputed Gaussian table read at a random
//    offset per row, gain/offset through a 256-entry table, in fixed point
//    with 4 fractional bits. The table is a fixed function of the noise sd
//    and the image width, made once per process and shared by every renderer
//    (making it costs about as much as rendering a pair); a renderer's seed
//    decides the row offsets, i.e. its noise stream.
// A real_depth scene (Scene::depth_photo) is drawn instead by warping each
// photo with its camera's homography K_photo R K_out^-1 (cv::warpPerspective,
// bilinear, from the photo's mip level whose texels are about pixel-sized;
// background grey outside the photo), then the same gain/offset and noise.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <vector>

#include "head/stereo_geometry.h"
#include "sim/scene.h"

namespace verge {

struct RenderOptions {
  bool sensor_noise = true;  // false: no noise, no gain/offset (for geometry tests)
  bool use_mips = true;      // false: always sample texture level 0
};

class StereoRenderer {
 public:
  // `head` gives the cameras (its size is the output size); `seed` the noise.
  StereoRenderer(const StereoHead& head, uint64_t seed);

  // Renders both cameras at `pose`, with the scene's moving planes at clock
  // time t_s. Outputs are (re)allocated as CV_8UC1 of the camera's size.
  void Render(const Scene& scene, const HeadPose& pose, double t_s, cv::Mat* left, cv::Mat* right,
              const RenderOptions& options = {});
  void RenderEye(const Scene& scene, const HeadPose& pose, Eye eye, double t_s, cv::Mat* out,
                 const RenderOptions& options = {});

  const StereoHead& head() const { return head_; }

 private:
  // One plane as seen by one camera at one level: texture coordinate * W and
  // W = 1/z_camera, each affine in (u, v): value = cu * u + cv * v + c0.
  struct PlaneView {
    double wu, wv, w0, xu, xv, x0, yu, yv, y0;
    double xlim, ylim; // the plane's rectangle ends at x = xlim, y = ylim
    float xmax, ymax;  // clamp limits (level size - 1)
    const uint8_t* texels;
    size_t stride;
  };
  void RenderDepthPhotoEye(const Scene& scene, const HeadPose& pose, Eye eye, cv::Mat* out,
                           const RenderOptions& options);
  // The gain/offset table (1/16 grey levels, +8 for rounding) of `eye`, and the noise table.
  void SetUpSensor(const Scene& scene, Eye eye, bool noisy, int32_t lut16[256]);
  bool SetUpView(const Plane& plane, const CameraPose& cam, double t_s, bool use_mips, PlaneView* view) const;
  void EnsureNoiseTable(double sd_grey);
  uint64_t NextRandom();

  StereoHead head_;
  uint64_t rng_state_;
  double noise_sd_ = -1.0;
  std::shared_ptr<const std::vector<int32_t>> noise16_;  // round(16 * N(0, sd)), read at random offsets
  // Row scratch.
  std::vector<int32_t> xi_, yi_;
  std::vector<double> span_lo_, span_hi_, row_w0_;
  std::vector<int> breaks_;
  std::vector<PlaneView> views_;
};

}  // namespace verge
