#include "vision/fixed_fovea.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "common/error.h"
#include "vision/filters.h"

namespace verge {

namespace {

constexpr double kEps = 1e-9;

std::string SizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

}  // namespace

// Where level l samples its cells: the nearest level pixel to each cell
// centre and kernels carrying the fractional remainder, and the region of
// the level image (level pixels, possibly beyond the image) the kernels reach.
struct FixedFoveaLayout::Plan {
  int radius = 0;
  std::vector<int> qx, qy;                             // per cell column / row
  std::vector<std::array<std::vector<float>, 4>> kh;   // per cell column: orders 0..3
  std::vector<std::array<std::vector<float>, 3>> kv;   // per cell row: orders 0..2
  cv::Rect region;                                     // qx.front() - r .. qx.back() + r, rows likewise
};

FixedFoveaLayout::~FixedFoveaLayout() = default;

cv::Size FixedFoveaLayout::MinImageSize(const FoveaConfig& c) {
  ValidateFoveaConfig(c);
  const int span = c.block * (1 << (c.levels - 1));  // coarsest block in finest cells
  const int side = c.fixed_layout == FixedLayout::kFrame ? 2 * span : span * c.cell_px;
  return {side, side};
}

// long: the layout's checks and its level-by-level cells, one commented step per
// quantity of docs/VISION.md.
std::shared_ptr<const FixedFoveaLayout> FixedFoveaLayout::Create(const FoveaConfig& config, cv::Size image) {
  const cv::Size need = MinImageSize(config);
  if (image.width < need.width || image.height < need.height)
    throw InputError("image", "is " + SizeText(image) + ", too small for the fixed fovea (" +
                                  std::to_string(config.levels) + " levels of " + std::to_string(config.block) + "x" +
                                  std::to_string(config.block) + " cells, layout " + ToString(config.fixed_layout) +
                                  "), which needs at least " + SizeText(need));
  std::shared_ptr<FixedFoveaLayout> lay(new FixedFoveaLayout());
  lay->config_ = config;
  lay->image_size_ = image;
  lay->centre_ = {(image.width - 1) / 2.0, (image.height - 1) / 2.0};
  const int levels = config.levels, b = config.block;
  const int span = b * (1 << (levels - 1));
  if (config.fixed_layout == FixedLayout::kFrame) {
    lay->cell_w_ = image.width / span;
    lay->cell_h_ = image.height / span;
  } else {
    lay->cell_w_ = lay->cell_h_ = config.cell_px;
  }
  lay->max_column_ = span / 2 - 1;
  const double w = lay->cell_w_, h = lay->cell_h_;

  // Cells, level by level, row by row, left to right.
  for (int l = 0; l < levels; ++l) {
    const double sw = w * (1 << l), sh = h * (1 << l);
    for (int i = 0; i < b; ++i)
      for (int j = 0; j < b; ++j)
        lay->cells_.push_back({l, i, j,
                               cv::Rect2d(lay->centre_.x + 0.5 + (j - b / 2.0) * sw,
                                          lay->centre_.y + 0.5 + (i - b / 2.0) * sh, sw, sh)});
  }
  // Columns: the cells whose interior overlaps [k w - w / 2, k w + w / 2].
  const int k_max = lay->max_column_;
  for (int k = -k_max; k <= k_max; ++k) {
    std::vector<int> cells;
    const double lo = k * w - w / 2, hi = k * w + w / 2;
    for (int l = 0; l < levels; ++l) {
      const double sw = w * (1 << l);
      std::vector<int> cols;
      for (int j = 0; j < b; ++j) {
        const double left = (j - b / 2.0) * sw;
        if (left < hi - kEps && left + sw > lo + kEps) cols.push_back(j);
      }
      for (int i = 0; i < b; ++i)
        for (int j : cols) cells.push_back(lay->CellIndex(l, i, j));
    }
    lay->column_cells_.push_back(std::move(cells));
  }
  // Runs of columns with the same cells, on one side of the centre (column 0
  // is a run of its own).
  lay->runs_.resize(lay->column_cells_.size());
  auto side = [](int x) { return (x > 0) - (x < 0); };
  for (int k = -k_max; k <= k_max; ++k) {
    int first = k, last = k;
    const auto& mine = lay->ColumnCells(k);
    while (first - 1 >= -k_max && side(first - 1) == side(k) && lay->ColumnCells(first - 1) == mine) --first;
    while (last + 1 <= k_max && side(last + 1) == side(k) && lay->ColumnCells(last + 1) == mine) ++last;
    lay->runs_[size_t(k + k_max)] = {first, last};
  }

  // Sampling plans: cell centres in level-pixel coordinates, u = (x + 0.5) / 2^l - 0.5.
  const double sigma = config.fixed_sigma_cells * w;  // level pixels, every level
  const int radius = static_cast<int>(std::ceil(kKernelRadiusSigmas * sigma));
  cv::Size level_size = image;
  for (int l = 0; l < levels; ++l) {
    if (l > 0) level_size = {level_size.width / 2, level_size.height / 2};
    if (level_size.width < 2 || level_size.height < 2) throw std::logic_error("fixed fovea: level smaller than 2 px");
    Plan p;
    p.radius = radius;
    const double f = 1 << l;
    // One axis: the B cells of `cell_px` around `centre`, their nearest level
    // pixels `qs` and per cell the kernels of orders 0 .. ks' array size - 1.
    auto plan_axis = [&](double centre, double cell_px, std::vector<int>& qs, auto& ks) {
      for (int j = 0; j < b; ++j) {
        const double u = (centre + (j - b / 2.0 + 0.5) * cell_px * f + 0.5) / f - 0.5;
        const int q = static_cast<int>(std::floor(u + 0.5));
        qs.push_back(q);
        typename std::decay_t<decltype(ks)>::value_type k;
        for (size_t o = 0; o < k.size(); ++o) {
          k[o] = GaussianDerivativeKernel(static_cast<int>(o), sigma, radius, u - q);
        }
        ks.push_back(std::move(k));
      }
    };
    plan_axis(lay->centre_.x, w, p.qx, p.kh);  // columns: orders 0..3
    plan_axis(lay->centre_.y, h, p.qy, p.kv);  // rows: orders 0..2
    p.region = cv::Rect(p.qx.front() - radius, p.qy.front() - radius, p.qx.back() - p.qx.front() + 2 * radius + 1,
                        p.qy.back() - p.qy.front() + 2 * radius + 1);
    lay->plans_.push_back(std::move(p));
  }
  return lay;
}

int FixedFoveaLayout::CellIndex(int level, int row, int col) const {
  const int b = config_.block;
  if (level < 0 || level >= config_.levels || row < 0 || row >= b || col < 0 || col >= b)
    throw std::out_of_range("FixedFoveaLayout::CellIndex: no such cell");
  return (level * b + row) * b + col;
}

const std::vector<int>& FixedFoveaLayout::ColumnCells(int k) const {
  if (k < -max_column_ || k > max_column_) throw std::out_of_range("FixedFoveaLayout: no such column");
  return column_cells_[size_t(k + max_column_)];
}

std::pair<int, int> FixedFoveaLayout::Run(int k) const {
  if (k < -max_column_ || k > max_column_) throw std::out_of_range("FixedFoveaLayout: no such column");
  return runs_[size_t(k + max_column_)];
}

namespace {

// The level pixels `region` covers as a CV_32F patch; beyond the image mirrored (BORDER_REFLECT_101).
cv::Mat Patch(const cv::Mat& level, const cv::Rect& region) {
  const cv::Rect inside = region & cv::Rect(0, 0, level.cols, level.rows);
  cv::Mat roi;
  level(inside).convertTo(roi, CV_32F);
  if (inside == region) return roi;
  cv::Mat out;
  cv::copyMakeBorder(roi, out, inside.y - region.y, region.br().y - inside.br().y, inside.x - region.x,
                     region.br().x - inside.br().x, cv::BORDER_REFLECT_101);
  return out;
}

// out[x] += a * in[x] (non-aliasing arrays, so that it vectorises).
inline void AddScaled(const float* __restrict in, float a, int n, float* __restrict out) {
  for (int x = 0; x < n; ++x) out[x] += a * in[x];
}

inline float DotN(const float* __restrict a, const float* __restrict b, int n) {
  float s = 0;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

// The six features of every cell of one level (B x B x 6, row-major cells).
void SampleLevel(const cv::Mat& patch, const FixedFoveaLayout::Plan& p, float* out) {
  const int r = p.radius, taps = 2 * r + 1, width = patch.cols;
  std::vector<float> v(size_t(width) * 3);
  float* v0 = v.data();
  float* v1 = v0 + width;
  float* v2 = v1 + width;
  const float c60 = 0.25f, s60 = 0.75f, cs60 = static_cast<float>(std::sqrt(3.0) / 2.0);
  const int b = static_cast<int>(p.qx.size());
  for (int i = 0; i < b; ++i) {
    std::fill(v.begin(), v.end(), 0.0f);
    const int top = p.qy[size_t(i)] - r - p.region.y;  // patch row of the kernel's first tap
    const auto& kv = p.kv[size_t(i)];
    for (int t = 0; t < taps; ++t) {
      const float* row = patch.ptr<float>(top + t);
      AddScaled(row, kv[0][size_t(t)], width, v0);
      AddScaled(row, kv[1][size_t(t)], width, v1);
      AddScaled(row, kv[2][size_t(t)], width, v2);
    }
    for (int j = 0; j < b; ++j) {
      const int x0 = p.qx[size_t(j)] - r - p.region.x;
      const auto& kh = p.kh[size_t(j)];
      const float gx = DotN(kh[1].data(), v0 + x0, taps), gy = DotN(kh[0].data(), v1 + x0, taps);
      const float gxx = DotN(kh[2].data(), v0 + x0, taps), gxy = DotN(kh[1].data(), v1 + x0, taps);
      const float gyy = DotN(kh[0].data(), v2 + x0, taps), gxxx = DotN(kh[3].data(), v0 + x0, taps);
      float* o = out + size_t(i * b + j) * kFeaturesPerCell;
      o[0] = gx;
      o[1] = gy;
      o[2] = gxx;
      o[3] = c60 * gxx + cs60 * gxy + s60 * gyy;
      o[4] = c60 * gxx - cs60 * gxy + s60 * gyy;
      o[5] = gxxx;
    }
  }
}

}  // namespace

FixedFovealImage::FixedFovealImage(const cv::Mat& gray, std::shared_ptr<const FixedFoveaLayout> layout)
    : layout_(std::move(layout)) {
  if (gray.type() != CV_8UC1) throw InputError("image", "expected an 8-bit single-channel (gray) image");
  if (gray.size() != layout_->image_size())
    throw InputError("image", "size " + SizeText(gray.size()) + " differs from the fixed fovea layout's " +
                                  SizeText(layout_->image_size()));
  const auto& plans = layout_->plans_;
  const int b = layout_->config_.block;
  features_.resize(size_t(layout_->num_cells()) * kFeaturesPerCell);
  cv::Mat level[2];
  for (size_t l = 0; l < plans.size(); ++l) {
    if (l > 0) HalveImage(l == 1 ? gray : level[(l + 1) % 2], level[l % 2]);
    SampleLevel(Patch(l == 0 ? gray : level[l % 2], plans[l].region), plans[l], features_.data() + l * size_t(b * b) * kFeaturesPerCell);
  }
}

void FixedFovealImage::Column(int k, float* out) const {
  for (int c : layout_->ColumnCells(k)) {
    const float* f = Features(c);
    out = std::copy(f, f + kFeaturesPerCell, out);
  }
}

std::vector<float> FixedFovealImage::Column(int k) const {
  std::vector<float> v(size_t(layout_->ColumnDims(k)));
  Column(k, v.data());
  return v;
}

}  // namespace verge
