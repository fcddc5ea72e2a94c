#include "sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace verge {
namespace {
constexpr int kNoiseTableSize = 1 << 16;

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
  best_w_.resize(w);
  owner_.resize(w);
  xi_.resize(w);
  yi_.resize(w);
  grey_.resize(w);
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
  noise16_.assign(kNoiseTableSize + head_.camera().width_px, 0);
  if (sd_grey <= 0) return;
  std::mt19937_64 rng(NextRandom());
  std::normal_distribution<double> n(0.0, 16.0 * sd_grey);
  for (auto& v : noise16_) v = static_cast<int32_t>(std::lround(n(rng)));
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

  // Mip level: texels per pixel at the plane centre's depth about 1..2 at level L.
  size_t level = 0;
  const cv::Mat& base = plane.mips[0];
  if (use_mips && plane.mips.size() > 1) {
    const double z = std::max(1e-3, (rt * (c - cam.position_m)).z());
    const double texels_per_px = (base.cols - 1) / plane.width_m * z / k.focal_px;
    if (texels_per_px > 1.0) level = std::min<size_t>(plane.mips.size() - 1, size_t(std::floor(std::log2(texels_per_px))));
  }
  const cv::Mat& tex = plane.mips[level];
  const double tw = tex.cols - 2, th = tex.rows - 2;  // level size - 1 (the mips are padded by one)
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
  view->xmax = static_cast<float>(tw) - 1.0f / 512;
  view->ymax = static_cast<float>(th) - 1.0f / 512;
  view->texels = tex.ptr<uint8_t>(0);
  view->stride = tex.step[0];
  return true;
}

void StereoRenderer::Render(const Scene& scene, const HeadPose& pose, double t_s, cv::Mat* left, cv::Mat* right,
                            const RenderOptions& options) {
  RenderEye(scene, pose, Eye::kLeft, t_s, left, options);
  RenderEye(scene, pose, Eye::kRight, t_s, right, options);
}

void StereoRenderer::RenderEye(const Scene& scene, const HeadPose& pose, Eye eye, double t_s, cv::Mat* out,
                               const RenderOptions& options) {
  const auto& k = head_.camera();
  const int width = k.width_px, height = k.height_px;
  out->create(height, width, CV_8UC1);
  const CameraPose cam = head_.PoseOf(eye, pose);
  views_.clear();
  for (const auto& p : scene.planes) {
    PlaneView v;
    if (SetUpView(p, cam, t_s, options.use_mips, &v)) views_.push_back(v);
    if (views_.size() >= 127) break;
  }

  // Gain/offset table and noise, in 1/16 grey levels.
  const bool noisy = options.sensor_noise;
  const double gain = noisy ? (eye == Eye::kLeft ? scene.sensor.gain_left : scene.sensor.gain_right) : 1.0;
  const double offset = noisy ? (eye == Eye::kLeft ? scene.sensor.offset_left_grey : scene.sensor.offset_right_grey) : 0.0;
  int32_t lut16[256];
  for (int g = 0; g < 256; ++g) lut16[g] = static_cast<int32_t>(std::lround(16.0 * (gain * g + offset))) + 8;
  EnsureNoiseTable(noisy ? scene.sensor.noise_sd_grey : 0.0);
  const uint8_t bg = cv::saturate_cast<uint8_t>(scene.background_grey);

  float* best_w = best_w_.data();
  int8_t* owner = owner_.data();
  int32_t* xi = xi_.data();
  int32_t* yi = yi_.data();
  uint8_t* grey = grey_.data();

  for (int v = 0; v < height; ++v) {
    std::fill(best_w, best_w + width, 0.0f);
    std::fill(owner, owner + width, int8_t(-1));
    // Occlusion: the largest 1/z over the planes whose rectangle covers the pixel.
    for (size_t i = 0; i < views_.size(); ++i) {
      const PlaneView& pv = views_[i];
      const double w0 = pv.w0 + pv.wv * v, x0 = pv.x0 + pv.xv * v, y0 = pv.y0 + pv.yv * v;
      double lo = 0, hi = width - 1;
      ClipHalfLine(w0 - 1e-9, pv.wu, &lo, &hi);                       // in front: W > 0
      ClipHalfLine(x0, pv.xu, &lo, &hi);                              // x >= 0
      ClipHalfLine((pv.xmax + 1.0 / 512) * w0 - x0, (pv.xmax + 1.0 / 512) * pv.wu - pv.xu, &lo, &hi);  // x <= tw
      ClipHalfLine(y0, pv.yu, &lo, &hi);
      ClipHalfLine((pv.ymax + 1.0 / 512) * w0 - y0, (pv.ymax + 1.0 / 512) * pv.wu - pv.yu, &lo, &hi);
      if (!(lo <= hi)) continue;
      const int u0 = std::max(0, int(std::ceil(lo))), u1 = std::min(width - 1, int(std::floor(hi)));
      const float fw0 = float(w0), fwu = float(pv.wu);
      const int8_t id = int8_t(i);
      for (int u = u0; u <= u1; ++u) {
        const float w = fw0 + fwu * float(u);
        const bool nearer = w > best_w[u];
        best_w[u] = nearer ? w : best_w[u];
        owner[u] = nearer ? id : owner[u];
      }
    }
    // Sample each run of pixels owned by one plane.
    for (int a = 0; a < width;) {
      const int8_t id = owner[a];
      int b = a + 1;
      while (b < width && owner[b] == id) ++b;
      if (id < 0) {
        std::fill(grey + a, grey + b, bg);
      } else {
        const PlaneView& pv = views_[id];
        const float fw0 = float(pv.w0 + pv.wv * v), fwu = float(pv.wu);
        const float fx0 = float(pv.x0 + pv.xv * v), fxu = float(pv.xu);
        const float fy0 = float(pv.y0 + pv.yv * v), fyu = float(pv.yu);
        const float xmax = pv.xmax, ymax = pv.ymax;
        for (int u = a; u < b; ++u) {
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
        for (int u = a; u < b; ++u) {
          const int32_t x = xi[u], y = yi[u];
          const int32_t ax = x & 255, ay = y & 255;
          const uint8_t* p = tex + size_t(y >> 8) * stride + (x >> 8);
          const int32_t top = (int32_t(p[0]) << 8) + (int32_t(p[1]) - p[0]) * ax;
          const int32_t bot = (int32_t(p[stride]) << 8) + (int32_t(p[stride + 1]) - p[stride]) * ax;
          grey[u] = uint8_t(((top << 8) + (bot - top) * ay + (1 << 15)) >> 16);
        }
      }
      a = b;
    }
    // Camera response and sensor noise.
    uint8_t* dst = out->ptr<uint8_t>(v);
    if (noisy) {
      const int32_t* noise = noise16_.data() + (NextRandom() % kNoiseTableSize);
      for (int u = 0; u < width; ++u) {
        const int32_t val = (lut16[grey[u]] + noise[u]) >> 4;
        dst[u] = uint8_t(std::min(255, std::max(0, val)));
      }
    } else {
      std::copy(grey, grey + width, dst);
    }
  }
}

}  // namespace verge
