#include "sim/depth_scene.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/error.h"
#include "common/yaml_util.h"

namespace verge {
namespace {

void RequireRange(const Range& r, double lo, double hi, const std::string& where) {
  RequireInRange(r.lo, lo, hi, where);
  RequireInRange(r.hi, r.lo, hi, where);
}

cv::Mat ReadGrey(const std::string& dir, const std::string& file, int flags, const std::string& where) {
  std::filesystem::path p(file);
  if (p.is_relative()) p = std::filesystem::path(dir) / p;
  cv::Mat m = cv::imread(p.string(), flags);
  if (m.empty())
    throw InputError(where, "file '" + p.string() + "' is missing or not an image (tools/setup.sh copies opencv-doc's data)");
  if (m.channels() != 1) throw InputError(where, "file '" + p.string() + "' must be single-channel");
  return m;
}

std::vector<cv::Mat> PyrDownChain(const cv::Mat& img) {
  std::vector<cv::Mat> mips{img};
  while (mips.size() < 4 && mips.back().cols >= 64 && mips.back().rows >= 64) {
    cv::Mat next;
    cv::pyrDown(mips.back(), next);
    mips.push_back(next);
  }
  return mips;
}

// The ground truth around (u, v): bilinear value and the range of the four
// neighbours; nullopt if one is unknown (0) or out of the photo.
struct Cell {
  double value, lo, hi;
};
std::optional<Cell> Disparity(const cv::Mat& d, double u, double v) {
  const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= d.cols || v0 + 1 >= d.rows) return std::nullopt;
  const float a = d.at<float>(v0, u0), b = d.at<float>(v0, u0 + 1);
  const float c = d.at<float>(v0 + 1, u0), e = d.at<float>(v0 + 1, u0 + 1);
  if (!(a > 0 && b > 0 && c > 0 && e > 0)) return std::nullopt;
  const double fu = u - u0, fv = v - v0;
  return Cell{(1 - fv) * ((1 - fu) * a + fu * b) + fv * ((1 - fu) * c + fu * e), std::min({a, b, c, e}),
              std::max({a, b, c, e})};
}
constexpr double kMaxCellStepPx = 2.0;  // more disparity change within one cell: a depth discontinuity

}  // namespace

void ValidateClutterSpec(const ClutterSpec& c, const std::string& where) {
  RequireRange(c.wall_distance_m, 0.5, 100, where + ": wall_distance_m");
  RequireRange(c.wall_yaw_deg, -60, 60, where + ": wall_yaw_deg");
  RequireRange(c.wall_pitch_deg, -60, 60, where + ": wall_pitch_deg");
  RequireInRange(c.wall_size_rel, 1.0, 20.0, where + ": wall_size_rel");
  RequireInRange(c.surfaces_min, 0, 32, where + ": surfaces[0]");
  RequireInRange(c.surfaces_max, c.surfaces_min, 32, where + ": surfaces[1]");
  RequireRange(c.surface_distance_m, 0.1, 100, where + ": surface_distance_m");
  RequireRange(c.surface_size_m, 0.01, 10, where + ": surface_size_m");
  RequireInRange(c.surface_spread_deg, 0, 40, where + ": surface_spread_deg");
  RequireRange(c.surface_yaw_deg, -80, 80, where + ": surface_yaw_deg");
  RequireRange(c.surface_pitch_deg, -80, 80, where + ": surface_pitch_deg");
  RequireInRange(c.photo_share, 0, 1, where + ": photo_share");
  RequireInRange(c.surface_texture_px, 16, 4096, where + ": surface_texture_px");
  RequireInRange(c.wall_texture_px, 16, 4096, where + ": wall_texture_px");
}

