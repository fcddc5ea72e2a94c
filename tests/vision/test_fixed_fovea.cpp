// The paper's fixed foveal representation and its column match
// (fixed_fovea.h): computed once per image, which cells make a column's
// vector and in which order, known shifts found at the right column, the
// bit at convergence, flat images, bad configurations.
#include "vision/fixed_fovea.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/error.h"
#include "sim/texture.h"
#include "vision/stereo_match.h"
#include "vision/synthetic_pair.h"

namespace verge {
namespace {

const cv::Size kFrame(512, 480);

FoveaConfig Fixed(FixedLayout layout = FixedLayout::kFrame) {
  FoveaConfig c;
  c.matcher = MatcherKind::kFixed;
  c.fixed_layout = layout;
  return c;
}

// Wide enough for shifts of +-128 px without the crops reaching the border.
cv::Mat Texture(uint64_t seed) { return MakeNaturalTexture({kFrame.width + 288, kFrame.height + 16}, seed); }

// "level:col" of every cell of row `row` in a column's cell list, in order.
std::vector<std::string> RowCells(const FixedFoveaLayout& lay, int k, int row) {
  std::vector<std::string> out;
  for (int c : lay.ColumnCells(k)) {
    const FixedCell& cell = lay.cell(c);
    if (cell.row == row) out.push_back(std::to_string(cell.level) + ":" + std::to_string(cell.col));
  }
  return out;
}

TEST(FixedFovea, FrameLayoutSubdividesTheWholeFrame) {
  const auto lay = FixedFoveaLayout::Create(Fixed(), kFrame);
  EXPECT_EQ(lay->cell_width_px(), 16);
  EXPECT_EQ(lay->cell_height_px(), 15);
  EXPECT_EQ(lay->max_column(), 15);
  EXPECT_EQ(lay->num_cells(), 4 * 4 * 4);
  cv::Rect2d coarsest;
  for (int c = 0; c < lay->num_cells(); ++c)
    if (lay->cell(c).level == 3) coarsest = coarsest.area() == 0 ? lay->cell(c).rect : (coarsest | lay->cell(c).rect);
  EXPECT_EQ(coarsest, cv::Rect2d(0, 0, 512, 480));
  const FixedCell& fine = lay->cell(lay->CellIndex(0, 1, 2));  // the finest cell right of and above the centre
  EXPECT_EQ(fine.rect, cv::Rect2d(256, 225, 16, 15));
}

TEST(FixedFovea, ColumnVectorsAreTheOverlappingCellsLeftToRight) {
  const auto lay = FixedFoveaLayout::Create(Fixed(), kFrame);  // columns of 16 px
  // Column 0, [-8, 8]: the two middle cells of every level, each row left to right.
  EXPECT_EQ(lay->ColumnDims(0), 4 * 4 * 2 * 6);
  EXPECT_EQ(RowCells(*lay, 0, 0), (std::vector<std::string>{"0:1", "0:2", "1:1", "1:2", "2:1", "2:2", "3:1", "3:2"}));
  EXPECT_EQ(RowCells(*lay, 0, 3), RowCells(*lay, 0, 0));
  // Column 1, [8, 24]: two finest cells, one cell of each coarser level.
  EXPECT_EQ(lay->ColumnDims(1), (4 * 2 + 3 * 4) * 6);
  EXPECT_EQ(RowCells(*lay, 1, 2), (std::vector<std::string>{"0:2", "0:3", "1:2", "2:2", "3:2"}));
  // Column -1 mirrors it, still listed left to right.
  EXPECT_EQ(RowCells(*lay, -1, 2), (std::vector<std::string>{"0:0", "0:1", "1:1", "2:1", "3:1"}));
  // Column 3, [40, 56]: beyond the finest block (+-32 px).
  EXPECT_EQ(RowCells(*lay, 3, 0), (std::vector<std::string>{"1:3", "2:2", "3:2"}));
  // Far columns: the coarsest level only, one cell per row.
  EXPECT_EQ(lay->ColumnDims(15), 4 * 6);
  EXPECT_EQ(RowCells(*lay, 15, 1), (std::vector<std::string>{"3:3"}));
  EXPECT_EQ(RowCells(*lay, -15, 1), (std::vector<std::string>{"3:0"}));
  // Runs of columns that meet exactly the same cells.
  EXPECT_EQ(lay->Run(0), std::make_pair(0, 0));
  EXPECT_EQ(lay->Run(6), std::make_pair(5, 7));
  EXPECT_EQ(lay->Run(-12), std::make_pair(-15, -9));
  EXPECT_EQ(lay->Run(4), std::make_pair(4, 4));

  const auto cells = FixedFoveaLayout::Create(Fixed(FixedLayout::kCells), kFrame);  // 8 px cells, 256 px block
  EXPECT_EQ(cells->cell_width_px(), 8);
  EXPECT_EQ(cells->max_column(), 15);
  EXPECT_EQ(cells->ColumnDims(0), 192);
  EXPECT_EQ(RowCells(*cells, 15, 0), (std::vector<std::string>{"3:3"}));  // [116, 124] inside [64, 128]
}

TEST(FixedFovea, RepresentationIsComputedOncePerImage) {
  const FovealMatcher matcher(Fixed());
  cv::Mat img = Texture(7)(cv::Rect(80, 8, 512, 480)).clone();
  const FixedFovealImage f = matcher.FoveateFixed(img);
  const FixedFoveaLayout& lay = f.layout();
  // Every column vector is a copy of the cells' features: nothing is computed per column.
  for (int k : {-15, -6, -1, 0, 1, 2, 4, 9, 15}) {
    std::vector<float> expect;
    for (int c : lay.ColumnCells(k)) expect.insert(expect.end(), f.Features(c), f.Features(c) + kFeaturesPerCell);
    EXPECT_EQ(f.Column(k), expect) << "column " << k;
  }
  EXPECT_EQ(f.Column(5), f.Column(7));  // one run, the very same numbers
  // A cell's features depend on the image near it only: repainting the left
  // 100 px (beyond the finest cells' kernels, |x - 255.5| <= 32 + 2.5 sigma = 72 px)
  // leaves every level-0 cell as it was and changes the coarsest ones.
  cv::Mat repainted = img.clone();
  repainted(cv::Rect(0, 0, 100, 480)).setTo(0);
  const FixedFovealImage g = matcher.FoveateFixed(repainted);
  int coarse_changed = 0;
  for (int c = 0; c < lay.num_cells(); ++c) {
    const std::vector<float> a(f.Features(c), f.Features(c) + kFeaturesPerCell);
    const std::vector<float> b(g.Features(c), g.Features(c) + kFeaturesPerCell);
    if (lay.cell(c).level == 0) {
      EXPECT_EQ(a, b) << "cell " << c;
    }
    if (lay.cell(c).level == 3) coarse_changed += a != b;
  }
  EXPECT_GT(coarse_changed, 0);
}

// Shifts at column centres: found at their column near the centre, where
// the finest level reaches (|k| <= 1), and within one column up to |k| = 4
// (docs/VISION.md: beyond the finest block two neighbouring columns share
// the one exactly registered coarser cell and compete as equals).
TEST(FixedMatcher, FindsKnownShiftsAtTheRightColumn) {
  for (FixedLayout layout : {FixedLayout::kFrame, FixedLayout::kCells}) {
    const FovealMatcher matcher(Fixed(layout));
    const double w = matcher.FixedLayoutFor(kFrame)->cell_width_px();
    int exact = 0, n_exact = 0, near = 0, n = 0;
    for (int k = -4; k <= 4; ++k) {
      for (uint64_t seed = 0; seed < 6; ++seed, ++n) {
        auto [left, right] = test::SymmetricPair(Texture(300 + seed), kFrame, k * w);
        const MatchResult m = matcher.Match(left, right);
        EXPECT_EQ(m.column_px, w);
        near += std::abs(m.p_col - k) <= 1;
        if (std::abs(k) <= 1) ++n_exact, exact += m.p_col == k;
      }
    }
    std::printf("  layout %s: p = k in %d/%d (|k| <= 1), |p - k| <= 1 in %d/%d (|k| <= 4)\n", ToString(layout),
                exact, n_exact, near, n);
    EXPECT_GE(exact, 0.9 * n_exact) << ToString(layout);
    EXPECT_GE(near, 0.9 * n) << ToString(layout);
  }
}

// At convergence the pair is matched at column 0 and p_px within half a
// column. The bit is printed, not asserted: with fixed cells the neighbouring
// pairs see the scene two finest cells apart (docs/VISION.md "Measured").
TEST(FixedMatcher, ConvergedPairIsMatchedAtColumnZero) {
  const FovealMatcher matcher(Fixed());
  int reliable = 0, centred = 0;
  const int n = 40;
  cv::RNG rng(3);
  for (int i = 0; i < n; ++i) {
    auto [left, right] = test::SymmetricPair(Texture(500 + i), kFrame, 0.0);
    for (cv::Mat* img : {&left, &right}) {  // sensor noise: the two views are not the same numbers
      cv::Mat nz(img->size(), CV_32F), f;
      rng.fill(nz, cv::RNG::NORMAL, 0.0, 2.0);
      img->convertTo(f, CV_32F);
      cv::Mat(f + nz).convertTo(*img, CV_8U);
    }
    const MatchResult m = matcher.Match(left, right);
    EXPECT_TRUE(m.textured);
    reliable += m.reliable;
    centred += m.p_col == 0;
    EXPECT_LE(std::abs(m.p_px), 8.0);
  }
  std::printf("  converged: p = 0 in %d/%d, reliable %d/%d\n", centred, n, reliable, n);
  EXPECT_EQ(centred, n);
}

TEST(FixedMatcher, FlatImageIsNotTextured) {
  const FovealMatcher matcher(Fixed());
  const cv::Mat flat(kFrame, CV_8UC1, cv::Scalar(128));
  const MatchResult m = matcher.Match(flat, flat);
  EXPECT_FALSE(m.textured);
  EXPECT_FALSE(m.reliable);
  EXPECT_EQ(m.p_col, 0);
  EXPECT_EQ(m.p_px, 0.0);
}

TEST(FixedMatcher, MatcherDispatchesOnTheConfig) {
  auto [left, right] = test::SymmetricPair(Texture(11), kFrame, 20.0);
  const FovealMatcher fixed(Fixed()), dense;
  MatchTrace trace;
  const MatchResult a = fixed.Match(left, right, &trace);
  const MatchResult b = MatchFixed(fixed.FoveateFixed(left), fixed.FoveateFixed(right));
  EXPECT_EQ(a.p_col, b.p_col);
  EXPECT_EQ(a.p_px, b.p_px);
  EXPECT_EQ(a.column_px, 16);
  EXPECT_EQ(trace.columns.size(), 31u);
  EXPECT_EQ(dense.Match(left, right).column_px, 8);
  EXPECT_EQ(fixed.MinImageSize(), cv::Size(64, 64));
}

TEST(FixedMatcher, BadConfigAndImagesAreRejectedByName) {
  FoveaConfig c = Fixed();
  c.fixed_sigma_cells = 3.0;
  try {
    FovealMatcher m(c);
    ADD_FAILURE() << "accepted fixed_sigma_cells 3";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "fovea configuration");
    EXPECT_NE(e.problem().find("fixed_sigma_cells"), std::string::npos) << e.what();
  }
  try {
    ParseMatcherKind("sparse", "matcher");
    ADD_FAILURE() << "accepted matcher 'sparse'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "matcher");
    EXPECT_NE(e.problem().find("fixed or dense"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ParseMatcherKind("fixed", "matcher"), MatcherKind::kFixed);
  EXPECT_EQ(ParseMatcherKind("dense", "matcher"), MatcherKind::kDense);
  EXPECT_EQ(ParseFixedLayout("cells", "x"), FixedLayout::kCells);
  EXPECT_EQ(ParseFixedTies("centre", "x"), FixedTies::kCentre);
  EXPECT_THROW(ParseFixedLayout("log", "x"), InputError);
  const FovealMatcher cells(Fixed(FixedLayout::kCells));  // needs the 256 px coarsest block
  const cv::Mat small(200, 300, CV_8UC1, cv::Scalar(0));
  try {
    cells.Match(small, small);
    ADD_FAILURE() << "matched a 300x200 pair";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "left image");
    EXPECT_NE(e.problem().find("256x256"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace verge
