// Real-camera path of the vergence component, tested with files: chessboard
// calibration recovers a known camera, undistortion, two video files read as
// pairs, and the synchronisation check rejecting pairs whose exposures differ.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "cameras/video_camera.h"

namespace verge {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("verge_video_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Views of a 9 x 6 (inner corners) board of 25 mm squares seen by a camera
// with focal length 600 px, rendered exactly (the board is planar: one
// homography per view).
std::vector<cv::Mat> ChessboardViews(const cv::Matx33d& K, cv::Size size) {
  const int px_per_square = 40, squares_x = 10, squares_y = 7, margin = 40;
  cv::Mat board(squares_y * px_per_square + 2 * margin, squares_x * px_per_square + 2 * margin, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < squares_y; ++y) {
    for (int x = 0; x < squares_x; ++x) {
      if ((x + y) % 2 == 0) {
        cv::rectangle(board, cv::Rect(margin + x * px_per_square, margin + y * px_per_square, px_per_square, px_per_square),
                      cv::Scalar(0), cv::FILLED);
      }
    }
  }
  const double m_per_px = 0.025 / px_per_square;
  // Board pixel -> board plane (metres), origin at the first inner corner.
  const cv::Matx33d P(m_per_px, 0, -(margin + px_per_square) * m_per_px, 0, m_per_px,
                      -(margin + px_per_square) * m_per_px, 0, 0, 1);
  std::vector<cv::Mat> views;
  const double angles[][3] = {{0, 0, 0}, {0.35, 0, 0}, {-0.35, 0.1, 0}, {0, 0.4, 0.1}, {0, -0.4, -0.1},
                              {0.25, 0.25, 0.2}, {-0.25, -0.3, 0.3}, {0.3, -0.2, -0.2}};
  for (const auto& a : angles) {
    cv::Mat R;
    cv::Rodrigues(cv::Vec3d(a[0], a[1], a[2]), R);
    const cv::Matx33d Rm(R);
    const cv::Vec3d t(-0.11, -0.06, 0.45);
    const cv::Matx33d H0(Rm(0, 0), Rm(0, 1), t[0], Rm(1, 0), Rm(1, 1), t[1], Rm(2, 0), Rm(2, 1), t[2]);
    const cv::Matx33d H = K * H0 * P;
    cv::Mat view;
    cv::warpPerspective(board, view, cv::Mat(H), size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(128));
    views.push_back(view);
  }
  return views;
}

TEST(CameraCalibration, ChessboardRecoversAKnownCamera) {
  const cv::Matx33d K(600, 0, 320, 0, 600, 240, 0, 0, 1);
  const auto views = ChessboardViews(K, {640, 480});
  std::vector<int> used;
  const CameraCalibration c = CalibrateChessboard(views, ChessboardOptions{}, &used);
  EXPECT_GE(used.size(), 6u);
  EXPECT_LT(c.rms_px, 0.5);
  EXPECT_NEAR(c.camera_matrix.at<double>(0, 0), 600.0, 12.0);
  EXPECT_NEAR(c.camera_matrix.at<double>(1, 1), 600.0, 12.0);
  EXPECT_NEAR(c.camera_matrix.at<double>(0, 2), 320.0, 10.0);
  EXPECT_NEAR(c.camera_matrix.at<double>(1, 2), 240.0, 10.0);

  const fs::path dir = TempDir("cal");
  const std::string file = (dir / "cal.yaml").string();
  SaveCalibration(file, c);
  const CameraCalibration back = LoadCameraCalibration(file);
  EXPECT_EQ(back.image_size, c.image_size);
  EXPECT_NEAR(back.camera_matrix.at<double>(0, 0), c.camera_matrix.at<double>(0, 0), 1e-6);
  // Undistortion with the recovered (near-zero) distortion barely changes a view.
  Undistorter u(back);
  cv::Mat diff;
  cv::absdiff(u.Apply(views[0]), views[0], diff);
  EXPECT_LT(cv::mean(diff(cv::Rect(100, 100, 440, 280)))[0], 8.0);
  EXPECT_THROW(u.Apply(cv::Mat(100, 100, CV_8UC1)), InputError);
  fs::remove_all(dir);
}

TEST(CameraCalibration, TooFewViewsAndBadFilesAreRefused) {
  std::vector<cv::Mat> blank(4, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  EXPECT_THROW(CalibrateChessboard(blank, ChessboardOptions{}), InputError);
  const fs::path dir = TempDir("bad");
  const std::string file = (dir / "bad.yaml").string();
  std::ofstream(file) << "image_size: [640, 480]\ncamera_matrix: [0, 0, 320, 0, 600, 240, 0, 0, 1]\ndist_coeffs: [0,0,0,0,0]\n";
  try {
    LoadCameraCalibration(file);
    FAIL() << "a zero focal length was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("focal"), std::string::npos);
  }
  fs::remove_all(dir);
}

// Writes `frames` textured frames (160 x 120) as an MJPEG AVI at `fps`.
std::string WriteVideo(const fs::path& dir, const std::string& name, double fps, int frames) {
  const std::string path = (dir / name).string();
  cv::VideoWriter w(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(160, 120), false);
  EXPECT_TRUE(w.isOpened());
  cv::RNG rng(7);
  for (int i = 0; i < frames; ++i) {
    cv::Mat f(120, 160, CV_8UC1);
    rng.fill(f, cv::RNG::UNIFORM, 30, 220);
    cv::GaussianBlur(f, f, cv::Size(5, 5), 1.5);
    w.write(f);
  }
  return path;
}

TEST(VideoStereoCamera, ReadsSynchronisedFilesAsPairs) {
  const fs::path dir = TempDir("sync");
  VideoCameraConfig c;
  c.left = WriteVideo(dir, "left.avi", 30, 12);
  c.right = WriteVideo(dir, "right.avi", 30, 12);
  c.rate_hz = 200;
  auto loop = EventLoop::MakeReal(1.0);
  const double t0 = loop->Now();
  VideoStereoCamera camera(*loop, c);
  auto pair = camera.WaitForPairExposedAfter(t0, t0 + 5.0);
  ASSERT_TRUE(pair.has_value());
  EXPECT_GE(pair->exposure_s, t0);
  EXPECT_EQ(pair->left.size(), cv::Size(512, 480));
  EXPECT_EQ(pair->left.type(), CV_8UC1);
  EXPECT_EQ(pair->right.size(), cv::Size(512, 480));
  loop->RunUntil([&] { return camera.finished(); }, loop->Now() + 5.0);
  EXPECT_TRUE(camera.finished());
  EXPECT_EQ(camera.pushed(), 12u);
  EXPECT_EQ(camera.rejected_unsynchronised(), 0u);
  // After the files ended no newer pair comes: a frame timeout, bounded.
  EXPECT_FALSE(camera.WaitForPairExposedAfter(loop->Now() + 0.01, loop->Now() + 0.2).has_value());
  fs::remove_all(dir);
}

TEST(VideoStereoCamera, UnsynchronisedExposuresAreRejected) {
  const fs::path dir = TempDir("unsync");
  VideoCameraConfig c;
  c.left = WriteVideo(dir, "left.avi", 30, 12);
  c.right = WriteVideo(dir, "right.avi", 15, 12);  // frame i at i/15 s against i/30 s
  c.rate_hz = 200;
  c.sync_tolerance_s = 0.005;
  auto loop = EventLoop::MakeReal(1.0);
  VideoStereoCamera camera(*loop, c);
  loop->RunUntil([&] { return camera.finished(); }, loop->Now() + 5.0);
  EXPECT_TRUE(camera.finished());
  EXPECT_LE(camera.pushed(), 1u);  // only the first pair (both at 0 s) is synchronised
  EXPECT_GE(camera.rejected_unsynchronised(), 10u);
  fs::remove_all(dir);
}

TEST(VideoStereoCamera, MissingSourceIsNamed) {
  auto loop = EventLoop::MakeReal(1.0);
  VideoCameraConfig c;
  c.left = "/nonexistent/left.avi";
  c.right = "/nonexistent/right.avi";
  try {
    VideoStereoCamera camera(*loop, c);
    FAIL() << "opened a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/left.avi"), std::string::npos);
  }
}

}  // namespace
}  // namespace verge
