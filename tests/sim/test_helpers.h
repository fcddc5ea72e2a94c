// Small scenes built in code for the simulator's tests.
#pragma once

#include <opencv2/imgproc.hpp>

#include "sim/scene.h"

namespace verge::test {

// A padded mip pyramid of one texture (what Instantiate builds).
inline std::vector<cv::Mat> Mips(const cv::Mat& tex) {
  std::vector<cv::Mat> mips;
  cv::Mat level = tex;
  for (;;) {
    cv::Mat padded;
    cv::copyMakeBorder(level, padded, 0, 1, 0, 1, cv::BORDER_REPLICATE);
    mips.push_back(padded);
    if (level.cols < 32 || mips.size() >= 8) break;
    cv::Mat next;
    cv::pyrDown(level, next);
    level = next;
  }
  return mips;
}

// A fronto-parallel plane facing the head.
inline Plane MakePlane(const std::string& name, const Eigen::Vector3d& centre_m, double size_m, const cv::Mat& tex) {
  Plane p;
  p.name = name;
  p.centre_m = centre_m;
  p.width_m = p.height_m = size_m;
  p.mips = Mips(tex);
  return p;
}

}  // namespace verge::test
