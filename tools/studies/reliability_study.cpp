// verge_reliability_study: how often the reliability bit is set, and how often
// p is right, against the true offset of the pair, for matcher variants
// (docs/REPRODUCTION.md "Three more attempts", docs/VISION.md "Measured").
// Out-of-range pairs (|offset| > 68 px, beyond the dense +-64 px search) can
// only give false dense matches: a bit that predicts success should be
// rarely set there.
//
//   build/bin/verge_reliability_study [--pairs 4000] [--max-offset 200] [--seed 5] [--matcher dense|fixed]
//
// --matcher dense (default): today's dense variants (level gain, image-centred
// levels); --matcher fixed: the fixed matcher's free choices (layout frame /
// cells x filter sigma 0.5, 1, 1.5, 2 cells, group ties; and centre ties).
// Prints one table per texture kind (photographs, natural 1/f): per variant
// and |offset| bin the pairs n and
//   rel      fraction reliable
//   correct  fraction with |p_px - offset| <= 4 px
//   ok       reliable and correct
//   col      |p_px - offset| <= one column (column_px: 8 px dense, 16 px fixed frame)
//   P(c|rel), P(c|not)  P(|p_col| <= 1 | reliable), P(|p_col| <= 1 | not reliable)
//            (the form of the paper's 0.782 / 0.095, here open loop: |p_col| <= 1
//            is what the matcher reports, whatever the truth)
// Structure: `variants` (one FoveaConfig each) x texture kinds x bins, one
// Tally per cell; another factor (scene classes) is another index of `table`.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/photo_pose_set.h"
#include "vision/stereo_match.h"

namespace {

using verge::FoveaConfig;

struct Variant {
  std::string name;
  FoveaConfig config;
};

std::vector<Variant> DenseVariants() {
  std::vector<Variant> v(4);
  v[0].name = "default";
  v[1].name = "gain 1.0";
  v[1].config.level_gain = 1.0;
  v[2].name = "centred levels";
  v[2].config.image_centred_levels = true;
  v[3].name = "both";
  v[3].config.level_gain = 1.0;
  v[3].config.image_centred_levels = true;
  return v;
}

std::vector<Variant> FixedVariants() {
  std::vector<Variant> v;
  for (verge::FixedLayout layout : {verge::FixedLayout::kFrame, verge::FixedLayout::kCells}) {
    for (double sigma : {0.5, 1.0, 1.5, 2.0}) {
      Variant x;
      x.config.matcher = verge::MatcherKind::kFixed;
      x.config.fixed_layout = layout;
      x.config.fixed_sigma_cells = sigma;
      char name[64];
      std::snprintf(name, sizeof name, "fixed %s sigma %.1f", verge::ToString(layout), sigma);
      x.name = name;
      v.push_back(x);
    }
  }
  Variant centre;
  centre.config.matcher = verge::MatcherKind::kFixed;
  centre.config.fixed_ties = verge::FixedTies::kCentre;
  centre.name = "fixed frame sigma 1.0 centre ties";
  v.push_back(centre);
  return v;
}

struct Tally {
  int n = 0, rel = 0, correct = 0, ok = 0, col = 0, centred_rel = 0, centred_not = 0;
  void Add(const Tally& o) {
    n += o.n, rel += o.rel, correct += o.correct, ok += o.ok, col += o.col;
    centred_rel += o.centred_rel, centred_not += o.centred_not;
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace verge;
  CLI::App app{"Reliability bit against the true offset, for matcher variants"};
  int pairs = 4000;
  double max_offset = 200;
  uint64_t seed = 5;
  std::string matcher = "dense";
  app.add_option("--pairs", pairs, "rendered pairs")->check(CLI::Range(16, 1000000));
  app.add_option("--max-offset", max_offset, "true offsets uniform in +-this (px)")->check(CLI::Range(1.0, 400.0));
  app.add_option("--seed", seed, "seed of scenes and poses");
  app.add_option("--matcher", matcher, "which matcher's variants: dense or fixed")->check(CLI::IsMember({"dense", "fixed"}));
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
  const std::vector<Variant> variants = matcher == "fixed" ? FixedVariants() : DenseVariants();
  std::vector<FovealMatcher> matchers;
  for (const auto& v : variants) matchers.emplace_back(v.config);

  const std::vector<double> edges = {0, 8, 16, 32, 48, 64, 80, 120, 200, 400};
  const size_t bins = edges.size() - 1, nv = variants.size();
  // table[kind][bin][variant]
  std::vector<std::vector<std::vector<Tally>>> table(2, std::vector<std::vector<Tally>>(bins, std::vector<Tally>(nv)));
  PhotoPoseSet set(dir, seed, seed + 4);
  cv::Mat left, right;
  for (int i = 0; i < pairs; ++i) {
    const int si = i % PhotoPoseSet::kScenes;
    const auto truth = set.Render(si, max_offset, &left, &right);
    if (!truth) continue;
    const double o = truth->offset_px;
    size_t b = 0;
    while (b + 1 < bins && std::abs(o) >= edges[b + 1]) ++b;
    auto& row = table[PhotoPoseSet::IsPhoto(si) ? 0 : 1][b];
    for (size_t v = 0; v < nv; ++v) {
      const MatchResult m = matchers[v].Match(left, right);
      Tally& t = row[v];
      const bool correct = m.textured && std::abs(m.p_px - o) <= 4;
      const bool centred = m.textured && std::abs(m.p_col) <= 1;
      ++t.n;
      t.rel += m.reliable;
      t.correct += correct;
      t.ok += m.reliable && correct;
      t.col += m.textured && std::abs(m.p_px - o) <= m.column_px;
      (m.reliable ? t.centred_rel : t.centred_not) += centred;
    }
    if ((i + 1) % 1000 == 0) std::fprintf(stderr, "[study] %d/%d pairs\n", i + 1, pairs);
  }
  auto frac = [](int k, int n) { return n > 0 ? double(k) / n : std::nan(""); };
  for (int kind = 0; kind < 2; ++kind) {
    std::printf("\n%s\n\n| variant | \\|offset\\| (px) | n | rel | correct | ok | col | P(c\\|rel) | P(c\\|not) |\n"
                "|---|---|---|---|---|---|---|---|---|\n",
                kind == 0 ? "photographs" : "natural 1/f textures");
    auto row = [&](const std::string& name, const std::string& bin, const Tally& t) {
      std::printf("| %s | %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", name.c_str(), bin.c_str(), t.n,
                  frac(t.rel, t.n), frac(t.correct, t.n), frac(t.ok, t.n), frac(t.col, t.n), frac(t.centred_rel, t.rel),
                  frac(t.centred_not, t.n - t.rel));
    };
    for (size_t v = 0; v < nv; ++v) {
      Tally all;
      for (size_t b = 0; b < bins; ++b) {
        const Tally& t = table[kind][b][v];
        if (t.n == 0) continue;
        all.Add(t);
        char bin[32];
        std::snprintf(bin, sizeof bin, "%.0f-%.0f", edges[b], edges[b + 1]);
        row(variants[v].name, bin, t);
      }
      row(variants[v].name, "all", all);
    }
  }
  return 0;
}
