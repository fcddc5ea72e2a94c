#include "vision/fovea.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "common/error.h"
#include "vision/filters.h"

namespace verge {

namespace {

constexpr double kEps = 1e-9;
constexpr const char* kConfigInput = "fovea configuration";

// Half extent, in full-resolution pixels from the image centre, of what one
// level needs: its lattice (or cell rows) plus the filter support and a
// two-level-pixel margin for rounding.
struct Extent {
  double half_x = 0, half_y = 0;
};

struct LevelGeometry {
  int scale = 1;                 // 2^l
  double sigma = 2;              // level pixels
  int radius = 6;                // kernel half-width, level pixels
  std::vector<double> cell_dx;   // centres of the cells overlapping the column, from the grid centre
  std::vector<double> row_dy;    // centres of the B cell rows, from the image centre
};

std::vector<LevelGeometry> Geometry(const FoveaConfig& c) {
  std::vector<LevelGeometry> out;
  for (int l = 0; l < c.levels; ++l) {
    LevelGeometry g;
    g.scale = 1 << l;
    g.sigma = c.sigma_cells * c.cell_px;
    g.radius = static_cast<int>(std::ceil(kKernelRadiusSigmas * g.sigma));
    const double side = double(c.cell_px) * g.scale;  // full-resolution pixels
    const double half_col = c.cell_px / 2.0;
    for (int j = 0; j < c.block; ++j) {
      const double left = (j - c.block / 2.0) * side;
      // Figure 5: the cells of every level that overlap the central column.
      if (left < half_col - kEps && left + side > -half_col + kEps) g.cell_dx.push_back(left + side / 2);
    }
    for (int i = 0; i < c.block; ++i) g.row_dy.push_back((i - (c.block - 1) / 2.0) * side);
    out.push_back(std::move(g));
  }
  return out;
}

Extent NeededExtent(const FoveaConfig& c) {
  const int max_off = c.search_px + c.cell_px - 1;
  Extent e;
  for (const auto& g : Geometry(c)) {
    double dx = 0, dy = 0;
    for (double v : g.cell_dx) dx = std::max(dx, std::abs(v));
    for (double v : g.row_dy) dy = std::max(dy, std::abs(v));
    const double margin = (g.radius + 2.0) * g.scale;
    e.half_x = std::max(e.half_x, max_off + dx + margin);
    e.half_y = std::max(e.half_y, dy + margin);
  }
  return e;
}

// The pyramid region along one axis of n pixels: origin and length (a multiple
// of the coarsest subsampling factor). Returns false if it does not fit.
bool AxisRegion(int n, double half, int factor, int* origin, int* length) {
  const double centre = (n - 1) / 2.0;
  const int lo = static_cast<int>(std::floor(centre - half));
  const int hi = static_cast<int>(std::ceil(centre + half));
  int len = hi - lo + 1;
  len = (len + factor - 1) / factor * factor;
  *origin = lo;
  *length = len;
  return lo >= 0 && lo + len <= n;
}

}  // namespace

std::vector<float> GaussianDerivativeKernel(int order, double sigma, int radius, double phase) {
  const int n = 2 * radius + 1;
  std::vector<double> x(n), g(n), k(n);
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    x[i] = (i - radius) - phase;
    g[i] = std::exp(-x[i] * x[i] / (2 * sigma * sigma));
    sum += g[i];
  }
  for (auto& v : g) v /= sum;
  for (int i = 0; i < n; ++i) {
    const double z = x[i] / sigma;
    switch (order) {
      case 0: k[i] = 1; break;
      case 1: k[i] = z; break;
      case 2: k[i] = z * z - 1; break;
      default: k[i] = z * z * z - 3 * z; break;
    }
    k[i] *= g[i];
  }
  if (order > 0) {
    // k -= g * sum_j a_j x^j with sum_i x^m k = 0 for m < order (order <= 3: a tiny system).
    double a_mat[3][4] = {};
    for (int m = 0; m < order; ++m) {
      for (int j = 0; j < order; ++j)
        for (int i = 0; i < n; ++i) a_mat[m][j] += std::pow(x[i], m + j) * g[i];
      for (int i = 0; i < n; ++i) a_mat[m][order] += std::pow(x[i], m) * k[i];
    }
    for (int p = 0; p < order; ++p) {  // Gauss-Jordan, the matrix is positive definite
      for (int r = 0; r < order; ++r) {
        if (r == p) continue;
        const double f = a_mat[r][p] / a_mat[p][p];
        for (int j = p; j <= order; ++j) a_mat[r][j] -= f * a_mat[p][j];
      }
    }
    for (int i = 0; i < n; ++i) {
      double corr = 0;
      for (int j = 0; j < order; ++j) corr += a_mat[j][order] / a_mat[j][j] * std::pow(x[i], j);
      k[i] -= corr * g[i];
    }
    // Exact scale on the sampled grid: the response to x^n / n! is sigma^n.
    double moment = 0, factorial = 1;
    for (int j = 2; j <= order; ++j) factorial *= j;
    for (int i = 0; i < n; ++i) moment += k[i] * std::pow(x[i], order) / factorial;
    for (auto& v : k) v *= std::pow(sigma, order) / moment;
  }
  return std::vector<float>(k.begin(), k.end());
}

