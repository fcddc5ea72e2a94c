// Cameras whose pairs arrive from another thread: frames pushed by a DDS
// reader (sim_head's StereoFrame topic, components/vergence_component/
// dds_camera.h) or by a capture thread over two cv::VideoCapture (real
// cameras, video files, image sequences or GStreamer pipelines), with the
// intrinsic calibration (OpenCV's chessboard calibration, `verge camera
// calibrate`), undistortion and a check that the two exposures of a pair are
// synchronised within a tolerance.
#pragma once

#include <opencv2/core.hpp>

#include <atomic>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/event_loop.h"
#include "head/stereo_camera.h"

namespace verge {

// A StereoCamera fed by Push() from any thread; the pairs' times are on the
// loop's clock. It keeps the last `keep` pairs; WaitForPairExposedAfter()
// drives the loop until one exposed at or after t_s has arrived (Push()
// wakes the loop) or the deadline passes (a frame timeout).
class PushedStereoCamera : public StereoCamera {
 public:
  explicit PushedStereoCamera(EventLoop& loop, size_t keep = 4);
  // Thread-safe. The pair's Mats must not be written after the push.
  void Push(StereoPair pair);
  std::optional<StereoPair> WaitForPairExposedAfter(double t_s, double deadline_s) override;
  // The newest pair, if any (thread-safe).
  std::optional<StereoPair> Latest() const;
  uint64_t pushed() const { return pushed_.load(); }
  // The sequence number of the pair exposed at `exposure_s` (0 if forgotten).
  uint64_t SequenceOf(double exposure_s) const;

 private:
  std::optional<StereoPair> FindExposedAfter(double t_s) const;

  EventLoop& loop_;
  size_t keep_;
  mutable std::mutex mutex_;
  std::deque<StereoPair> pairs_;  // oldest first
  std::atomic<uint64_t> pushed_{0};
};

// Intrinsic calibration of one camera (pinhole + OpenCV's 5-coefficient
// distortion model), as `verge camera calibrate` writes it (YAML).
struct CameraCalibration {
  cv::Size image_size;
  cv::Mat camera_matrix;  // 3 x 3, CV_64F
  cv::Mat dist_coeffs;    // 1 x 5, CV_64F: k1 k2 p1 p2 k3
  double rms_px = 0.0;    // reprojection error of the calibration
  int views = 0;
};

struct ChessboardOptions {
  cv::Size inner_corners{9, 6};  // inner corners per row and column
  double square_m = 0.025;
};

// Finds the chessboard in every image and calibrates. Throws InputError
// naming the offending image (unreadable) or the set (fewer than 3 views
// with the board found).
CameraCalibration CalibrateChessboard(const std::vector<std::string>& image_files, const ChessboardOptions& options,
                                      std::vector<std::string>* used_files = nullptr);
CameraCalibration CalibrateChessboard(const std::vector<cv::Mat>& images, const ChessboardOptions& options,
                                      std::vector<int>* used_views = nullptr);
void SaveCalibration(const std::string& path, const CameraCalibration& calibration);
// Throws InputError naming `path` and the key when the file is missing or bad.
CameraCalibration LoadCameraCalibration(const std::string& path);

// Removes lens distortion with a precomputed map (cv::initUndistortRectifyMap).
class Undistorter {
 public:
  explicit Undistorter(const CameraCalibration& calibration);
  // `grey` must have the calibration's size (else InputError).
  cv::Mat Apply(const cv::Mat& grey) const;

 private:
  cv::Size size_;
  cv::Mat map1_, map2_;
};

struct VideoCameraConfig {
  // Each source: a device number ("0"), a file or image sequence pattern
  // ("left_%03d.png"), or a GStreamer pipeline (contains '!').
  std::string left, right;
  std::string calibration_left, calibration_right;  // "" = no undistortion
  double sync_tolerance_s = 0.005;  // |left - right| exposure time; more: the pair is rejected
  double rate_hz = 30.0;            // pacing for files (devices pace themselves)
  bool loop_files = false;          // start a file again at its end
  cv::Size output_size{512, 480};   // pairs are resized to it (the matcher's frame size)
};

// Two cv::VideoCapture read by a capture thread: grab() both (so that the
// exposures are as close as the sources allow), then retrieve(), grey,
// undistort, resize, push. A capture's own timestamp (CAP_PROP_POS_MSEC) is
// the exposure time when it reports one; else the grab time.
class VideoStereoCamera final : public PushedStereoCamera {
 public:
  // Throws InputError naming the source that cannot be opened.
  VideoStereoCamera(EventLoop& loop, VideoCameraConfig config);
  ~VideoStereoCamera() override;
  uint64_t rejected_unsynchronised() const { return unsynchronised_.load(); }
  uint64_t rejected_unreadable() const { return unreadable_.load(); }
  bool finished() const { return finished_.load(); }  // a file source ended
  struct Source;  // one opened capture (video_camera.cpp)
  bool Retrieve(Source& source, cv::Mat& out) const;

 private:
  void CaptureLoop();

  EventLoop& clock_loop_;
  VideoCameraConfig config_;
  std::unique_ptr<Source> left_, right_;
  std::atomic<bool> stop_{false}, finished_{false};
  std::atomic<uint64_t> unsynchronised_{0}, unreadable_{0};
  std::thread thread_;
};

}  // namespace verge
