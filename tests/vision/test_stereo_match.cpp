// The symmetric column match on synthetic pairs with a known symmetric shift
// (the matcher's targets), ambiguous and textureless scenes, brightness changes,
// odd and bad sizes.
#include "vision/stereo_match.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "common/error.h"
#include "sim/texture.h"
#include "vision/synthetic_pair.h"

namespace verge {
namespace {

const cv::Size kFrame(512, 480);

cv::Mat Texture(uint64_t seed, cv::Size frame = kFrame) {
  return MakeNaturalTexture({frame.width + 160, frame.height + 16}, seed);
}

// Targets: p within one column in >= 99 % and p_px within 1 px in >= 95 % of
// >= 200 natural-texture pairs, shifts spread over the whole search range.
TEST(FovealMatcher, FindsKnownShiftsAcrossTheWholeSearchRange) {
  const FovealMatcher matcher;
  const int n = 240;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  int col_ok = 0, px_ok = 0, reliable = 0;
  double sq = 0;
  for (int i = 0; i < n; ++i) {
    const double s = -64.0 + 128.0 * (i + jitter(rng)) / n;  // stratified over [-64, 64]
    auto [left, right] = test::SymmetricPair(Texture(1000 + i), kFrame, s);
    const MatchResult m = matcher.Match(left, right);
    const double true_col = s / matcher.config().cell_px;
    col_ok += std::abs(m.p_col - true_col) <= 1.0;
    const double err = m.p_px - s;
    px_ok += std::abs(err) <= 1.0;
    reliable += m.reliable;
    sq += err * err;
    if (std::abs(err) > 1.0) std::printf("  miss: s %+.2f p_px %+.2f p %d p' %d\n", s, m.p_px, m.p_col, m.p2_col);
  }
  std::printf("  %d pairs: p within a column %d, p_px within 1 px %d, reliable %d, rms error %.3f px\n", n, col_ok,
              px_ok, reliable, std::sqrt(sq / n));
  EXPECT_GE(col_ok, 0.99 * n);
  EXPECT_GE(px_ok, 0.95 * n);
  // The success bit holds on most well-textured pairs (the paper's premise).
  EXPECT_GE(reliable, 0.75 * n);
}

// With image_centred_levels a far candidate is matched on the coarse
// levels only: shifts over the whole range are still found within a column,
// and near the centre, where every level takes part, within 1 px.
TEST(FovealMatcher, ImageCentredLevelsStillFindShiftsAcrossTheRange) {
  FoveaConfig cfg;
  cfg.image_centred_levels = true;
  const FovealMatcher matcher(cfg);
  int col_ok = 0, near = 0, near_px_ok = 0;
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    const double s = -62.0 + 124.0 * (i + 0.5) / n;
    auto [left, right] = test::SymmetricPair(Texture(3000 + i), kFrame, s);
    const MatchResult m = matcher.Match(left, right);
    col_ok += std::abs(m.p_col - s / cfg.cell_px) <= 1.0;
    if (std::abs(s) <= 8) ++near, near_px_ok += std::abs(m.p_px - s) <= 1.0;
  }
  EXPECT_GE(col_ok, n - 1);
  EXPECT_GE(near, 6);
  EXPECT_EQ(near_px_ok, near);
}

// The sign convention of stereo_match.h: a feature right of centre in the left
// image and left of centre in the right image asks for convergence, p_px > 0.
TEST(FovealMatcher, PositiveOffsetMeansConverge) {
  const FovealMatcher matcher;
  auto [l, r] = test::SymmetricPair(Texture(5), kFrame, 20.0);
  const MatchResult near = matcher.Match(l, r);
  EXPECT_NEAR(near.p_px, 20.0, 1.0);
  EXPECT_NEAR(near.p_col, 2.5, 0.5);  // 20 px = 2.5 columns: the boundary of columns 2 and 3
  EXPECT_DOUBLE_EQ(near.column_px, 8.0);
  auto [l2, r2] = test::SymmetricPair(Texture(5), kFrame, -33.5);
  const MatchResult far = matcher.Match(l2, r2);
  EXPECT_NEAR(far.p_px, -33.5, 1.0);
  EXPECT_EQ(far.p_col, -4);
}

TEST(FovealMatcher, TexturelessPairIsNeverReliable) {
  const FovealMatcher matcher;
  for (double contrast : {0.0, 0.003}) {
    const cv::Mat flat = ReduceContrast(Texture(9), contrast);
    auto [l, r] = test::SymmetricPair(flat, kFrame, 10.0);
    const MatchResult m = matcher.Match(l, r);
    EXPECT_FALSE(m.textured) << contrast;
    EXPECT_FALSE(m.reliable) << contrast;
    EXPECT_EQ(m.p_px, 0.0);
    EXPECT_EQ(m.score, 0.0);
  }
}

// Independent sensor noise on a blank scene: there is texture but nothing to
// match; the success bit fires about as rarely as chance adjacency allows,
// far below its rate on real texture.
TEST(FovealMatcher, NoiseOnlyPairIsRarelyReliable) {
  const FovealMatcher matcher;
  int reliable = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    cv::Mat l(kFrame, CV_8U, cv::Scalar(128)), r(kFrame, CV_8U, cv::Scalar(128));
    cv::RNG rng(77 + i);
    cv::Mat nl(kFrame, CV_16S), nr(kFrame, CV_16S);
    rng.fill(nl, cv::RNG::NORMAL, 0, 6);
    rng.fill(nr, cv::RNG::NORMAL, 0, 6);
    cv::add(l, nl, l, cv::noArray(), CV_8U);
    cv::add(r, nr, r, cv::noArray(), CV_8U);
    const MatchResult m = matcher.Match(l, r);
    EXPECT_TRUE(m.textured);
    reliable += m.reliable;
  }
  EXPECT_LE(reliable, 0.25 * n);
}