Scene MakeClutterTextures(const SceneSpec& base, const ClutterSpec& c, const std::vector<std::string>& photos,
                          int texture_index, std::mt19937_64& rng) {
  Scene sc = EmptyScene(base);
  std::uniform_real_distribution<double> uni(0, 1);
  int next_photo = texture_index;
  for (int i = 0; i <= c.surfaces_max; ++i) {
    TextureSpec t = base.target.texture;
    t.kind = TextureSpec::Kind::kNatural;
    t.size_px = i == 0 ? c.wall_texture_px : c.surface_texture_px;
    const bool photo = i > 0 && !photos.empty() && uni(rng) < c.photo_share;
    if (photo) {
      t.kind = TextureSpec::Kind::kPhoto;
      t.file = photos[static_cast<size_t>(next_photo++) % photos.size()];
    }
    Plane p;
    p.name = i == 0 ? "wall" : fmt::format("surface{}", i);
    p.mips = BuildMips(MakeTexture(t, base.texture_dir, rng() | 1, base.name + ": " + p.name + " texture"));
    sc.planes.push_back(std::move(p));
  }
  return sc;
}

Scene DrawClutterScene(const Scene& textures, const ClutterSpec& c, std::mt19937_64& rng) {
  Scene sc = textures;
  const int n = std::uniform_int_distribution<int>(c.surfaces_min, c.surfaces_max)(rng);
  sc.planes.resize(static_cast<size_t>(1 + n));
  Plane& wall = sc.planes[0];
  const double wd = c.wall_distance_m.Draw(rng);
  wall.centre_m = Eigen::Vector3d(0, 0, wd);
  wall.rotation = PlaneRotation(c.wall_yaw_deg.Draw(rng), c.wall_pitch_deg.Draw(rng));
  wall.width_m = wall.height_m = c.wall_size_rel * wd;
  for (int i = 1; i <= n; ++i) {
    Plane& p = sc.planes[static_cast<size_t>(i)];
    const double z = std::min(c.surface_distance_m.Draw(rng), wd - 0.2);
    const double ax = DegToRad(c.surface_spread_deg) * (2 * std::uniform_real_distribution<double>(0, 1)(rng) - 1);
    const double ay = DegToRad(c.surface_spread_deg) * (2 * std::uniform_real_distribution<double>(0, 1)(rng) - 1);
    p.centre_m = Eigen::Vector3d(z * std::tan(ax), z * std::tan(ay), z);
    p.width_m = c.surface_size_m.Draw(rng);
    p.height_m = c.surface_size_m.Draw(rng);
    p.rotation = PlaneRotation(c.surface_yaw_deg.Draw(rng), c.surface_pitch_deg.Draw(rng));
  }
  // The target is the surface the gaze axis meets first.
  const Eigen::Vector3d dir = StereoHead::GazeDirection(HeadPose{});
  std::optional<double> best;
  for (size_t i = 0; i < sc.planes.size(); ++i) {
    const auto l = sc.planes[i].Intersect(Eigen::Vector3d::Zero(), dir, 0.0);
    if (l && (!best || *l < *best)) best = l, sc.target_index = static_cast<int>(i);
  }
  sc.target_distance_m = best ? *best : 0.0;
  return sc;
}

void ValidateRealDepthSpec(const RealDepthSpec& r, const std::string& where) {
  if (r.left.empty() || r.right.empty() || r.disparity.empty())
    throw InputError(where, "left, right and disparity must name files");
  RequireInRange(r.disparity_scale, 1e-3, 100, where + ": disparity_scale");
  RequireInRange(r.photo_focal_px, 10, 1e5, where + ": photo_focal_px");
  RequireInRange(r.window_x_px, 0, 1e4, where + ": window_px[0]");
  RequireInRange(r.window_y_px, 0, 1e4, where + ": window_px[1]");
}

std::shared_ptr<const DepthPhoto> LoadDepthPhoto(const RealDepthSpec& r, const std::string& texture_dir,
                                                 double baseline_m, const std::string& where) {
  ValidateRealDepthSpec(r, where);
  auto out = std::make_shared<DepthPhoto>();
  out->name = r.left;
  const cv::Mat left = ReadGrey(texture_dir, r.left, cv::IMREAD_GRAYSCALE, where + ": left");
  const cv::Mat right = ReadGrey(texture_dir, r.right, cv::IMREAD_GRAYSCALE, where + ": right");
  const cv::Mat gt = ReadGrey(texture_dir, r.disparity, cv::IMREAD_UNCHANGED, where + ": disparity");
  if (left.size() != right.size() || gt.size() != left.size())
    throw InputError(where, fmt::format("the pair and its disparity differ in size ({}x{}, {}x{}, {}x{})", left.cols,
                                        left.rows, right.cols, right.rows, gt.cols, gt.rows));
  if (cv::countNonZero(gt) == 0) throw InputError(where + ": disparity", "no pixel has ground truth");
  gt.convertTo(out->disparity, CV_32F, r.disparity_scale);
  cv::minMaxLoc(out->disparity, nullptr, &out->max_disparity_px);
  out->left_mips = PyrDownChain(left);
  out->right_mips = PyrDownChain(right);
  out->focal_px = r.photo_focal_px;
  out->baseline_m = baseline_m;
  return out;
}

