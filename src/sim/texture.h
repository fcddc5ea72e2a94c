// Procedural textures for scenes and tests (no downloads needed):
// natural-statistics 1/f noise, periodic (self-similar) patterns, and
// contrast reduction for poorly textured scenes (paper section 4's noise classes).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace verge {

// Grey CV_8UC1 noise whose amplitude spectrum falls as 1/f^(beta/2)... precisely:
// power spectrum ~ 1/f^beta (beta = 2 is the natural-image statistic).
// Mean 128, contrast: standard deviation `sd` grey levels (clipped to 0..255).
cv::Mat MakeNaturalTexture(cv::Size size, uint64_t seed, double beta = 2.0, double sd = 45.0);

// A self-similar texture: a vertical-stripe pattern of `period_px` (plus a weak
// horizontal modulation so rows differ), which makes column matches ambiguous.
cv::Mat MakePeriodicTexture(cv::Size size, double period_px, uint64_t seed);

// Scales the contrast around the mean: out = mean + contrast * (in - mean).
cv::Mat ReduceContrast(const cv::Mat& texture, double contrast);

}  // namespace verge