struct FoveaLayout::Level {
  int scale = 1;
  int width = 0, height = 0;  // this level's image of the pyramid region
  int radius = 0;
  double u_first = 0;  // x coordinate (level pixels, in the region) of lattice point 0
  int q_first = 0;     // the level pixel nearest to it
  int count = 0;       // lattice points
  std::array<std::vector<float>, 4> h;            // horizontal kernels, orders 0..3
  std::vector<int> row_q;                          // per cell row: the level row nearest its centre
  std::vector<std::array<std::vector<float>, 3>> v;  // per cell row: vertical kernels, orders 0..2
  size_t response_offset = 0;
  int cells_in_column = 0;
};

FoveaLayout::~FoveaLayout() = default;

int FoveaLayout::ColumnStart(int offset_px) const {
  const int o = std::abs(offset_px);
  if (o > max_offset_px_) throw std::out_of_range("FoveaLayout::ColumnStart: offset outside the search strip");
  return column_start_[size_t(o)];
}

const char* FeatureName(int feature) {
  static const char* kNames[kFeaturesPerCell] = {"G1_0", "G1_90", "G2_0", "G2_60", "G2_120", "G3_0"};
  return feature >= 0 && feature < kFeaturesPerCell ? kNames[feature] : "?";
}

void ValidateFoveaConfig(const FoveaConfig& c) {
  auto bad = [](const std::string& what) { throw InputError(kConfigInput, what); };
  if (c.levels < 1 || c.levels > 6) bad("levels must be 1..6, got " + std::to_string(c.levels));
  if (c.block < 1 || c.block > 16) bad("block must be 1..16 cells, got " + std::to_string(c.block));
  if (c.cell_px < 2 || c.cell_px > 64) bad("cell_px must be 2..64 pixels, got " + std::to_string(c.cell_px));
  if (c.search_px < c.cell_px || c.search_px % c.cell_px != 0)
    bad("search_px must be a positive multiple of cell_px (" + std::to_string(c.cell_px) + "), got " +
        std::to_string(c.search_px));
  if (!(c.sigma_cells >= 0.1 && c.sigma_cells <= 1.0))
    bad("sigma_cells must be in 0.1..1.0 cell sides, got " + std::to_string(c.sigma_cells));
  if (c.column_samples < 1 || c.column_samples > c.cell_px)
    bad("column_samples must be 1..cell_px, got " + std::to_string(c.column_samples));
  if (!(c.level_gain >= 0.25 && c.level_gain <= 4.0))
    bad("level_gain must be in 0.25..4, got " + std::to_string(c.level_gain));
  if (!(c.min_feature_rms >= 0.0) || !std::isfinite(c.min_feature_rms))
    bad("min_feature_rms must be a finite value >= 0");
  if (c.matcher != MatcherKind::kDense && c.matcher != MatcherKind::kFixed) bad("matcher must be dense or fixed");
  if (c.fixed_layout != FixedLayout::kFrame && c.fixed_layout != FixedLayout::kCells)
    bad("fixed_layout must be frame or cells");
  if (c.fixed_ties != FixedTies::kGroup && c.fixed_ties != FixedTies::kCentre) bad("fixed_ties must be group or centre");
  if (!(c.fixed_sigma_cells >= 0.25 && c.fixed_sigma_cells <= 2.0))
    bad("fixed_sigma_cells must be in 0.25..2 cell widths, got " + std::to_string(c.fixed_sigma_cells));
}

