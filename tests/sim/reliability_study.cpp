// verge_reliability_study: how often the reliability bit is set, and how often
// p is right, against the true offset of the pair, for matcher variants
// (issue 5, docs/REPRODUCTION.md "Three more attempts"). Out-of-range pairs
// (|offset| > 68 px, beyond the +-64 px search) can only give false matches:
// a bit that predicts success should be rarely set there.
//
//   build/bin/verge_reliability_study [--pairs 4000] [--max-offset 200] [--seed 5]
//
// Prints one table per texture kind (photographs, natural 1/f): per |offset|
// bin the pairs, and per variant "rel" (fraction reliable), "ok" (reliable
// and |p_px - offset| <= 4 px) and "sign" (textured and sign(p_px) ==
// sign(offset)).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "photo_pose_set.h"
#include "vision/stereo_match.h"

int main(int argc, char** argv) {
  using namespace verge;
  CLI::App app{"Reliability bit against the true offset, for matcher variants (issue 5)"};
  int pairs = 4000;
  double max_offset = 200;
  uint64_t seed = 5;
  app.add_option("--pairs", pairs, "rendered pairs")->check(CLI::Range(16, 1000000));
  app.add_option("--max-offset", max_offset, "true offsets uniform in +-this (px)")->check(CLI::Range(1.0, 400.0));
  app.add_option("--seed", seed, "seed of scenes and poses");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, or the flag and what is wrong
    return code == 0 ? 0 : 2;
  }
  const std::string dir = DefaultTextureDir();
  if (const std::string missing = PhotoPoseSet::MissingPhoto(dir); !missing.empty()) {
    std::fprintf(stderr, "verge_reliability_study: texture folder %s: missing %s (run tools/setup.sh or set VERGE_TEXTURE_DIR)\n",
                 dir.c_str(), missing.c_str());
    return 2;
  }
  struct Variant {
    std::string name;
    FoveaConfig config;
  };
  std::vector<Variant> variants(4);
  variants[0].name = "default";
  variants[1].name = "gain 1.0";
  variants[1].config.level_gain = 1.0;
  variants[2].name = "centred levels";
  variants[2].config.image_centred_levels = true;
  variants[3].name = "both";
  variants[3].config.level_gain = 1.0;
  variants[3].config.image_centred_levels = true;
  std::vector<FovealMatcher> matchers;
  for (const auto& v : variants) matchers.emplace_back(v.config);

  const std::vector<double> edges = {0, 8, 16, 32, 48, 64, 80, 120, 200, 400};
  const size_t bins = edges.size() - 1, nv = variants.size();
  struct Cell {
    int n = 0;
    std::vector<int> rel, ok, sign;
  };
  std::vector<std::vector<Cell>> table(2, std::vector<Cell>(bins));
  for (auto& kind : table)
    for (auto& c : kind) c.rel.assign(nv, 0), c.ok.assign(nv, 0), c.sign.assign(nv, 0);
  PhotoPoseSet set(dir, seed, seed + 4);
  cv::Mat left, right;
  for (int i = 0; i < pairs; ++i) {
    const int si = i % PhotoPoseSet::kScenes;
    const auto truth = set.Render(si, max_offset, &left, &right);
    if (!truth) continue;
    const double o = truth->offset_px;
    size_t b = 0;
    while (b + 1 < bins && std::abs(o) >= edges[b + 1]) ++b;
    Cell& c = table[PhotoPoseSet::IsPhoto(si) ? 0 : 1][b];
    ++c.n;
    for (size_t v = 0; v < nv; ++v) {
      const MatchResult m = matchers[v].Match(left, right);
      c.rel[v] += m.reliable;
      c.ok[v] += m.reliable && std::abs(m.p_px - o) <= 4;
      c.sign[v] += m.textured && (m.p_px > 0) == (o > 0);
    }
    if ((i + 1) % 1000 == 0) std::fprintf(stderr, "[study] %d/%d pairs\n", i + 1, pairs);
  }
  for (int kind = 0; kind < 2; ++kind) {
    std::printf("%s\n| \\|offset\\| (px) | n |", kind == 0 ? "photographs" : "natural 1/f textures");
    for (const auto& v : variants) std::printf(" %s rel / ok / sign |", v.name.c_str());
    std::printf("\n|---|---|");
    for (size_t v = 0; v < nv; ++v) std::printf("---|");
    std::printf("\n");
    for (size_t b = 0; b < bins; ++b) {
      const Cell& c = table[kind][b];
      if (c.n == 0) continue;
      std::printf("| %.0f-%.0f | %d |", edges[b], edges[b + 1], c.n);
      for (size_t v = 0; v < nv; ++v)
        std::printf(" %.2f / %.2f / %.2f |", double(c.rel[v]) / c.n, double(c.ok[v]) / c.n, double(c.sign[v]) / c.n);
      std::printf("\n");
    }
  }
  return 0;
}
