#include "cameras/video_camera.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/log.h"
#include "common/yaml_util.h"

namespace verge {

// ---------------------------------------------------------------- pushed pairs

PushedStereoCamera::PushedStereoCamera(EventLoop& loop, size_t keep) : loop_(loop), keep_(std::max<size_t>(1, keep)) {}

void PushedStereoCamera::Push(StereoPair pair) {
  {
    std::lock_guard lock(mutex_);
    pairs_.push_back(std::move(pair));
    while (pairs_.size() > keep_) pairs_.pop_front();
  }
  ++pushed_;
  loop_.Post([] {});  // wakes a WaitForPairExposedAfter() in progress
}

std::optional<StereoPair> PushedStereoCamera::FindExposedAfter(double t_s) const {
  std::lock_guard lock(mutex_);
  for (const StereoPair& p : pairs_) {
    if (p.exposure_s >= t_s) return p;
  }
  return std::nullopt;
}

std::optional<StereoPair> PushedStereoCamera::WaitForPairExposedAfter(double t_s, double deadline_s) {
  std::optional<StereoPair> found = FindExposedAfter(t_s);
  if (found) return found;
  loop_.RunUntil([&] { return (found = FindExposedAfter(t_s)).has_value(); }, deadline_s);
  return found;
}

std::optional<StereoPair> PushedStereoCamera::Latest() const {
  std::lock_guard lock(mutex_);
  if (pairs_.empty()) return std::nullopt;
  return pairs_.back();
}

uint64_t PushedStereoCamera::SequenceOf(double exposure_s) const {
  std::lock_guard lock(mutex_);
  for (const StereoPair& p : pairs_) {
    if (p.exposure_s == exposure_s) return p.sequence;
  }
  return 0;
}

// ---------------------------------------------------------------- calibration

CameraCalibration CalibrateChessboard(const std::vector<cv::Mat>& images, const ChessboardOptions& options,
                                      std::vector<int>* used_views) {
  if (options.inner_corners.width < 2 || options.inner_corners.height < 2) {
    throw InputError("chessboard", "needs at least 2 x 2 inner corners");
  }
  if (!(options.square_m > 0) || !std::isfinite(options.square_m)) throw InputError("chessboard", "square size must be > 0");
  std::vector<cv::Point3f> board;
  for (int y = 0; y < options.inner_corners.height; ++y) {
    for (int x = 0; x < options.inner_corners.width; ++x) {
      board.emplace_back(static_cast<float>(x * options.square_m), static_cast<float>(y * options.square_m), 0.f);
    }
  }
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  for (size_t i = 0; i < images.size(); ++i) {
    cv::Mat grey = images[i];
    if (grey.channels() == 3) cv::cvtColor(grey, grey, cv::COLOR_BGR2GRAY);
    if (size.area() == 0) size = grey.size();
    if (grey.size() != size) {
      throw InputError("view " + std::to_string(i), "size differs from the first view's");
    }
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(grey, options.inner_corners, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      continue;
    }
    cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    image_points.push_back(corners);
    object_points.push_back(board);
    if (used_views) used_views->push_back(static_cast<int>(i));
  }
  if (image_points.size() < 3) {
    throw InputError("chessboard images", "the board was found in " + std::to_string(image_points.size()) +
                                              " of " + std::to_string(images.size()) + " views; at least 3 needed");
  }
  CameraCalibration c;
  c.image_size = size;
  std::vector<cv::Mat> rvecs, tvecs;
  c.rms_px = cv::calibrateCamera(object_points, image_points, size, c.camera_matrix, c.dist_coeffs, rvecs, tvecs);
  c.camera_matrix.convertTo(c.camera_matrix, CV_64F);
  c.dist_coeffs = c.dist_coeffs.reshape(1, 1);
  c.dist_coeffs.convertTo(c.dist_coeffs, CV_64F);
  c.views = static_cast<int>(image_points.size());
  return c;
}

CameraCalibration CalibrateChessboard(const std::vector<std::string>& image_files, const ChessboardOptions& options,
                                      std::vector<std::string>* used_files) {
  std::vector<cv::Mat> images;
  for (const auto& f : image_files) {
    cv::Mat m = cv::imread(f, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw InputError(f, "cannot be read as an image");
    images.push_back(m);
  }
  std::vector<int> used;
  CameraCalibration c = CalibrateChessboard(images, options, &used);
  if (used_files) {
    for (int i : used) used_files->push_back(image_files[static_cast<size_t>(i)]);
  }
  return c;
}

void SaveCalibration(const std::string& path, const CameraCalibration& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "image_size" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.image_size.width
      << c.image_size.height << YAML::EndSeq;
  out << YAML::Key << "camera_matrix" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 9; ++i) out << c.camera_matrix.at<double>(i / 3, i % 3);
  out << YAML::EndSeq;
  out << YAML::Key << "dist_coeffs" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < c.dist_coeffs.cols; ++i) out << c.dist_coeffs.at<double>(0, i);
  out << YAML::EndSeq;
  out << YAML::Key << "rms_px" << YAML::Value << c.rms_px;
  out << YAML::Key << "views" << YAML::Value << c.views;
  out << YAML::EndMap;
  WriteFileAtomic(path, std::string("# intrinsic calibration (verge camera calibrate)\n") + out.c_str() + "\n");
}

