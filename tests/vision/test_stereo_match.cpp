#include "vision/stereo_match.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sim/texture.h"
#include "vision/synthetic_pair.h"

namespace verge {
namespace {

const cv::Size kFrame(512, 480);

TEST(FovealMatcher, NaturalTextureAcrossTheSearchRange) {
  FovealMatcher matcher;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> shift(-64.0, 64.0);
  int col_ok = 0, px_ok = 0, n = 0;
  double worst = 0;
  for (int i = 0; i < 240; ++i) {
    const double s = shift(rng);
    const cv::Mat tex = MakeNaturalTexture({kFrame.width + 200, kFrame.height + 40}, 1000 + i);
    auto [l, r] = test::SymmetricPair(tex, kFrame, s);
    const MatchResult m = matcher.Match(l, r);
    ++n;
    const int true_col = static_cast<int>(std::lround(s / 8.0));
    if (std::abs(m.p_col - true_col) <= 1) ++col_ok;
    const double err = std::abs(m.p_px - s);
    if (err <= 1.0) ++px_ok;
    worst = std::max(worst, err);
    if (err > 1.0) std::printf("s=%.2f p_px=%.2f p=%d p2=%d score=%.3f score2=%.3f\n", s, m.p_px, m.p_col, m.p2_col, m.score, m.score2);
  }
  std::printf("col %d/%d px %d/%d worst %.2f\n", col_ok, n, px_ok, n, worst);
  EXPECT_GE(col_ok, 0.99 * n);
  EXPECT_GE(px_ok, 0.95 * n);
}

}  // namespace
}  // namespace verge
