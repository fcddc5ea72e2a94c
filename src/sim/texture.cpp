#include "sim/texture.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <random>

namespace verge {

cv::Mat MakeNaturalTexture(cv::Size size, uint64_t seed, double beta, double sd) {
  // Shape white noise in the Fourier domain: amplitude ~ f^(-beta/2).
  const int w = cv::getOptimalDFTSize(size.width), h = cv::getOptimalDFTSize(size.height);
  cv::Mat noise(h, w, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat spec;
  cv::dft(noise, spec, cv::DFT_COMPLEX_OUTPUT);
  for (int y = 0; y < h; ++y) {
    const double fy = (y <= h / 2 ? y : y - h) / double(h);
    auto* row = spec.ptr<cv::Vec2f>(y);
    for (int x = 0; x < w; ++x) {
      const double fx = (x <= w / 2 ? x : x - w) / double(w);
      const double f = std::sqrt(fx * fx + fy * fy);
      const float gain = f > 0 ? static_cast<float>(std::pow(f, -beta / 2.0)) : 0.0f;
      row[x] *= gain;
    }
  }
  cv::Mat img;
  cv::dft(spec, img, cv::DFT_INVERSE | cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
  img = img(cv::Rect(0, 0, size.width, size.height)).clone();
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  cv::Mat out;
  img.convertTo(out, CV_8U, sd / std::max(stddev[0], 1e-9), 128.0 - mean[0] * sd / std::max(stddev[0], 1e-9));
  return out;
}

cv::Mat MakePeriodicTexture(cv::Size size, double period_px, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double phase = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
  cv::Mat out(size, CV_8U);
  for (int y = 0; y < size.height; ++y) {
    auto* row = out.ptr<uint8_t>(y);
    const double vmod = 0.15 * std::sin(2 * M_PI * y / (3.7 * period_px));
    for (int x = 0; x < size.width; ++x) {
      const double v = std::sin(2 * M_PI * x / period_px + phase) * (0.85 + vmod);
      row[x] = cv::saturate_cast<uint8_t>(128 + 90 * v);
    }
  }
  return out;
}

cv::Mat ReduceContrast(const cv::Mat& texture, double contrast) {
  const double mean = cv::mean(texture)[0];
  cv::Mat out;
  texture.convertTo(out, CV_8U, contrast, mean * (1.0 - contrast));
  return out;
}

}  // namespace verge