CameraCalibration LoadCameraCalibration(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  RejectUnknownKeys(root, {"image_size", "camera_matrix", "dist_coeffs", "rms_px", "views"}, path);
  auto numbers = [&](const char* key, size_t lo, size_t hi) {
    const YAML::Node n = root[key];
    if (!n || !n.IsSequence() || n.size() < lo || n.size() > hi) {
      throw InputError(path, std::string("'") + key + "' must be a list of " + std::to_string(lo) +
                                 (lo == hi ? "" : ".." + std::to_string(hi)) + " numbers");
    }
    std::vector<double> v;
    for (const auto& x : n) {
      double d = 0;
      try {
        d = x.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(path, std::string("'") + key + "' holds a value that is not a number");
      }
      if (!std::isfinite(d)) throw InputError(path, std::string("'") + key + "' holds a non-finite number");
      v.push_back(d);
    }
    return v;
  };
  CameraCalibration c;
  const auto size = numbers("image_size", 2, 2);
  if (size[0] < 16 || size[1] < 16 || size[0] > 16384 || size[1] > 16384) {
    throw InputError(path, "image_size must be in 16..16384");
  }
  c.image_size = cv::Size(static_cast<int>(size[0]), static_cast<int>(size[1]));
  const auto k = numbers("camera_matrix", 9, 9);
  if (!(k[0] > 0 && k[4] > 0)) throw InputError(path, "camera_matrix: focal lengths must be > 0");
  c.camera_matrix = cv::Mat(3, 3, CV_64F);
  for (int i = 0; i < 9; ++i) c.camera_matrix.at<double>(i / 3, i % 3) = k[static_cast<size_t>(i)];
  const auto d = numbers("dist_coeffs", 4, 14);
  c.dist_coeffs = cv::Mat(1, static_cast<int>(d.size()), CV_64F);
  for (size_t i = 0; i < d.size(); ++i) c.dist_coeffs.at<double>(0, static_cast<int>(i)) = d[i];
  c.rms_px = YamlGet<double>(root, "rms_px", path, 0.0);
  c.views = YamlGet<int>(root, "views", path, 0);
  return c;
}

Undistorter::Undistorter(const CameraCalibration& c) : size_(c.image_size) {
  cv::initUndistortRectifyMap(c.camera_matrix, c.dist_coeffs, cv::Mat(), c.camera_matrix, size_, CV_16SC2, map1_, map2_);
}

cv::Mat Undistorter::Apply(const cv::Mat& grey) const {
  if (grey.size() != size_) {
    throw InputError("frame", "size " + std::to_string(grey.cols) + " x " + std::to_string(grey.rows) +
                                  " differs from the calibration's " + std::to_string(size_.width) + " x " +
                                  std::to_string(size_.height));
  }
  cv::Mat out;
  cv::remap(grey, out, map1_, map2_, cv::INTER_LINEAR);
  return out;
}

// ---------------------------------------------------------------- video sources

struct VideoStereoCamera::Source {
  std::string spec;
  bool is_file = false;
  cv::VideoCapture cap;
  std::optional<Undistorter> undistort;
};

namespace {

std::unique_ptr<VideoStereoCamera::Source> OpenSource(const std::string& spec, const std::string& calibration,
                                                      const std::string& which);

}  // namespace

VideoStereoCamera::VideoStereoCamera(EventLoop& loop, VideoCameraConfig config)
    : PushedStereoCamera(loop), clock_loop_(loop), config_(std::move(config)) {
  if (!(config_.sync_tolerance_s >= 0) || !std::isfinite(config_.sync_tolerance_s)) {
    throw InputError("camera.video.sync_tolerance_s", "must be a finite number >= 0");
  }
  if (!(config_.rate_hz > 0 && config_.rate_hz <= 1000)) throw InputError("camera.video.rate_hz", "must be in (0, 1000]");
  left_ = OpenSource(config_.left, config_.calibration_left, "left");
  right_ = OpenSource(config_.right, config_.calibration_right, "right");
  thread_ = std::thread([this] { CaptureLoop(); });
}

