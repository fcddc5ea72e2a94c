// Synthetic symmetric-shift stereo pairs for the vision tests: a larger
// texture cropped twice, the left view shifted right by `shift_px` and the
// right view shifted left by it (bilinear interpolation for sub-pixel shifts),
// so a feature at the texture centre lands at x = cx + s in the left image and
// x = cx - s in the right one: the true p_px is s (stereo_match.h).
#pragma once

#include <opencv2/imgproc.hpp>

#include <utility>

namespace verge::test {

inline std::pair<cv::Mat, cv::Mat> SymmetricPair(const cv::Mat& texture, cv::Size size, double shift_px) {
  const double mx = (texture.cols - size.width) / 2.0;
  const double my = (texture.rows - size.height) / 2.0;
  auto crop = [&](double s) {
    const cv::Matx23d m(1, 0, mx - s, 0, 1, my);  // dst(x, y) = texture(x + mx - s, y + my)
    cv::Mat out;
    cv::warpAffine(texture, out, m, size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
    return out;
  };
  return {crop(shift_px), crop(-shift_px)};
}

}  // namespace verge::test
