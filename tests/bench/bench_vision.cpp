// Foveate-both-and-match (refinement included) against OpenCV's dense block
// matchers on the same 512 x 480 pair, one thread (docs/BENCHMARKS.md).
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "sim/texture.h"
#include "vision/stereo_match.h"
#include "vision/synthetic_pair.h"

namespace {

struct Pair {
  cv::Mat left, right;
};

const Pair& TestPair() {
  static const Pair pair = [] {
    cv::setNumThreads(1);
    const cv::Mat tex = verge::MakeNaturalTexture({712, 520}, 42);
    auto [l, r] = verge::test::SymmetricPair(tex, {512, 480}, 13.3);
    return Pair{l, r};
  }();
  return pair;
}

// Alike BM_Vision_FoveateBothAndMatchFixed on purpose: a benchmark's timed loop stays in sight.
void BM_Vision_FoveateBothAndMatch(benchmark::State& state) {
  const Pair& p = TestPair();
  verge::FovealMatcher matcher;
  matcher.Match(p.left, p.right);  // builds the cached layout for 512 x 480
  for (auto _ : state) {
    verge::MatchResult r = matcher.Match(p.left, p.right);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Vision_FoveateBothAndMatch)->Unit(benchmark::kMicrosecond);

// The paper's fixed matcher (matcher: fixed, default layout and filters):
// one representation per image, 31 column pairs.
// Alike BM_Vision_FoveateBothAndMatch on purpose: a benchmark's timed loop stays in sight.
void BM_Vision_FoveateBothAndMatchFixed(benchmark::State& state) {
  const Pair& p = TestPair();
  verge::FoveaConfig config;
  config.matcher = verge::MatcherKind::kFixed;
  verge::FovealMatcher matcher(config);
  matcher.Match(p.left, p.right);  // builds the cached layout for 512 x 480
  for (auto _ : state) {
    verge::MatchResult r = matcher.Match(p.left, p.right);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Vision_FoveateBothAndMatchFixed)->Unit(benchmark::kMicrosecond);

void BM_Vision_FoveateOne(benchmark::State& state) {
  const Pair& p = TestPair();
  verge::FovealMatcher matcher;
  matcher.Foveate(p.left);
  for (auto _ : state) {
    verge::FovealImage f = matcher.Foveate(p.left);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_Vision_FoveateOne)->Unit(benchmark::kMicrosecond);

void BM_Vision_StereoBM_64x15(benchmark::State& state) {
  const Pair& p = TestPair();
  cv::setNumThreads(1);
  auto bm = cv::StereoBM::create(64, 15);
  cv::Mat disp;
  for (auto _ : state) {
    bm->compute(p.left, p.right, disp);
    benchmark::DoNotOptimize(disp.data);
  }
}
BENCHMARK(BM_Vision_StereoBM_64x15)->Unit(benchmark::kMicrosecond);

void BM_Vision_StereoSGBM_64x15(benchmark::State& state) {
  const Pair& p = TestPair();
  cv::setNumThreads(1);
  auto sgbm = cv::StereoSGBM::create(0, 64, 15);
  cv::Mat disp;
  for (auto _ : state) {
    sgbm->compute(p.left, p.right, disp);
    benchmark::DoNotOptimize(disp.data);
  }
}
BENCHMARK(BM_Vision_StereoSGBM_64x15)->Unit(benchmark::kMicrosecond);

}  // namespace