namespace {

template <typename E, size_t N>
E ParseName(std::string_view text, const std::string& input, const std::array<E, N>& values) {
  std::string names;
  for (E v : values) {
    if (text == ToString(v)) return v;
    names += (names.empty() ? "" : " or ") + std::string(ToString(v));
  }
  throw InputError(input, "must be " + names + ", got '" + std::string(text) + "'");
}

}  // namespace

const char* ToString(MatcherKind kind) { return kind == MatcherKind::kFixed ? "fixed" : "dense"; }
const char* ToString(FixedLayout layout) { return layout == FixedLayout::kCells ? "cells" : "frame"; }
const char* ToString(FixedTies ties) { return ties == FixedTies::kCentre ? "centre" : "group"; }

MatcherKind ParseMatcherKind(std::string_view text, const std::string& input) {
  return ParseName(text, input, std::array{MatcherKind::kFixed, MatcherKind::kDense});
}
FixedLayout ParseFixedLayout(std::string_view text, const std::string& input) {
  return ParseName(text, input, std::array{FixedLayout::kFrame, FixedLayout::kCells});
}
FixedTies ParseFixedTies(std::string_view text, const std::string& input) {
  return ParseName(text, input, std::array{FixedTies::kGroup, FixedTies::kCentre});
}

cv::Size FoveaLayout::MinImageSize(const FoveaConfig& config) {
  ValidateFoveaConfig(config);
  const Extent e = NeededExtent(config);
  const int factor = 1 << (config.levels - 1);
  auto smallest = [&](double half) {
    int o, len;
    for (int n = static_cast<int>(2 * half);; ++n)
      if (AxisRegion(n, half, factor, &o, &len)) return n;
  };
  return {smallest(e.half_x), smallest(e.half_y)};
}

