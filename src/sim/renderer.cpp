#include "sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sim/depth_scene.h"

namespace verge {
namespace {
constexpr int kNoiseTableSize = 1 << 16;
constexpr uint64_t kNoiseTableSeed = 0x6E6F697365ULL;

// Intersects [lo, hi] with {u : a + b u >= 0}.
void ClipHalfLine(double a, double b, double* lo, double* hi) {
  if (b > 0) *lo = std::max(*lo, -a / b);
  else if (b < 0) *hi = std::min(*hi, -a / b);
  else if (a < 0) *hi = -std::numeric_limits<double>::infinity();
}
}  // namespace

StereoRenderer::StereoRenderer(const StereoHead& head, uint64_t seed)
    : head_(head), rng_state_(seed * 0x9E3779B97F4A7C15ull + 0x1234567ull) {
  const int w = head_.camera().width_px;
  xi_.resize(w);
  yi_.resize(w);
}

uint64_t StereoRenderer::NextRandom() {
  // splitmix64
  uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void StereoRenderer::EnsureNoiseTable(double sd_grey) {
  if (sd_grey == noise_sd_) return;
  noise_sd_ = sd_grey;
  static std::mutex mutex;
  static std::map<std::pair<double, int>, std::shared_ptr<const std::vector<int32_t>>> tables;
  const int width = head_.camera().width_px;
  std::lock_guard lock(mutex);
  auto& table = tables[{sd_grey, width}];
  if (!table) {
    auto t = std::make_shared<std::vector<int32_t>>(kNoiseTableSize + width, 0);
    if (sd_grey > 0) {
      std::mt19937_64 rng(kNoiseTableSeed);
      std::normal_distribution<double> n(0.0, 16.0 * sd_grey);
      for (auto& v : *t) v = static_cast<int32_t>(std::lround(n(rng)));
    }
    table = std::move(t);
  }
  noise16_ = table;
}

bool StereoRenderer::SetUpView(const Plane& plane, const CameraPose& cam, double t_s, bool use_mips,
                               PlaneView* view) const {
  const auto& k = head_.camera();
  const Eigen::Vector3d c = plane.CentreAt(t_s);
  const Eigen::Vector3d ex = plane.rotation.col(0), ey = plane.rotation.col(1), n = plane.rotation.col(2);
  const double h = n.dot(c - cam.position_m);
  if (std::abs(h) < 1e-9) return false;  // seen edge-on
  const Eigen::Matrix3d rt = cam.rotation.transpose();
  // In camera coordinates r_c = (x/z, y/z, 1): W = 1/z = nc . r_c, a W = A . r_c, b W = B . r_c,
  // where (a, b) are the plane coordinates (metres from its centre) of the ray's hit.
  const Eigen::Vector3d nc = rt * n / h;
  const Eigen::Vector3d a_vec = ex.dot(cam.position_m - c) * nc + rt * ex;
  const Eigen::Vector3d b_vec = ey.dot(cam.position_m - c) * nc + rt * ey;

  // Mip level: about 1..2 texels per pixel at level L, at the plane centre's distance.
  size_t level = 0;
  const cv::Mat& base = plane.mips[0];
  if (use_mips && plane.mips.size() > 1) {
    // The distance from the head centre, not from this camera: both cameras
    // then sample the same level (equal blur keeps the pair matchable).
    const double z = std::max(1e-3, c.norm());
    const double texels_per_px = (base.cols - 1) / plane.width_m * z / k.focal_px;
    if (texels_per_px > 1.0) level = std::min<size_t>(plane.mips.size() - 1, size_t(std::floor(std::log2(texels_per_px))));
  }
  const cv::Mat& tex = plane.mips[level];
  // Level-L texel coordinates are level-0 ones / 2^L (cv::pyrDown keeps texel
  // 2i of a level at texel i of the next), so all levels register exactly.
  const double scale = std::ldexp(1.0, -int(level));
  const double tw = (base.cols - 2) * scale, th = (base.rows - 2) * scale;  // (level-0 size - 1) / 2^L
  // Texture coordinate x = (a / width + 0.5) * tw, times W.
  const Eigen::Vector3d sx = (a_vec / plane.width_m + 0.5 * nc) * tw;
  const Eigen::Vector3d sy = (b_vec / plane.height_m + 0.5 * nc) * th;
  // r_c = ((u - cx) / f, (v - cy) / f, 1): coefficients on u, v and 1.
  auto to_uv = [&](const Eigen::Vector3d& s, double* cu, double* cv, double* c0) {
    *cu = s.x() / k.focal_px;
    *cv = s.y() / k.focal_px;
    *c0 = s.z() - s.x() * k.cx_px / k.focal_px - s.y() * k.cy_px / k.focal_px;
  };
  to_uv(nc, &view->wu, &view->wv, &view->w0);
  to_uv(sx, &view->xu, &view->xv, &view->x0);
  to_uv(sy, &view->yu, &view->yv, &view->y0);
  view->xlim = tw;
  view->ylim = th;
  view->xmax = static_cast<float>(tex.cols - 2) - 1.0f / 512;  // unpadded level size - 1, minus a bit
  view->ymax = static_cast<float>(tex.rows - 2) - 1.0f / 512;
  view->texels = tex.ptr<uint8_t>(0);
  view->stride = tex.step[0];
  return true;
}

void StereoRenderer::Render(const Scene& scene, const HeadPose& pose, double t_s, cv::Mat* left, cv::Mat* right,
                            const RenderOptions& options) {
  RenderEye(scene, pose, Eye::kLeft, t_s, left, options);
  RenderEye(scene, pose, Eye::kRight, t_s, right, options);
}

void StereoRenderer::SetUpSensor(const Scene& scene, Eye eye, bool noisy, int32_t lut16[256]) {
  const double gain = noisy ? (eye == Eye::kLeft ? scene.sensor.gain_left : scene.sensor.gain_right) : 1.0;
  const double offset = noisy ? (eye == Eye::kLeft ? scene.sensor.offset_left_grey : scene.sensor.offset_right_grey) : 0.0;
  for (int g = 0; g < 256; ++g) lut16[g] = static_cast<int32_t>(std::lround(16.0 * (gain * g + offset))) + 8;
  EnsureNoiseTable(noisy ? scene.sensor.noise_sd_grey : 0.0);
}

void StereoRenderer::RenderDepthPhotoEye(const Scene& scene, const HeadPose& pose, Eye eye, cv::Mat* out,
                                         const RenderOptions& options) {
  if (pose.pan_deg != 0 || pose.tilt_deg != 0)
    throw std::invalid_argument("real_depth scenes are rendered exactly at pan = tilt = 0 only");
  const DepthPhotoView& view = *scene.depth_photo;
  const auto& k = head_.camera();
  const int level = options.use_mips ? DepthPhotoLevel(*view.photo, k) : 0;
  const cv::Mat& src = (eye == Eye::kLeft ? view.photo->left_mips : view.photo->right_mips)[static_cast<size_t>(level)];
  const cv::Matx33d h = DepthPhotoHomography(view, k, head_.PoseOf(eye, pose).rotation, level);
  cv::warpPerspective(src, *out, h, cv::Size(k.width_px, k.height_px), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                      cv::BORDER_CONSTANT, cv::Scalar(cv::saturate_cast<uint8_t>(scene.background_grey)));
  if (!options.sensor_noise) return;
  int32_t lut16[256];
  SetUpSensor(scene, eye, true, lut16);
  for (int v = 0; v < out->rows; ++v) {
    uint8_t* dst = out->ptr<uint8_t>(v);
    const int32_t* noise = noise16_->data() + (NextRandom() % kNoiseTableSize);
    for (int u = 0; u < out->cols; ++u) dst[u] = uint8_t(std::min(255, std::max(0, (lut16[dst[u]] + noise[u]) >> 4)));
  }
}

// long: one pass of the ray caster (pose, rays, planes, texture lookup, noise) over
// shared per-call buffers; each step is commented below.
void StereoRenderer::RenderEye(const Scene& scene, const HeadPose& pose, Eye eye, double t_s, cv::Mat* out,
                               const RenderOptions& options) {
  if (scene.depth_photo) return RenderDepthPhotoEye(scene, pose, eye, out, options);
  const auto& k = head_.camera();
  const int width = k.width_px, height = k.height_px;
  out->create(height, width, CV_8UC1);
  const CameraPose cam = head_.PoseOf(eye, pose);
  views_.clear();
  for (const auto& p : scene.planes) {
    PlaneView v;
    if (SetUpView(p, cam, t_s, options.use_mips, &v)) views_.push_back(v);
  }

  // Gain/offset table and noise, in 1/16 grey levels.
  const bool noisy = options.sensor_noise;
  int32_t lut16[256];
  SetUpSensor(scene, eye, noisy, lut16);
  const uint8_t bg = cv::saturate_cast<uint8_t>(scene.background_grey);

  int32_t* xi = xi_.data();
  int32_t* yi = yi_.data();
  const size_t np = views_.size();
  std::vector<double>& lo = span_lo_;
  std::vector<double>& hi = span_hi_;
  std::vector<double>& rw0 = row_w0_;
  lo.resize(np);
  hi.resize(np);
  rw0.resize(np);
  std::vector<int>& breaks = breaks_;

  for (int v = 0; v < height; ++v) {
    uint8_t* dst = out->ptr<uint8_t>(v);
    const int32_t* noise = noisy ? noise16_->data() + (NextRandom() % kNoiseTableSize) : nullptr;
    // Where each plane's rectangle is seen on this row: one interval, from five
    // linear inequalities in u.
    breaks.clear();
    breaks.push_back(0);
    breaks.push_back(width);
    for (size_t i = 0; i < np; ++i) {
      const PlaneView& pv = views_[i];
      const double w0 = pv.w0 + pv.wv * v, x0 = pv.x0 + pv.xv * v, y0 = pv.y0 + pv.yv * v;
      const double xm = pv.xlim, ym = pv.ylim;
      double l = 0, h = width - 1;
      ClipHalfLine(w0 - 1e-9, pv.wu, &l, &h);           // in front: W = 1/z > 0
      ClipHalfLine(x0, pv.xu, &l, &h);                  // x >= 0
      ClipHalfLine(xm * w0 - x0, xm * pv.wu - pv.xu, &l, &h);  // x <= tw
      ClipHalfLine(y0, pv.yu, &l, &h);
      ClipHalfLine(ym * w0 - y0, ym * pv.wu - pv.yu, &l, &h);
      rw0[i] = w0;
      if (!(l <= h)) {
        lo[i] = 1, hi[i] = 0;  // empty
        continue;
      }
      lo[i] = std::ceil(l);
      hi[i] = std::floor(h);
      if (lo[i] > hi[i]) continue;
      breaks.push_back(int(lo[i]));
      breaks.push_back(int(hi[i]) + 1);
    }
    // Occlusion: the nearer of two planes (larger 1/z) changes only where
    // their 1/z, both linear in u, cross.
    for (size_t i = 0; i < np; ++i)
      for (size_t j = i + 1; j < np; ++j) {
        const double dw = views_[i].wu - views_[j].wu;
        if (dw == 0) continue;
        const double ux = (rw0[j] - rw0[i]) / dw;
        if (ux > 0 && ux < width) breaks.push_back(int(std::ceil(ux)));
      }
    std::sort(breaks.begin(), breaks.end());
    for (size_t k = 0; k + 1 < breaks.size(); ++k) {
      const int a = breaks[k], b = breaks[k + 1];
      if (a >= b) continue;
      // Every pixel of [a, b) is seen by the same planes in the same order: decide at pixel a.
      int id = -1;
      double best = 0;
      for (size_t i = 0; i < np; ++i) {
        if (a < lo[i] || a > hi[i]) continue;
        const double w = rw0[i] + views_[i].wu * a;
        if (w > best) best = w, id = int(i);
      }
      if (id < 0) {
        if (noisy) {
          const int32_t base = lut16[bg];
          for (int u = a; u < b; ++u) dst[u] = uint8_t(std::min(255, std::max(0, (base + noise[u]) >> 4)));
        } else {
          std::fill(dst + a, dst + b, bg);
        }
        continue;
      }
      const PlaneView& pv = views_[id];
      const float fw0 = float(rw0[id]), fwu = float(pv.wu);
      const float fx0 = float(pv.x0 + pv.xv * v), fxu = float(pv.xu);
      const float fy0 = float(pv.y0 + pv.yv * v), fyu = float(pv.yu);
      const float xmax = pv.xmax, ymax = pv.ymax;
      for (int u = a; u < b; ++u) {  // vectorised: exact perspective division per pixel
        const float fu = float(u);
        const float inv = 1.0f / (fw0 + fwu * fu);
        float x = (fx0 + fxu * fu) * inv, y = (fy0 + fyu * fu) * inv;
        x = std::min(std::max(x, 0.0f), xmax);
        y = std::min(std::max(y, 0.0f), ymax);
        xi[u] = int32_t(x * 256.0f);
        yi[u] = int32_t(y * 256.0f);
      }
      const uint8_t* tex = pv.texels;
      const size_t stride = pv.stride;
      auto sample = [&](int u) {
        const int32_t x = xi[u], y = yi[u];
        const int32_t ax = x & 255, ay = y & 255;
        const uint8_t* p = tex + size_t(y >> 8) * stride + (x >> 8);
        const int32_t top = (int32_t(p[0]) << 8) + (int32_t(p[1]) - p[0]) * ax;
        const int32_t bot = (int32_t(p[stride]) << 8) + (int32_t(p[stride + 1]) - p[stride]) * ax;
        return ((top << 8) + (bot - top) * ay + (1 << 15)) >> 16;
      };
      if (noisy) {
        for (int u = a; u < b; ++u) dst[u] = uint8_t(std::min(255, std::max(0, (lut16[sample(u)] + noise[u]) >> 4)));
      } else {
        for (int u = a; u < b; ++u) dst[u] = uint8_t(sample(u));
      }
    }
  }
}

}  // namespace verge
