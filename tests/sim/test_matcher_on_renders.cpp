// The foveal matcher on rendered scenes: on textured
// scenes at random distances and vergence errors within the search range,
// p_px agrees with the true per-image offset within 1 px in >= 95 % and
// within one column in >= 98 % of >= 500 cases; the sign of the vergence
// error is the sign of p; on periodic and low-contrast scenes the
// reliability bit drops (figures printed, see docs/SIMULATOR.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>
#include <random>

#include "sim/depth_scene.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "vision/stereo_match.h"
#include "support/photo_pose_set.h"

namespace verge {
namespace {

struct Case {
  double offset_px = 0, error_deg = 0;
  MatchResult m;
};

// Renders `n` cases of `spec`: `textures` distinct scene instances, each case
// moving the target to a random distance (0.3..6 m) and setting a random pose
// whose true offset lies within the search range (minus one column).
std::vector<Case> RunCases(const SceneSpec& spec, int n, int textures, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Scene> scenes;
  for (int i = 0; i < textures; ++i) scenes.push_back(Instantiate(spec, rng, 1.0));
  const StereoHead head(spec.head);
  StereoRenderer renderer(head, seed);
  const FovealMatcher matcher;
  const double max_offset = matcher.config().search_px - matcher.config().cell_px;
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<Case> out;
  cv::Mat left, right;
  for (int i = 0; i < n; ++i) {
    Scene& s = scenes[i % textures];
    Plane& target = s.planes[s.target_index];
    const double d = 0.3 + 5.7 * uni(rng);
    target.centre_m = Eigen::Vector3d(0, 0, d);
    target.width_m = target.height_m = 2 * d * std::tan(DegToRad(0.5 * spec.target.size_deg));
    HeadPose pose{20 * (uni(rng) - 0.5), 20 * (uni(rng) - 0.5), 0};
    target.centre_m = d * StereoHead::GazeDirection(pose);
    target.rotation = StereoHead::HeadRotation(pose);  // facing the head
    double e = 0;
    do {
      e = head.VergenceErrorForOffsetPx(max_offset * (2 * uni(rng) - 1));
      pose.vergence_deg = head.VergenceForDistance(d) - e;
    } while (pose.vergence_deg < spec.head.vergence_min_deg || pose.vergence_deg > spec.head.vergence_max_deg);
    renderer.Render(s, pose, 0, &left, &right);
    const auto truth = s.Truth(head, pose);
    EXPECT_TRUE(truth);
    Case c;
    c.offset_px = truth->offset_px;
    c.error_deg = truth->vergence_error_deg;
    c.m = matcher.Match(left, right);
    out.push_back(c);
  }
  return out;
}

struct Figures {
  double within_1px = 0, within_column = 0, sign_ok = 0, reliable = 0, success_given_reliable = 0;
};

Figures Summarise(const std::vector<Case>& cases, double column_px) {
  Figures f;
  int n_sign = 0, n_rel = 0, n_rel_ok = 0;
  for (const auto& c : cases) {
    const double err = std::abs(c.m.p_px - c.offset_px);
    f.within_1px += err <= 1.0;
    f.within_column += err <= column_px;
    if (std::abs(c.offset_px) >= 2.0) {
      ++n_sign;
      f.sign_ok += (c.m.p_px > 0) == (c.error_deg > 0);
    }
    if (c.m.reliable) {
      ++n_rel;
      n_rel_ok += err <= column_px;
    }
  }
  const double n = double(cases.size());
  f.within_1px /= n;
  f.within_column /= n;
  f.sign_ok /= std::max(1, n_sign);
  f.reliable = n_rel / n;
  f.success_given_reliable = n_rel ? double(n_rel_ok) / n_rel : 0;
  return f;
}

void Print(const char* name, const Figures& f, size_t n) {
  std::printf("[matcher on renders] %-12s n=%zu  |p_px - truth| <= 1 px: %.1f%%  <= 1 column: %.1f%%  sign ok: %.1f%%"
              "  reliable: %.1f%%  (correct | reliable: %.1f%%)\n",
              name, n, 100 * f.within_1px, 100 * f.within_column, 100 * f.sign_ok, 100 * f.reliable,
              100 * f.success_given_reliable);
}

TEST(MatcherOnRenders, NaturalScenesMeetTheAccuracyFiguresAndPeriodicAndLowContrastDropReliability) {
  const double column_px = FovealMatcher().config().cell_px;
  SceneSpec natural = DefaultSceneSpec(NoiseClass::kNatural);
  const auto nat = RunCases(natural, 600, 24, 11);
  const Figures fn = Summarise(nat, column_px);
  Print("natural", fn, nat.size());
  EXPECT_GE(fn.within_1px, 0.95);
  EXPECT_GE(fn.within_column, 0.98);
  EXPECT_GE(fn.sign_ok, 0.98);

  const auto per = RunCases(DefaultSceneSpec(NoiseClass::kPeriodic), 200, 8, 12);
  const Figures fp = Summarise(per, column_px);
  Print("periodic", fp, per.size());
  // The 1 % contrast costs the bit only a few per cent (0 to 5 % of 200 cases
  // over noise seeds): 1000 cases resolve that drop whatever the noise stream.
  const auto low = RunCases(DefaultSceneSpec(NoiseClass::kLowContrast), 1000, 40, 13);
  const Figures fl = Summarise(low, column_px);
  Print("low_contrast", fl, low.size());
  EXPECT_LT(fp.reliable, fn.reliable);
  EXPECT_LT(fl.reliable, fn.reliable);
}

}  // namespace
// The reliability bit against where the true offset falls, on
// rendered photographs (the textured scenario's eight) and natural textures,
// the gaze up to 6 deg off the target's centre, |offset| uniform in 0..8 px.
// With columns counted from the peak (the default) a centred target
// (|offset| < 1 px) is as often reliable as one 2-5 px off; the fixed grid of
// the earlier fixed grid is printed beside it (0.91 against 0.99-1.00 on the photographs).
TEST(MatcherOnRenders, ReliabilityDoesNotDropWhenThePhotographIsCentred) {
  const std::string dir = DefaultTextureDir();
  if (const std::string missing = PhotoPoseSet::MissingPhoto(dir); !missing.empty())
    GTEST_SKIP() << "no " << missing << " in " << dir;
  FoveaConfig fixed_config;
  fixed_config.peak_aligned_columns = false;
  const FovealMatcher matcher, fixed(fixed_config);
  PhotoPoseSet set(dir, 5, 9);
  constexpr int kBins = 8;  // |true offset| in [b, b + 1) px
  int count[2][kBins] = {}, rel[2][kBins] = {}, rel_fixed[2][kBins] = {};
  cv::Mat left, right;
  for (int i = 0; i < 4000; ++i) {
    const int si = i % PhotoPoseSet::kScenes, kind = PhotoPoseSet::IsPhoto(si) ? 0 : 1;  // 0 photo, 1 natural
    const auto truth = set.Render(si, 8, &left, &right);
    if (!truth) continue;
    const int b = std::min(kBins - 1, static_cast<int>(std::abs(truth->offset_px)));
    ++count[kind][b];
    rel[kind][b] += matcher.Match(left, right).reliable;
    rel_fixed[kind][b] += fixed.Match(left, right).reliable;
  }
  auto rate = [&](int (&r)[2][kBins], int kind, int b0, int b1) {
    int n = 0, k = 0;
    for (int b = b0; b < b1; ++b) n += count[kind][b], k += r[kind][b];
    return n ? double(k) / n : 0.0;
  };
  for (int kind = 0; kind < 2; ++kind) {
    std::printf("[reliability vs |offset|] %-8s", kind == 0 ? "photo" : "natural");
    for (int b = 0; b < kBins; ++b)
      std::printf("  %d-%d px (n=%d): %.3f (fixed grid %.3f)", b, b + 1, count[kind][b], rate(rel, kind, b, b + 1),
                  rate(rel_fixed, kind, b, b + 1));
    std::printf("\n");
  }
  for (int kind = 0; kind < 2; ++kind) {
    EXPECT_GE(count[kind][0], 150);
    EXPECT_GE(rate(rel, kind, 0, 1), rate(rel, kind, 2, 6) - 0.03) << kind;
    EXPECT_GE(rate(rel, kind, 0, 1), 0.95) << kind;
  }
}

// The foveal matcher on real_depth renders (the Aloe pair), fixed views
// (seeds) at known vergence errors: the matched offset follows the true offset
// from the ground truth at the gaze one for one (per view, p_px - true varies
// by at most 1 px over errors of -3..3 deg: the homography renders move the
// images as the truth says), and lies within 3 px of it in >= 80 % of the
// cases. The rest are views whose fovea is dominated by another depth than
// the gaze point's (the matcher reports the fovea's, e.g. 5.6 px off at view 2).
TEST(MatcherOnRenders, RealDepthRendersGiveTheTrueOffsetAtKnownVergenceErrors) {
  const std::string dir = DefaultTextureDir();
  if (!std::filesystem::exists(dir + "/aloeGT.png")) GTEST_SKIP() << "no aloeGT.png in " << dir << " (tools/setup.sh)";
  const auto photo = LoadDepthPhoto(RealDepthSpec{}, dir, StereoHead().baseline_m(), "aloe");
  const SceneSpec base = DefaultSceneSpec();
  const StereoHead head(base.head);
  StereoRenderer renderer(head, 7);
  const FovealMatcher matcher;
  cv::Mat left, right;
  int n = 0, within = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    std::mt19937_64 rng(seed);
    const Scene s = DrawRealDepthScene(base, photo, RealDepthSpec{}, rng);
    double lo = 1e9, hi = -1e9;
    for (double err : {-3.0, -1.0, 0.0, 1.0, 3.0}) {
      HeadPose pose;
      pose.vergence_deg = head.VergenceForDistance(s.target_distance_m) - err;
      renderer.Render(s, pose, 0, &left, &right);
      const auto t = s.Truth(head, pose);
      ASSERT_TRUE(t);
      const MatchResult m = matcher.Match(left, right);
      std::printf("[real_depth] view %d error %+.1f deg: true offset %+7.2f px, p_px %+7.2f, reliable %d\n",
                  int(seed), err, t->offset_px, m.p_px, int(m.reliable));
      ++n;
      within += std::abs(m.p_px - t->offset_px) <= 3.0;
      lo = std::min(lo, m.p_px - t->offset_px), hi = std::max(hi, m.p_px - t->offset_px);
    }
    EXPECT_LE(hi - lo, 1.0) << "view " << seed;
  }
  std::printf("[real_depth] |p_px - true| <= 3 px in %d of %d\n", within, n);
  EXPECT_GE(within, n * 8 / 10);
}

}  // namespace verge