// long: the layout's checks and its level-by-level geometry, one commented step
// per quantity of docs/VISION.md.
std::shared_ptr<const FoveaLayout> FoveaLayout::Create(const FoveaConfig& config, cv::Size image) {
  ValidateFoveaConfig(config);
  std::shared_ptr<FoveaLayout> lay(new FoveaLayout());
  lay->config_ = config;
  lay->image_size_ = image;
  lay->centre_ = {(image.width - 1) / 2.0, (image.height - 1) / 2.0};
  lay->max_offset_px_ = config.search_px + config.cell_px - 1;

  const Extent e = NeededExtent(config);
  const int factor = 1 << (config.levels - 1);
  int x0, y0, wr, hr;
  const bool fits_x = AxisRegion(image.width, e.half_x, factor, &x0, &wr);
  const bool fits_y = AxisRegion(image.height, e.half_y, factor, &y0, &hr);
  if (!fits_x || !fits_y) {
    const cv::Size need = MinImageSize(config);
    throw InputError("image", "is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                  ", too small for the fovea (" + std::to_string(config.levels) + " levels of " +
                                  std::to_string(config.block) + "x" + std::to_string(config.block) + " cells of " +
                                  std::to_string(config.cell_px) + " px, search +-" +
                                  std::to_string(config.search_px) + " px), which needs at least " +
                                  std::to_string(need.width) + "x" + std::to_string(need.height));
  }
  lay->region_ = cv::Rect(x0, y0, wr, hr);

  const auto geom = Geometry(config);
  const double cx = lay->centre_.x, cy = lay->centre_.y;
  const int max_off = lay->max_offset_px_;
  size_t offset = 0;
  int dims = 0;
  for (const auto& g : geom) {
    Level lv;
    lv.scale = g.scale;
    lv.width = wr / g.scale;
    lv.height = hr / g.scale;
    lv.radius = g.radius;
    lv.cells_in_column = static_cast<int>(g.cell_dx.size());
    const double f = g.scale;
    auto ux = [&](double x) { return (x + 0.5 - x0) / f - 0.5; };
    auto uy = [&](double y) { return (y + 0.5 - y0) / f - 0.5; };
    const double dx_min = g.cell_dx.front(), dx_max = g.cell_dx.back();
    // The lattice passes through the cell centres at offset 0, so that the
    // column steps (multiples of cell_px) fall on lattice points.
    const double ref = ux(cx + dx_min);
    const int before = static_cast<int>(std::ceil(ref - ux(cx - max_off + dx_min) - kEps));
    lv.u_first = ref - before;
    lv.count = static_cast<int>(std::floor(ux(cx + max_off + dx_max) - lv.u_first + kEps)) + 2;
    lv.q_first = static_cast<int>(std::floor(lv.u_first + 0.5));
    const double phase_x = lv.u_first - lv.q_first;
    for (int o = 0; o < 4; ++o) lv.h[o] = GaussianDerivativeKernel(o, g.sigma, g.radius, phase_x);
    for (double dy : g.row_dy) {
      const double vy = uy(cy + dy);
      const int q = static_cast<int>(std::floor(vy + 0.5));
      lv.row_q.push_back(q);
      std::array<std::vector<float>, 3> k;
      for (int o = 0; o < 3; ++o) k[o] = GaussianDerivativeKernel(o, g.sigma, g.radius, vy - q);
      lv.v.push_back(std::move(k));
      if (q - g.radius < 0 || q + g.radius >= lv.height) throw std::logic_error("fovea: row support outside region");
    }
    if (lv.q_first - g.radius < 0 || lv.q_first + lv.count - 1 + g.radius >= lv.width)
      throw std::logic_error("fovea: lattice support outside region");
    lv.response_offset = offset;
    offset += size_t(config.block) * kFeaturesPerCell * lv.count;
    dims += config.block * lv.cells_in_column * kFeaturesPerCell;
    lay->levels_.push_back(std::move(lv));
  }
  lay->column_dims_ = dims;
  // Where each offset's part of the column vector starts (image_centred_levels).
  lay->column_start_.assign(size_t(max_off) + 1, 0);
  if (config.image_centred_levels) {
    for (int o = 0; o <= max_off; ++o) {
      int start = 0;
      for (size_t l = 0; l + 1 < geom.size(); ++l) {
        const auto& g = geom[l];
        const double cell = double(config.cell_px) * g.scale;
        const double reach = std::max(std::abs(g.cell_dx.front()), std::abs(g.cell_dx.back())) + cell / 2;
        if (o + reach <= config.block * cell / 2 + kEps) break;
        start += config.block * static_cast<int>(g.cell_dx.size()) * kFeaturesPerCell;
      }
      lay->column_start_[size_t(o)] = start;
    }
  }

  int per_offset = 0;
  for (const auto& g : geom) per_offset += static_cast<int>(g.cell_dx.size());
  lay->taps_per_offset_ = per_offset;
  lay->taps_.reserve(size_t(2 * max_off + 1) * per_offset);
  for (int o = -max_off; o <= max_off; ++o) {
    for (size_t l = 0; l < geom.size(); ++l) {
      const Level& lv = lay->levels_[l];
      for (double dx : geom[l].cell_dx) {
        const double u = ((cx + o + dx + 0.5 - x0) / lv.scale - 0.5) - lv.u_first;
        int m = static_cast<int>(std::floor(u + 1e-6));
        float w = static_cast<float>(u - m);
        if (w < 1e-6f) w = 0;
        if (m == lv.count - 1 && w == 0) {
          m -= 1;
          w = 1;
        }
        if (m < 0 || m + 1 >= lv.count) throw std::logic_error("fovea: column outside lattice");
        lay->taps_.push_back({m, w});
      }
    }
  }
  return lay;
}

std::vector<FovealCell> FoveaLayout::Cells(double grid_offset_px) const {
  std::vector<FovealCell> cells;
  const auto geom = Geometry(config_);
  const double half_col = config_.cell_px / 2.0;
  for (size_t l = 0; l < geom.size(); ++l) {
    const double side = double(config_.cell_px) * geom[l].scale;
    for (int i = 0; i < config_.block; ++i) {
      for (int j = 0; j < config_.block; ++j) {
        FovealCell c;
        c.level = static_cast<int>(l);
        c.row = i;
        c.col = j;
        const double left = (j - config_.block / 2.0) * side;
        const double top = (i - config_.block / 2.0) * side;
        c.rect = cv::Rect2d(centre_.x + 0.5 + grid_offset_px + left, centre_.y + 0.5 + top, side, side);
        c.in_column = left < half_col - kEps && left + side > -half_col + kEps;
        cells.push_back(c);
      }
    }
  }
  return cells;
}

cv::Mat HalveImage(const cv::Mat& src, cv::Mat& dst) {
  dst.create(src.rows / 2, src.cols / 2, CV_32F);
  if (src.depth() == CV_8U) {
    for (int y = 0; y < dst.rows; ++y) {
      const uint8_t* __restrict s0 = src.ptr<uint8_t>(2 * y);
      const uint8_t* __restrict s1 = src.ptr<uint8_t>(2 * y + 1);
      float* __restrict d = dst.ptr<float>(y);
      for (int x = 0; x < dst.cols; ++x) {
        uint16_t a, b;
        std::memcpy(&a, s0 + 2 * x, 2);
        std::memcpy(&b, s1 + 2 * x, 2);
        d[x] = 0.25f * float(int(a & 0xff) + int(a >> 8) + int(b & 0xff) + int(b >> 8));
      }
    }
  } else {
    for (int y = 0; y < dst.rows; ++y) {
      const float* __restrict s0 = src.ptr<float>(2 * y);
      const float* __restrict s1 = src.ptr<float>(2 * y + 1);
      float* __restrict d = dst.ptr<float>(y);
      for (int x = 0; x < dst.cols; ++x) d[x] = 0.25f * ((s0[2 * x] + s1[2 * x]) + (s0[2 * x + 1] + s1[2 * x + 1]));
    }
  }
  return dst;
}

namespace {

// out[x] += a * in[x] (separate, non-aliasing arrays so that it vectorises).
inline void Accumulate(const float* __restrict in, float a, int n, float* __restrict out) {
  for (int x = 0; x < n; ++x) out[x] += a * in[x];
}

template <typename T>
inline void AccumulateRow3(const T* __restrict row, float a0, float a1, float a2, int n, float* __restrict v0,
                           float* __restrict v1, float* __restrict v2) {
  for (int x = 0; x < n; ++x) {
    const float p = static_cast<float>(row[x]);
    v0[x] += a0 * p;
    v1[x] += a1 * p;
    v2[x] += a2 * p;
  }
}

// The six responses along every cell row of one level, at its lattice points:
// vertical pass (orders 0..2) over the strip, then horizontal pass (orders 0..3).
template <typename T>
void FilterLevel(const cv::Mat& img, const FoveaLayout::Level& lv, float* out) {
  const int r = lv.radius, taps = 2 * r + 1, n = lv.count;
  const int strip = n + 2 * r;
  const int xa = lv.q_first - r;
  std::vector<float> buf(size_t(strip) * 3 + size_t(n) * 6);
  float* v0 = buf.data();
  float* v1 = v0 + strip;
  float* v2 = v1 + strip;
  float* gx = v2 + strip;   // h1 * V0
  float* gy = gx + n;       // h0 * V1
  float* gxx = gy + n;      // h2 * V0
  float* gxy = gxx + n;     // h1 * V1
  float* gyy = gxy + n;     // h0 * V2
  float* gxxx = gyy + n;    // h3 * V0
  const float c60 = 0.25f, s60 = 0.75f, cs60 = static_cast<float>(std::sqrt(3.0) / 2.0);
  for (size_t i = 0; i < lv.row_q.size(); ++i) {
    std::fill(v0, v0 + 3 * strip, 0.0f);
    const auto& k = lv.v[i];
    for (int t = 0; t < taps; ++t) {
      const T* row = img.ptr<T>(lv.row_q[i] + t - r) + xa;
      AccumulateRow3(row, k[0][t], k[1][t], k[2][t], strip, v0, v1, v2);
    }
    std::fill(gx, gx + 6 * n, 0.0f);
    for (int t = 0; t < taps; ++t) {
      Accumulate(v0 + t, lv.h[1][t], n, gx);
      Accumulate(v1 + t, lv.h[0][t], n, gy);
      Accumulate(v0 + t, lv.h[2][t], n, gxx);
      Accumulate(v1 + t, lv.h[1][t], n, gxy);
      Accumulate(v2 + t, lv.h[0][t], n, gyy);
      Accumulate(v0 + t, lv.h[3][t], n, gxxx);
    }
    float* o = out + i * kFeaturesPerCell * n;  // lattice point major: 6 features side by side
    for (int m = 0; m < n; ++m, o += kFeaturesPerCell) {
      o[0] = gx[m];
      o[1] = gy[m];
      o[2] = gxx[m];
      o[3] = c60 * gxx[m] + cs60 * gxy[m] + s60 * gyy[m];
      o[4] = c60 * gxx[m] - cs60 * gxy[m] + s60 * gyy[m];
      o[5] = gxxx[m];
    }
  }
}

}  // namespace

FovealImage::FovealImage(const cv::Mat& gray, std::shared_ptr<const FoveaLayout> layout)
    : layout_(std::move(layout)) {
  if (gray.type() != CV_8UC1) throw InputError("image", "expected an 8-bit single-channel (gray) image");
  if (gray.size() != layout_->image_size())
    throw InputError("image", "size " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                                  " differs from the fovea layout's");
  const auto& levels = layout_->levels_;
  size_t total = 0;
  for (const auto& lv : levels) total += lv.row_q.size() * kFeaturesPerCell * lv.count;
  responses_.resize(total);
  const cv::Mat base = gray(layout_->region_);
  cv::Mat level[2];  // successive subsampling, only over the pyramid region
  for (size_t l = 0; l < levels.size(); ++l) {
    float* out = responses_.data() + levels[l].response_offset;
    if (l == 0) {
      FilterLevel<uint8_t>(base, levels[0], out);
    } else {
      HalveImage(l == 1 ? base : level[(l + 1) % 2], level[l % 2]);
      FilterLevel<float>(level[l % 2], levels[l], out);
    }
  }
}

void FovealImage::Column(int offset_px, float* out) const {
  const FoveaLayout& lay = *layout_;
  if (offset_px < -lay.max_offset_px_ || offset_px > lay.max_offset_px_)
    throw std::out_of_range("FovealImage::Column: offset outside the search strip");
  const FoveaLayout::Tap* tap = lay.taps_.data() + size_t(offset_px + lay.max_offset_px_) * lay.taps_per_offset_;
  int k = 0;
  float gain = 1.0f;
  for (const auto& lv : lay.levels_) {
    const float* base = responses_.data() + lv.response_offset;
    const int n = lv.count;
    for (size_t i = 0; i < lv.row_q.size(); ++i) {
      const float* row = base + i * kFeaturesPerCell * n;
      for (int j = 0; j < lv.cells_in_column; ++j) {
        const float* r0 = row + tap[j].index * kFeaturesPerCell;
        const float* r1 = r0 + kFeaturesPerCell;
        const float w = tap[j].weight;
        for (int f = 0; f < kFeaturesPerCell; ++f) out[k++] = gain * (r0[f] + w * (r1[f] - r0[f]));
      }
    }
    tap += lv.cells_in_column;
    gain *= static_cast<float>(lay.config_.level_gain);
  }
}

std::vector<float> FovealImage::Column(int offset_px) const {
  std::vector<float> v(layout_->column_dims());
  Column(offset_px, v.data());
  return v;
}

}  // namespace verge