VideoStereoCamera::~VideoStereoCamera() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

namespace {

std::unique_ptr<VideoStereoCamera::Source> OpenSource(const std::string& spec, const std::string& calibration,
                                                      const std::string& which) {
  auto s = std::make_unique<VideoStereoCamera::Source>();
  s->spec = spec;
  const std::string input = "camera." + which + " '" + spec + "'";
  if (spec.empty()) throw InputError("camera." + which, "no source given");
  const bool device = std::all_of(spec.begin(), spec.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (device) {
    s->cap.open(std::stoi(spec));
  } else if (spec.find('!') != std::string::npos) {
    s->cap.open(spec, cv::CAP_GSTREAMER);
  } else {
    s->is_file = true;
    s->cap.open(spec);
  }
  if (!s->cap.isOpened()) throw InputError(input, "cannot be opened as a device, file or GStreamer pipeline");
  if (!calibration.empty()) s->undistort.emplace(LoadCameraCalibration(calibration));
  return s;
}

}  // namespace

// The grabbed frame of `source` as 8-bit grey, undistorted and at the
// output size; false when it cannot be retrieved or undistorted.
bool VideoStereoCamera::Retrieve(Source& source, cv::Mat& out) const {
  cv::Mat raw;
  if (!source.cap.retrieve(raw) || raw.empty()) return false;
  cv::Mat grey;
  if (raw.channels() == 3) {
    cv::cvtColor(raw, grey, cv::COLOR_BGR2GRAY);
  } else if (raw.channels() == 4) {
    cv::cvtColor(raw, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = raw;
  }
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  try {
    if (source.undistort) grey = source.undistort->Apply(grey);
  } catch (const InputError& e) {
    log::Get("camera")->warn("camera frame not undistorted: {}", e.what());
    return false;
  }
  if (grey.size() != config_.output_size) cv::resize(grey, grey, config_.output_size, 0, 0, cv::INTER_AREA);
  out = grey.clone();
  return true;
}

void VideoStereoCamera::CaptureLoop() {
  static auto log = log::Get("camera");
  using WallClock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(1.0 / config_.rate_hz));
  auto next = WallClock::now();
  uint64_t sequence = 0;
  int consecutive_failures = 0;
  while (!stop_) {
    const bool files = left_->is_file || right_->is_file;
    if (files) {
      std::this_thread::sleep_until(next);
      next += period;
    }
    const bool grabbed_l = left_->cap.grab();
    const bool grabbed_r = right_->cap.grab();
    const double grab_s = clock_loop_.Now();
    if (!grabbed_l || !grabbed_r) {
      if (files && config_.loop_files) {
        left_->cap.set(cv::CAP_PROP_POS_FRAMES, 0);
        right_->cap.set(cv::CAP_PROP_POS_FRAMES, 0);
        continue;
      }
      if (files) {
        finished_ = true;
        clock_loop_.Post([] {});  // wakes a loop waiting for the end
        log->info("camera source ended left='{}' right='{}' pairs={}", left_->spec, right_->spec, sequence);
        return;
      }
      ++unreadable_;
      if (++consecutive_failures % 100 == 1) log->warn("camera grab failed count={}", unreadable_.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    consecutive_failures = 0;
    // The exposures' own times when the sources report them (files: position
    // in the stream; V4L2: the buffer timestamp), else the grab time.
    const double ts_l = left_->cap.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
    const double ts_r = right_->cap.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
    if (ts_l >= 0 && ts_r >= 0 && std::abs(ts_l - ts_r) > config_.sync_tolerance_s) {
      const uint64_t n = ++unsynchronised_;
      if (n <= 10 || n % 1000 == 0) {
        log->warn("unsynchronised pair rejected left_s={:.4f} right_s={:.4f} tolerance_s={} rejected={}", ts_l, ts_r,
                  config_.sync_tolerance_s, n);
      }
      continue;
    }
    cv::Mat images[2];
    const bool ok = Retrieve(*left_, images[0]) && Retrieve(*right_, images[1]);
    if (!ok) {
      ++unreadable_;
      continue;
    }
    StereoPair pair;
    pair.left = images[0];
    pair.right = images[1];
    pair.exposure_s = grab_s;
    pair.ready_s = clock_loop_.Now();
    pair.sequence = ++sequence;
    Push(std::move(pair));
  }
}

}  // namespace verge
