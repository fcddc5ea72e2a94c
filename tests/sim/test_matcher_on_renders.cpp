// The foveal matcher (issue 2) on rendered scenes (issue 3): on textured
// scenes at random distances and vergence errors within the search range,
// p_px agrees with the true per-image offset within 1 px in >= 95 % and
// within one column in >= 98 % of >= 500 cases; the sign of the vergence
// error is the sign of p; on periodic and low-contrast scenes the
// reliability bit drops (figures printed, see docs/SIMULATOR.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "sim/renderer.h"
#include "sim/scene.h"
#include "vision/stereo_match.h"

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
  const auto low = RunCases(DefaultSceneSpec(NoiseClass::kLowContrast), 200, 8, 13);
  const Figures fl = Summarise(low, column_px);
  Print("low_contrast", fl, low.size());
  EXPECT_LT(fp.reliable, fn.reliable);
  EXPECT_LT(fl.reliable, fn.reliable);
}

}  // namespace
}  // namespace verge