// A self-similar scene (paper section 4): with a period of 32 px the
// symmetric score curve repeats every 2 columns, so the second-best column is
// an equally good, non-adjacent one: the match is ambiguous and not reliable.
TEST(FovealMatcher, PeriodicTextureShowsItsAmbiguity) {
  const FovealMatcher matcher;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> shift(-56.0, 56.0);
  int far = 0, tied = 0, reliable = 0;
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    const cv::Mat tex = MakePeriodicTexture({kFrame.width + 160, kFrame.height + 16}, 32.0, i);
    auto [l, r] = test::SymmetricPair(tex, kFrame, shift(rng));
    MatchTrace trace;
    const MatchResult m = matcher.Match(l, r, &trace);
    far += std::abs(m.p_col - m.p2_col) >= 2;
    tied += std::abs(m.score - m.score2) < 0.02;
    reliable += m.reliable;
    // The curve itself shows the period: offsets 16 px (two columns) apart score alike.
    for (size_t k = 0; k + 16 < trace.sample_scores.size(); ++k)
      EXPECT_NEAR(trace.sample_scores[k], trace.sample_scores[k + 16], 0.1);
  }
  EXPECT_GE(far, 0.9 * n);
  EXPECT_GE(tied, 0.9 * n);
  EXPECT_LE(reliable, 0.1 * n);
}

TEST(FovealMatcher, GainAndOffsetBetweenTheImagesDoNotChangeP) {
  const FovealMatcher matcher;
  for (int i = 0; i < 20; ++i) {
    const double s = -60.0 + 6.0 * i + 0.37;
    auto [l, r] = test::SymmetricPair(Texture(300 + i), kFrame, s);
    const MatchResult before = matcher.Match(l, r);
    cv::Mat darker;
    r.convertTo(darker, CV_8U, 0.6, 40.0);  // gain 0.6, offset +40 grey levels, no clipping
    const MatchResult after = matcher.Match(l, darker);
    EXPECT_EQ(after.p_col, before.p_col) << s;
    EXPECT_NEAR(after.p_px, before.p_px, 0.25) << s;
    EXPECT_NEAR(after.p_px, s, 1.0) << s;
  }
}

TEST(FovealMatcher, OddSizesKeepTheCentreConvention) {
  const FovealMatcher matcher;
  const cv::Size min = matcher.MinImageSize();
  for (cv::Size size : {cv::Size(511, 479), cv::Size(603, 451), cv::Size(min.width + 1, min.height)}) {
    for (double s : {-41.3, 7.8, 50.5}) {
      auto [l, r] = test::SymmetricPair(Texture(17, size), size, s);
      const MatchResult m = matcher.Match(l, r);
      EXPECT_NEAR(m.p_px, s, 1.0) << size << " shift " << s;
    }
  }
}

TEST(FovealMatcher, BadImagesAreInputErrorsNamingTheImage) {
  const FovealMatcher matcher;
  const cv::Mat good(kFrame, CV_8U, cv::Scalar(100));
  auto expect = [&](const cv::Mat& l, const cv::Mat& r, const std::string& input, const std::string& words) {
    try {
      matcher.Match(l, r);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const InputError& e) {
      EXPECT_EQ(e.input(), input) << e.what();
      EXPECT_NE(e.problem().find(words), std::string::npos) << e.what();
    }
  };
  expect(cv::Mat(), good, "left image", "empty");
  expect(good, cv::Mat(), "right image", "empty");
  expect(good, cv::Mat(480, 500, CV_8U, cv::Scalar(1)), "right image", "500x480");
  expect(cv::Mat(kFrame, CV_8UC3), good, "left image", "single-channel");
  expect(cv::Mat(64, 64, CV_8U, cv::Scalar(1)), cv::Mat(64, 64, CV_8U, cv::Scalar(1)), "left image", "too small");
  expect(cv::Mat(1, 1, CV_8U, cv::Scalar(1)), cv::Mat(1, 1, CV_8U, cv::Scalar(1)), "left image", "too small");
}

