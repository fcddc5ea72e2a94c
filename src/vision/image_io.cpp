#include "vision/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/error.h"

namespace verge {

cv::Mat ReadGrayImage(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "no such file");
  if (fs::is_directory(status)) throw InputError(path, "is a folder, not an image file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened for reading");
  const std::vector<uchar> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw InputError(path, "is empty");
  cv::Mat img;
  try {
    img = cv::imdecode(bytes, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) throw InputError(path, "cannot be decoded as an image");
  if (img.channels() == 4) cv::cvtColor(img, img, cv::COLOR_BGRA2GRAY);
  else if (img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
  else if (img.channels() != 1) throw InputError(path, "has " + std::to_string(img.channels()) + " channels");
  if (img.depth() != CV_8U) {
    double lo, hi;
    cv::minMaxLoc(img, &lo, &hi);
    const double scale = img.depth() == CV_16U ? 255.0 / 65535.0 : (hi > lo ? 255.0 / (hi - lo) : 1.0);
    const double shift = img.depth() == CV_16U ? 0.0 : -lo * scale;
    img.convertTo(img, CV_8U, scale, shift);
  }
  return img;
}

}  // namespace verge

namespace verge {

cv::Mat FitInsideFrame(const cv::Mat& image, cv::Size frame, double* scale) {
  const double s = std::min({1.0, double(frame.width) / image.cols, double(frame.height) / image.rows});
  if (scale) *scale = s;
  if (s >= 1.0) return image;
  const cv::Size size(std::max(1, static_cast<int>(std::lround(image.cols * s))),
                      std::max(1, static_cast<int>(std::lround(image.rows * s))));
  cv::Mat out;
  cv::resize(image, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace verge
