// The foveal representation: configuration checks, geometry, and the filters'
// invariances (offset, shift) that the symmetric match relies on.
#include "vision/fovea.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numeric>

#include "common/error.h"
#include "sim/texture.h"

namespace verge {
namespace {

double Correlation(const std::vector<float>& a, const std::vector<float>& b) {
  double ma = std::accumulate(a.begin(), a.end(), 0.0) / a.size();
  double mb = std::accumulate(b.begin(), b.end(), 0.0) / b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

void ExpectBadConfig(FoveaConfig c, const std::string& field) {
  try {
    ValidateFoveaConfig(c);
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "fovea configuration");
    EXPECT_NE(e.problem().find(field), std::string::npos) << e.what();
  }
}

TEST(FoveaConfig, DefaultIsValid) { EXPECT_NO_THROW(ValidateFoveaConfig(FoveaConfig{})); }

TEST(FoveaConfig, RejectsEachBadFieldByName) {
  FoveaConfig c;
  c.levels = 0;
  ExpectBadConfig(c, "levels");
  c = {};
  c.block = 0;
  ExpectBadConfig(c, "block");
  c = {};
  c.cell_px = 1;
  ExpectBadConfig(c, "cell_px");
  c = {};
  c.search_px = 60;  // not a multiple of 8
  ExpectBadConfig(c, "search_px");
  c = {};
  c.sigma_cells = 0;
  ExpectBadConfig(c, "sigma_cells");
  c = {};
  c.min_feature_rms = -1;
  ExpectBadConfig(c, "min_feature_rms");
}

TEST(FoveaLayout, DefaultGeometryMatchesThePaper) {
  const auto lay = FoveaLayout::Create(FoveaConfig{}, {512, 480});
  // 4 levels x 4 cell rows x 2 cells overlapping the central column x 6 features.
  EXPECT_EQ(lay->column_dims(), 4 * 4 * 2 * 6);
  EXPECT_EQ(lay->max_offset_px(), 64 + 7);
  EXPECT_DOUBLE_EQ(lay->centre().x, 255.5);
  EXPECT_DOUBLE_EQ(lay->centre().y, 239.5);
  const auto cells = lay->Cells(0.0);
  ASSERT_EQ(cells.size(), 4u * 16u);
  // The finest block spans 32 px, the coarsest 256 px, all centred on the image centre.
  double fine_w = 0, coarse_w = 0;
  int in_column = 0;
  for (const auto& c : cells) {
    if (c.level == 0) fine_w += c.rect.width / 4.0;
    if (c.level == 3) coarse_w += c.rect.width / 4.0;
    in_column += c.in_column;
  }
  EXPECT_DOUBLE_EQ(fine_w, 32.0);
  EXPECT_DOUBLE_EQ(coarse_w, 256.0);
  EXPECT_EQ(in_column, 4 * 4 * 2);
  // The pyramid is built over a region inside the frame, not over the frame.
  const cv::Rect r = lay->pyramid_region();
  EXPECT_TRUE((r & cv::Rect(0, 0, 512, 480)) == r);
  EXPECT_LT(r.area(), 512 * 480 * 3 / 4);
}

// The option image_centred_levels: a level takes part in the pair
// at offset c only while both of its cells lie inside that level's
// image-centred block (half-widths 16, 32, 64, 128 px; cells 8, 16, 32, 64 px,
// two per column), so the vector starts after the levels that cannot: level 0
// up to |c| = 8, level 1 up to 16, level 2 up to 32, the coarsest always.
TEST(FoveaLayout, ImageCentredLevelsLeaveOutTheFineLevelsAwayFromTheCentre) {
  const auto sliding = FoveaLayout::Create(FoveaConfig{}, {512, 480});
  for (int c = -71; c <= 71; ++c) ASSERT_EQ(sliding->ColumnStart(c), 0) << c;
  FoveaConfig cfg;
  cfg.image_centred_levels = true;
  const auto centred = FoveaLayout::Create(cfg, {512, 480});
  const int level = 4 * 2 * 6;  // one level's share of the 192 values
  const std::vector<std::pair<int, int>> expected = {{0, 0},          {8, 0},          {-8, 0},         {9, level},
                                                     {16, level},     {-17, 2 * level}, {32, 2 * level}, {33, 3 * level},
                                                     {64, 3 * level}, {-71, 3 * level}};
  for (const auto& [c, start] : expected) EXPECT_EQ(centred->ColumnStart(c), start) << c;
  EXPECT_THROW(centred->ColumnStart(72), std::out_of_range);
}

TEST(FoveaLayout, TooSmallImageNamesTheSizeItNeeds) {
  const cv::Size need = FoveaLayout::MinImageSize(FoveaConfig{});
  EXPECT_LE(need.width, 512);
  EXPECT_LE(need.height, 480);
  EXPECT_NO_THROW(FoveaLayout::Create(FoveaConfig{}, need));
  for (cv::Size s : {cv::Size(need.width - 1, need.height), cv::Size(need.width, need.height - 1), cv::Size(64, 64)}) {
    try {
      FoveaLayout::Create(FoveaConfig{}, s);
      ADD_FAILURE() << "accepted " << s;
    } catch (const InputError& e) {
      const std::string need_text = std::to_string(need.width) + "x" + std::to_string(need.height);
      EXPECT_NE(e.problem().find("too small"), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find(need_text), std::string::npos) << e.what();
    }
  }
}

// A brightness ramp I = a x + b: G1 at 0 deg is the scale-normalised slope
// sigma * a * 2^l on level l, times the level's weight level_gain^l; every
// other feature is (nearly) zero.
TEST(FovealImage, FeaturesOfARampAreItsScaledSlope) {
  const FoveaConfig cfg;
  const auto lay = FoveaLayout::Create(cfg, {512, 480});
  cv::Mat ramp(480, 512, CV_8U);
  const double a = 0.4;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 512; ++x) ramp.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(20 + a * x);
  const FovealImage f(ramp, lay);
  const std::vector<float> v = f.Column(0);
  const double sigma = cfg.sigma_cells * cfg.cell_px;
  size_t k = 0;
  for (int l = 0; l < cfg.levels; ++l) {
    for (int cell = 0; cell < cfg.block * 2; ++cell) {
      const double slope = sigma * a * (1 << l) * std::pow(cfg.level_gain, l);
      EXPECT_NEAR(v[k + 0], slope, 0.05 * slope) << "level " << l;
      for (int feat = 1; feat < kFeaturesPerCell; ++feat)
        EXPECT_LT(std::abs(v[k + feat]), 0.05 * slope) << "level " << l << " " << FeatureName(feat);
      k += kFeaturesPerCell;
    }
  }
}

TEST(FovealImage, BrightnessOffsetLeavesFeaturesUnchanged) {
  const auto lay = FoveaLayout::Create(FoveaConfig{}, {512, 480});
  const cv::Mat tex = ReduceContrast(MakeNaturalTexture({512, 480}, 3), 0.5);
  const cv::Mat brighter = tex + 40;  // no clipping: the texture spans about 128 +- 90
  const FovealImage a(tex, lay), b(brighter, lay);
  for (int o : {-71, -20, 0, 13, 71}) {
    const auto va = a.Column(o), vb = b.Column(o);
    for (size_t i = 0; i < va.size(); ++i) EXPECT_NEAR(va[i], vb[i], 1e-3 + 1e-4 * std::abs(va[i])) << o << " " << i;
  }
}

// Shifting the image right by a multiple of the coarsest subsampling factor
// shifts the whole representation exactly; other shifts approximately.
TEST(FovealImage, ShiftingTheImageShiftsTheColumns) {
  const auto lay = FoveaLayout::Create(FoveaConfig{}, {512, 480});
  const cv::Mat tex = MakeNaturalTexture({600, 480}, 11);
  const cv::Mat base = tex(cv::Rect(40, 0, 512, 480)).clone();
  const FovealImage f0(base, lay);
  for (int shift : {8, 16, 3, 5}) {
    const cv::Mat moved = tex(cv::Rect(40 - shift, 0, 512, 480)).clone();  // content moves right by `shift`
    const FovealImage f1(moved, lay);
    for (int o : {-40, 0, 24}) {
      const auto a = f0.Column(o), b = f1.Column(o + shift);
      if (shift % 8 == 0) {
        for (size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-3 + 1e-4 * std::abs(a[i])) << shift;
      } else {
        EXPECT_GT(Correlation(a, b), 0.97) << "shift " << shift << " offset " << o;
      }
    }
  }
}

TEST(FovealImage, RejectsAnImageOfAnotherSizeOrType) {
  const auto lay = FoveaLayout::Create(FoveaConfig{}, {512, 480});
  EXPECT_THROW(FovealImage(cv::Mat(480, 513, CV_8U, cv::Scalar(0)), lay), InputError);
  EXPECT_THROW(FovealImage(cv::Mat(480, 512, CV_8UC3, cv::Scalar(0)), lay), InputError);
}

}  // namespace
}  // namespace verge
