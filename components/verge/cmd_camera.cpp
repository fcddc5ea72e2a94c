// `verge camera calibrate`: intrinsic calibration of one camera from
// chessboard images (OpenCV's findChessboardCorners + calibrateCamera); the
// vergence component undistorts real cameras with the file it writes
// (camera.video.calibration_left/right). `verge camera check`: reads pairs
// from two sources and reports how many pass the synchronisation check.
#include <filesystem>
#include <iostream>

#include "cli.h"
#include "common/error.h"
#include "common/event_loop.h"
#include "cameras/video_camera.h"

namespace verge::cli {
namespace {

struct CalibrateArgs {
  std::vector<std::string> images;
  std::string board = "9x6";
  double square_m = 0.025;
  std::string out = "out/camera/calibration.yaml";
};

cv::Size ParseBoard(const std::string& s) {
  const auto x = s.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(s);
    const int w = std::stoi(s.substr(0, x)), h = std::stoi(s.substr(x + 1));
    if (w < 2 || h < 2 || w > 64 || h > 64) throw std::invalid_argument(s);
    return {w, h};
  } catch (const std::exception&) {
    throw InputError("--board", "must be COLSxROWS inner corners, each 2..64, got '" + s + "'");
  }
}

void RunCalibrate(const CalibrateArgs& a) {
  std::vector<std::string> files;
  for (const auto& p : a.images) {
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".pgm") files.push_back(e.path().string());
      }
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("--images", "no image files given");
  ChessboardOptions o;
  o.inner_corners = ParseBoard(a.board);
  o.square_m = a.square_m;
  std::vector<std::string> used;
  const CameraCalibration c = CalibrateChessboard(files, o, &used);
  if (auto dir = std::filesystem::path(a.out).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
  SaveCalibration(a.out, c);
  std::cout << "calibrated from " << used.size() << " of " << files.size() << " images: fx=" << c.camera_matrix.at<double>(0, 0)
            << " fy=" << c.camera_matrix.at<double>(1, 1) << " cx=" << c.camera_matrix.at<double>(0, 2)
            << " cy=" << c.camera_matrix.at<double>(1, 2) << " rms=" << c.rms_px << " px -> " << a.out << "\n";
}

struct CheckArgs {
  VideoCameraConfig video;
  int pairs = 30;
  double timeout_s = 10.0;
};

void RunCheck(const CheckArgs& a) {
  if (a.pairs < 1 || a.pairs > 100000) throw InputError("--pairs", "must be in 1..100000");
  auto loop = EventLoop::MakeReal(1.0);
  VideoStereoCamera camera(*loop, a.video);
  loop->RunUntil([&] { return camera.pushed() >= static_cast<uint64_t>(a.pairs) || camera.finished(); },
                 loop->Now() + a.timeout_s);
  std::cout << "pairs accepted " << camera.pushed() << ", rejected as unsynchronised " << camera.rejected_unsynchronised()
            << " (tolerance " << a.video.sync_tolerance_s << " s), unreadable " << camera.rejected_unreadable() << "\n";
  if (camera.pushed() == 0) throw std::runtime_error("no synchronised pair");
}

Registrar reg("camera", [](CLI::App& app) {
  auto* cam = app.add_subcommand("camera", "Real cameras: intrinsic calibration and synchronisation check");
  cam->require_subcommand(1);
  auto a = std::make_shared<CalibrateArgs>();
  auto* cal = cam->add_subcommand("calibrate", "Calibrate one camera from chessboard images (OpenCV)");
  cal->add_option("--images", a->images, "image files or folders")->required();
  cal->add_option("--board", a->board, "inner corners COLSxROWS")->capture_default_str();
  cal->add_option("--square", a->square_m, "square size in metres")->capture_default_str()->check(CLI::PositiveNumber);
  cal->add_option("--out", a->out, "calibration YAML")->capture_default_str();
  cal->callback([a] { RunCalibrate(*a); });
  auto c = std::make_shared<CheckArgs>();
  auto* chk = cam->add_subcommand("check", "Read pairs from two sources and apply the synchronisation check");
  chk->add_option("--left", c->video.left, "device number, file, image sequence or GStreamer pipeline")->required();
  chk->add_option("--right", c->video.right, "as --left")->required();
  chk->add_option("--calibration-left", c->video.calibration_left, "calibration YAML of the left camera");
  chk->add_option("--calibration-right", c->video.calibration_right, "calibration YAML of the right camera");
  chk->add_option("--sync-tolerance", c->video.sync_tolerance_s, "seconds")->capture_default_str();
  chk->add_option("--pairs", c->pairs, "pairs to read")->capture_default_str();
  chk->add_option("--timeout", c->timeout_s, "seconds")->capture_default_str();
  chk->callback([c] { RunCheck(*c); });
});

}  // namespace
}  // namespace verge::cli