// The trace of a match 12.4 px off on texture 23, with its 17 column scores
// checked against the result (p and p' are read from them).
MatchResult TracedMatch(const FovealMatcher& matcher, MatchTrace* t) {
  auto [l, r] = test::SymmetricPair(Texture(23), kFrame, 12.4);
  const MatchResult m = matcher.Match(l, r, t);
  EXPECT_EQ(t->columns.size(), 17u);
  EXPECT_EQ(t->columns.front(), -8);
  EXPECT_DOUBLE_EQ(t->scores.at(m.p_col + 8), m.score);
  EXPECT_DOUBLE_EQ(t->scores.at(m.p2_col + 8), m.score2);
  return m;
}

TEST(FovealMatcher, TraceHoldsTheScoreCurves) {
  const FovealMatcher matcher;  // columns counted from the peak (the default)
  MatchTrace t;
  const MatchResult m = TracedMatch(matcher, &t);
  ASSERT_EQ(t.sample_offsets_px.size(), 2u * 68u + 1u);  // every integer offset, -68..68
  EXPECT_EQ(t.sample_offsets_px.front(), -68);
  EXPECT_EQ(t.sample_offsets_px.back(), 68);
  int peak = -67;  // the best offset in -67..67 is the peak
  for (int c = -67; c <= 67; ++c)
    if (t.sample_scores[c + 68] > t.sample_scores[peak + 68]) peak = c;
  EXPECT_DOUBLE_EQ(t.sample_scores[peak + 68], m.score);
  EXPECT_LE(std::abs(m.p_px - peak), 0.5);
  EXPECT_EQ(m.p_col, static_cast<int>(std::lround(peak / 8.0)));
  ASSERT_EQ(t.fine_offsets_px.size(), 15u);
  EXPECT_EQ(t.fine_offsets_px.front(), peak - 7);
  for (double s : t.sample_scores) EXPECT_LE(s, 1.0 + 1e-9);
}

TEST(FovealMatcher, FixedGridTraceHoldsTheScoreCurves) {
  FoveaConfig fixed;
  fixed.peak_aligned_columns = false;  // the earlier behaviour
  const FovealMatcher matcher(fixed);
  MatchTrace t;
  const MatchResult m = TracedMatch(matcher, &t);
  ASSERT_EQ(t.sample_offsets_px.size(), 2u * 17u);  // two samples per column: k * 8 -+ 2
  EXPECT_EQ(t.sample_offsets_px[0], -66);
  EXPECT_EQ(t.sample_offsets_px[1], -62);
  ASSERT_EQ(t.fine_offsets_px.size(), 15u);
  const int start = t.sample_scores[2 * (m.p_col + 8)] >= t.sample_scores[2 * (m.p_col + 8) + 1]
                        ? t.sample_offsets_px[2 * (m.p_col + 8)]
                        : t.sample_offsets_px[2 * (m.p_col + 8) + 1];
  EXPECT_EQ(t.fine_offsets_px.front(), start - 7);
  for (double s : t.fine_scores) EXPECT_LE(s, 1.0 + 1e-9);
}

// Whether p and p' are adjacent must not depend on where the true
// offset falls inside its column. On fine-grained (1/f, beta = 1) textures the
// fixed grid scored a centred peak's neighbour columns 6 px from it, so a
// converged verge (|p| < 1 px) was less often reliable than one 3 px off
// (the learned policies were penalised for converging). Counted from the
// peak, p' always competes against the peak's own shoulder at 4..11 px.
TEST(FovealMatcher, ReliabilityOfACentredTargetIsAsHighAsOfAnOffCentreOne) {
  FoveaConfig fixed_config;
  fixed_config.peak_aligned_columns = false;
  const FovealMatcher matcher, fixed(fixed_config);
  const double centred[] = {-0.5, -0.25, 0.0, 0.25, 0.5}, off_centre[] = {-3.5, -3.0, 3.0, 3.5};
  int n_centred = 0, n_off = 0, rel_centred = 0, rel_off = 0, fixed_centred = 0, fixed_off = 0;
  for (int i = 0; i < 30; ++i) {
    const cv::Mat tex = MakeNaturalTexture({kFrame.width + 160, kFrame.height + 16}, 100 + i, 1.0);
    for (double s : centred) {
      auto [l, r] = test::SymmetricPair(tex, kFrame, s);
      rel_centred += matcher.Match(l, r).reliable;
      fixed_centred += fixed.Match(l, r).reliable;
      ++n_centred;
    }
    for (double s : off_centre) {
      auto [l, r] = test::SymmetricPair(tex, kFrame, s);
      rel_off += matcher.Match(l, r).reliable;
      fixed_off += fixed.Match(l, r).reliable;
      ++n_off;
    }
  }
  const double c = double(rel_centred) / n_centred, o = double(rel_off) / n_off;
  const double fc = double(fixed_centred) / n_centred, fo = double(fixed_off) / n_off;
  std::printf("  reliable, |p| <= 0.5 px / 3..3.5 px: counted from the peak %.3f / %.3f, fixed grid %.3f / %.3f\n", c, o,
              fc, fo);
  EXPECT_GE(c, o - 0.05);       // the fix: no drop when centred
  EXPECT_GE(c, 0.85);
  EXPECT_LT(fc, fo - 0.10);     // the textures do show the fixed grid's drop (0.77 against 0.97)
}

}  // namespace
}  // namespace verge
