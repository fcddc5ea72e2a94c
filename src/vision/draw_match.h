// A picture of one symmetric match (for `verge match --draw`): both images
// side by side with the foveal cells of every level, the best (green) and
// second-best (orange) column pairs, the refined offset p_px (a line), and the
// coarse NCC score curve over the columns underneath.
#pragma once

#include <opencv2/core.hpp>

#include "vision/stereo_match.h"

namespace verge {

// `left`, `right`: the CV_8UC1 images that were matched with `layout`.
// Returns a CV_8UC3 picture, each image drawn `zoom` times enlarged.
cv::Mat DrawMatch(const cv::Mat& left, const cv::Mat& right, const FoveaLayout& layout, const MatchResult& result,
                  const MatchTrace& trace, int zoom = 2);

// The fixed matcher's picture: on both images every cell of the fixed
// representation, the cells that feed column pair `column` (left column
// +column, right column -column) filled, row 0's numbered in vector order
// (both left to right), the column strips; the score curve underneath.
cv::Mat DrawFixedMatch(const cv::Mat& left, const cv::Mat& right, const FixedFoveaLayout& layout,
                       const MatchResult& result, const MatchTrace& trace, int column, int zoom = 1);

}  // namespace verge
