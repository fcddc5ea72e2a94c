// The two image operations both foveal representations share (fovea.cpp):
// one pyramid step and the sampled Gaussian-derivative kernels.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace verge {

// Kernels are cut at 2.5 sigma (the Gaussian envelope there is 4 % of its peak).
inline constexpr double kKernelRadiusSigmas = 2.5;

// Sampled, scale-normalised Gaussian-derivative kernel k(t - phase),
// t = -radius..radius, of order 0..3, such that correlating with it gives the
// order-th derivative of the Gaussian-smoothed signal times sigma^order. The
// order-0 kernel sums to 1; higher orders have zero moments below their
// order (no response to offsets, ramps, ...), corrected on the sampled grid.
std::vector<float> GaussianDerivativeKernel(int order, double sigma, int radius, double phase);

// One pyramid step: each output pixel (CV_32F, floor(size / 2)) is the mean
// of a 2 x 2 block of `src` (CV_8U or CV_32F). Returns dst.
cv::Mat HalveImage(const cv::Mat& src, cv::Mat& dst);

}  // namespace verge