std::optional<Eigen::Vector3d> DepthPhotoGazePoint(const DepthPhotoView& view, const HeadPose& pose) {
  if (pose.pan_deg != 0 || pose.tilt_deg != 0)
    throw std::invalid_argument("real_depth scenes are exact at pan = tilt = 0 only");
  const DepthPhoto& ph = *view.photo;
  constexpr double kStep = 0.25;
  double q_prev = std::ceil(ph.max_disparity_px) + 1.0;  // above every disparity: the axis is in free space
  std::optional<double> g_prev;
  if (const auto d = Disparity(ph.disparity, view.cx_px + 0.5 * q_prev, view.cy_px)) g_prev = d->value - q_prev;
  for (double q = q_prev - kStep; q > 0; q -= kStep) {
    const auto d = Disparity(ph.disparity, view.cx_px + 0.5 * q, view.cy_px);
    if (!d) return std::nullopt;  // the axis may be behind an unknown surface here
    // Part of the cell nearer than the axis point across a discontinuity: which surface is hit is unknown.
    if (d->hi >= q && d->hi - d->lo > kMaxCellStepPx) return std::nullopt;
    const double g = d->value - q;
    if (g >= 0) {
      if (!g_prev) return std::nullopt;  // no free-space sample just before the crossing
      const double qs = q_prev + (q - q_prev) * (*g_prev / (*g_prev - g));
      return Eigen::Vector3d(0, 0, ph.focal_px * ph.baseline_m / qs);
    }
    g_prev = g;
    q_prev = q;
  }
  return std::nullopt;
}

cv::Matx33d DepthPhotoHomography(const DepthPhotoView& view, const CameraIntrinsics& k,
                                 const Eigen::Matrix3d& rotation, int level) {
  const double f = view.photo->focal_px, s = std::ldexp(1.0, -level);
  const cv::Matx33d kp(s * f, 0, s * view.cx_px, 0, s * f, s * view.cy_px, 0, 0, 1);
  const cv::Matx33d kinv(1 / k.focal_px, 0, -k.cx_px / k.focal_px, 0, 1 / k.focal_px, -k.cy_px / k.focal_px, 0, 0, 1);
  cv::Matx33d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = rotation(i, j);
  return kp * r * kinv;
}

int DepthPhotoLevel(const DepthPhoto& photo, const CameraIntrinsics& k) {
  const double ratio = photo.focal_px / k.focal_px;
  if (ratio <= 1.0) return 0;
  return std::min(int(photo.left_mips.size()) - 1, int(std::floor(std::log2(ratio) + 1e-9)));
}

Scene DrawRealDepthScene(const SceneSpec& base, std::shared_ptr<const DepthPhoto> photo, const RealDepthSpec& r,
                         std::mt19937_64& rng) {
  Scene sc = EmptyScene(base);
  const double cx0 = 0.5 * (photo->disparity.cols - 1), cy0 = 0.5 * (photo->disparity.rows - 1);
  DepthPhotoView view;
  view.photo = std::move(photo);
  std::uniform_real_distribution<double> ux(-r.window_x_px, r.window_x_px), uy(-r.window_y_px, r.window_y_px);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    view.cx_px = cx0 + ux(rng);
    view.cy_px = cy0 + uy(rng);
    const auto p = DepthPhotoGazePoint(view, HeadPose{});
    if (!p) continue;
    sc.target_distance_m = p->norm();
    sc.depth_photo = view;
    return sc;
  }
  throw std::runtime_error("real_depth '" + view.photo->name + "': no gaze with ground truth in 1000 draws");
}

}  // namespace verge
