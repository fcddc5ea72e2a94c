// The paper's fixed foveal representation and its symmetric column match,
// read literally (section 2, Figures 4 and 5; FoveaConfig::matcher =
// MatcherKind::kFixed; docs/VISION.md "The fixed matcher").
//
// Representation (once per image, on the image-centred grid). Level l
// (0 = finest) is the image subsampled l times by 2 (2 x 2 means, as the
// dense representation). Its B x B block of cells is centred on the image
// centre ((W - 1) / 2, (H - 1) / 2); a cell is w x h level pixels, i.e.
// w 2^l x h 2^l full-resolution pixels, with
//   FixedLayout::kFrame: w = floor(W / (B 2^(L-1))), h = floor(H / (B 2^(L-1)))
//                        (16 x 15 at 512 x 480: the coarsest block is the frame);
//   FixedLayout::kCells: w = h = cell_px (8: the coarsest block spans 256 px).
// Each cell holds the six Gaussian-derivative responses of fovea.h, taken
// at the cell centre on its level with sigma = fixed_sigma_cells * w level
// pixels (isotropic). Pixels the kernels need beyond the image are mirrored
// (OpenCV BORDER_REFLECT_101). Nothing depends on a candidate offset: the
// representation is L B B 6 numbers per image (384 by default).
//
// Columns. Column k (integer) is the vertical strip one finest cell wide
// centred k w full-resolution pixels right of the image centre:
// [k w - w / 2, k w + w / 2]. Columns exist for |k| <= K with
// K = B 2^(L-1) / 2 - 1 (15 by default): every column that lies inside the
// coarsest block (Figure 5: "all symmetric pairs of columns are matched").
// A column's cells are, on every level, the cells whose interior overlaps
// the strip, all B rows of them; its vector concatenates their features in
// the order level, cell row, cell left to right, feature (plain
// concatenation, no level weights). Column 0 meets the two middle cells of
// every level (192 values by default); a column beyond the finest block
// meets only the coarser levels that reach it, down to one coarsest cell
// per row (24 values).
//
// Match. Column pair k is column +k of the left image and column -k of the
// right image, both vectors in left-to-right cell order (so at a true offset
// of k w pixels the finest cells of the pair see the same scene points); its
// score is the normalised cross-correlation of the two vectors (mean
// removed, unit length; a vector with RMS below min_feature_rms is flat and
// the pair is left out). Columns that meet exactly the same cells form a
// run and score exactly alike; FixedTies decides how runs rank (fovea.h).
// p is the best candidate, p' the second best, reliable when they are
// adjacent candidates and the pair is textured (two or more defined
// candidates). p_px: the vertex of the parabola through the best
// candidate's score and its two neighbours' at their column centres (pixels),
// kept within half way to either neighbour; the best centre when a
// neighbour is missing or the three points are not concave.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <utility>
#include <vector>

#include "vision/fovea.h"

namespace verge {

struct MatchResult;
struct MatchTrace;

// FixedCell and FixedFoveaLayout are alike FovealCell and FoveaLayout (fovea.h)
// on purpose: the two representations offer the same accessors, each over
// a geometry of its own.
// One cell of the fixed representation.
struct FixedCell {
  int level = 0;
  int row = 0;            // 0..B-1, top to bottom
  int col = 0;            // 0..B-1, left to right
  cv::Rect2d rect;        // full-resolution pixels, pixel k covering [k, k + 1)
};

class FixedFoveaLayout {
 public:
  // Validates `config`; throws InputError (input "image") when `image` is
  // smaller than MinImageSize(config).
  static std::shared_ptr<const FixedFoveaLayout> Create(const FoveaConfig& config, cv::Size image);
  // kFrame: 2 B 2^(L-1) px each way (cells of at least 2 px); kCells: the
  // coarsest block, B cell_px 2^(L-1) px each way.
  static cv::Size MinImageSize(const FoveaConfig& config);

  const FoveaConfig& config() const { return config_; }
  cv::Size image_size() const { return image_size_; }
  cv::Point2d centre() const { return centre_; }
  int cell_width_px() const { return cell_w_; }   // finest level, full-resolution px = column width
  int cell_height_px() const { return cell_h_; }
  int max_column() const { return max_column_; }  // K
  int num_cells() const { return static_cast<int>(cells_.size()); }
  // Index of cell (level, row, col) in cells() and in FixedFovealImage.
  int CellIndex(int level, int row, int col) const;
  const FixedCell& cell(int index) const { return cells_[size_t(index)]; }
  // The cells column k (|k| <= K) meets, in vector order (level, row, left to right).
  const std::vector<int>& ColumnCells(int k) const;
  int ColumnDims(int k) const { return static_cast<int>(ColumnCells(k).size()) * kFeaturesPerCell; }
  // The run of columns meeting exactly column k's cells on the same side of
  // the centre: [first, last], first <= k <= last.
  std::pair<int, int> Run(int k) const;

  struct Plan;  // per-level sampling positions and kernels (fixed_fovea.cpp)
  ~FixedFoveaLayout();
  FixedFoveaLayout(const FixedFoveaLayout&) = delete;
  FixedFoveaLayout& operator=(const FixedFoveaLayout&) = delete;

 private:
  FixedFoveaLayout() = default;
  friend class FixedFovealImage;
  FoveaConfig config_;
  cv::Size image_size_;
  cv::Point2d centre_;
  int cell_w_ = 0, cell_h_ = 0, max_column_ = 0;
  std::vector<FixedCell> cells_;
  std::vector<std::vector<int>> column_cells_;  // k = -K..K
  std::vector<std::pair<int, int>> runs_;       // k = -K..K
  std::vector<Plan> plans_;                     // per level
};

// The fixed foveal representation of one CV_8UC1 image: the six features of
// every cell, computed in the constructor and never again.
class FixedFovealImage {
 public:
  FixedFovealImage(const cv::Mat& gray, std::shared_ptr<const FixedFoveaLayout> layout);

  const FixedFoveaLayout& layout() const { return *layout_; }
  // The kFeaturesPerCell features of cell `index` (FixedFoveaLayout::CellIndex).
  const float* Features(int index) const { return features_.data() + size_t(index) * kFeaturesPerCell; }
  // Column k's vector (ColumnDims(k) values): the features of ColumnCells(k) in order.
  void Column(int k, float* out) const;
  std::vector<float> Column(int k) const;

 private:
  std::shared_ptr<const FixedFoveaLayout> layout_;
  std::vector<float> features_;  // num_cells x 6
};

// The symmetric match of two images foveated with the same layout (the
// file comment). Throws InputError("right image", ...) on different layouts.
MatchResult MatchFixed(const FixedFovealImage& left, const FixedFovealImage& right, MatchTrace* trace = nullptr);

}  // namespace verge
