// Reading stereo images from files, with errors that name the file.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace verge {

// Reads any image file OpenCV decodes and returns it as CV_8UC1 (colour is
// converted with the usual luma weights; 16-bit images are scaled to 8 bits).
// Throws InputError(path, ...) when the file is missing, unreadable, empty or
// not an image.
cv::Mat ReadGrayImage(const std::string& path);

}  // namespace verge

namespace verge {

// The paper's frame size (section 2): 512 x 480 pixels.
inline const cv::Size kPaperFrame(512, 480);

// `verge match`'s size rule: an image larger than `frame` in either direction
// is scaled down (INTER_AREA, aspect ratio kept) to fit inside it; a smaller or
// equal one is returned as is. `*scale` receives the factor applied (<= 1).
cv::Mat FitInsideFrame(const cv::Mat& image, cv::Size frame, double* scale);

}  // namespace verge
