// Foveal multi-resolution representation (paper section 2, Figures 4 and 5).
//
// Level l (0 = finest) is the image subsampled l times by 2 (each pixel the
// mean of a 2 x 2 block of the level below) and holds a B x B block of cells,
// each `cell_px` level pixels on a side, i.e. cell_px * 2^l full-resolution
// pixels. Every block is centred on the same point, so level l covers 2^l times
// the extent of level 0. Each cell holds the responses of six oriented
// Gaussian-derivative filters (after Rao and Ballard 1995), evaluated at the
// cell centre on that level with sigma = sigma_cells * cell_px level pixels:
//
//   0  G1 at   0 deg  (d/dx)          3  G2 at  60 deg
//   1  G1 at  90 deg  (d/dy)          4  G2 at 120 deg
//   2  G2 at   0 deg  (d^2/dx^2)      5  G3 at   0 deg  (d^3/dx^3)
//
// (angles from the +x axis, y pointing down; G2 at 0/60/120 deg is the
// steerable basis of second derivatives). Kernels are scale-normalised
// (order-n kernel times sigma^n) so that every level and order contributes
// comparably, and have zero response to polynomials below their order, so a
// brightness offset never changes a feature. The Gaussian envelope is the
// cell's pooling window: a cell's feature is one filter response at its
// centre, weighted over the cell and its immediate surround.
//
// For the symmetric match (stereo_match.h) the block is slid horizontally:
// FovealImage holds, for every grid-centre offset in the search range, the
// features of the cells that overlap the block's central column. It filters
// only there: one row of responses per cell row and level, over the search
// strip, on a pyramid built only over the region those rows need.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace verge {

// Which symmetric matcher FovealMatcher runs (docs/VISION.md):
//   kDense: the blocks of both images re-centred on every candidate offset
//           (this file's FovealImage; every level registered at every offset);
//   kFixed: the paper's literal reading (fixed_fovea.h): one representation
//           per image on the image-centred grid, columns of its fixed cells.
enum class MatcherKind { kDense, kFixed };
// Where the fixed matcher's levels lie (fixed_fovea.h):
//   kFrame: the coarsest B x B block covers the whole frame (Figure 4's
//           "logarithmic subdivision of an image"): finest cell
//           W / (B 2^(L-1)) x H / (B 2^(L-1)), 16 x 15 px at 512 x 480;
//   kCells: square finest cells of cell_px (8 px: coarsest block 256 px).
enum class FixedLayout { kFrame, kCells };
// How the fixed matcher treats columns that overlap exactly the same cells
// (and so score exactly alike):
//   kGroup:  such a run of columns is one candidate (one measurement),
//            reported as its middle column; p' is the best other run and
//            "adjacent" means the neighbouring run;
//   kCentre: every column is a candidate; of equal scores the column nearer
//            the image centre (then the negative one) ranks first.
enum class FixedTies { kGroup, kCentre };

// "dense" / "fixed", "frame" / "cells", "group" / "centre".
const char* ToString(MatcherKind kind);
const char* ToString(FixedLayout layout);
const char* ToString(FixedTies ties);
// Parse the names above; throw InputError(input, "must be one of ..., got '...'").
// The one parser of the `matcher:` key and the `--matcher` flag.
MatcherKind ParseMatcherKind(std::string_view text, const std::string& input);
FixedLayout ParseFixedLayout(std::string_view text, const std::string& input);
FixedTies ParseFixedTies(std::string_view text, const std::string& input);

struct FoveaConfig {
  MatcherKind matcher = MatcherKind::kDense;
  // The fixed matcher only (docs/VISION.md "The fixed matcher"): level
  // layout, filter sigma as a fraction of a cell's width (the paper's "wide
  // spatial support of the convolution kernels": a feature varies little
  // when the column moves by one cell), and the tie rule. It ignores
  // search_px (every column pair inside the coarsest block is matched, as
  // Figure 5's "all symmetric pairs of columns"), sigma_cells, level_gain
  // (plain concatenation), peak_aligned_columns, column_samples and
  // image_centred_levels; cell_px only with fixed_layout = kCells.
  FixedLayout fixed_layout = FixedLayout::kFrame;
  double fixed_sigma_cells = 1.0;
  FixedTies fixed_ties = FixedTies::kGroup;

  int levels = 4;        // L: number of resolution levels
  int block = 4;         // B: each level is a B x B block of cells
  int cell_px = 8;       // side of a finest-level cell in full-resolution pixels
  int search_px = 64;    // symmetric search range: column centres c in [-search_px, +search_px]
  // Matcher options (defaults documented in docs/VISION.md):
  double sigma_cells = 0.5;       // filter sigma as a fraction of a cell side (4 level px here)
  double min_feature_rms = 0.05;  // a column vector whose RMS (mean removed) is below this is flat
  // docs/VISION.md "Columns counted from the peak": true
  // scores every integer offset and counts the columns from the best one (p'
  // is the best window one, two, ... columns away from the peak), so whether
  // p and p' are adjacent does not depend on where the peak falls inside its
  // column. false: the fixed column grid, each column scored at
  // `column_samples` offsets (the earlier behaviour).
  bool peak_aligned_columns = true;
  int column_samples = 2;  // fixed grid only: offsets scored per column (evenly spaced inside it); 1 = its centre only
  // Weight of level l's features in a column vector: level_gain^l. Above 1
  // the coarse levels, whose responses vary slowly with the offset, count
  // more: the score curve becomes smoother around the best column, so p' is
  // the neighbour when the match is right (the paper's reliability argument,
  // section 4), while the fine levels still place p.
  double level_gain = 1.5;
  // docs/REPRODUCTION.md "Three more attempts": false (the
  // default) slides every level's block with the candidate offset, so a match
  // at 60 px uses the finest level as a match at 0 px does. true: level l
  // contributes to the column pair at offset c only while both of its cells
  // lie inside that level's block centred on the image (|c| <= (B - cells in
  // the column) * cell_px * 2^l / 2, i.e. 8, 16, 32, 64 px by default; the
  // coarsest level always): the resolution available to a candidate falls
  // with its distance from the image centre, as in the paper's Figure 4.
  bool image_centred_levels = false;
};

// Throws InputError("fovea configuration", ...) naming the bad field.
void ValidateFoveaConfig(const FoveaConfig& config);

inline constexpr int kFeaturesPerCell = 6;
// "G1_0", "G1_90", "G2_0", "G2_60", "G2_120", "G3_0".
const char* FeatureName(int feature);

// FovealCell and FoveaLayout are alike FixedCell and FixedFoveaLayout
// (fixed_fovea.h) on purpose: the same accessors, another geometry.
// A cell of the foveal block, in full-resolution pixel coordinates of the image.
struct FovealCell {
  int level = 0;
  int row = 0;          // 0..B-1, top to bottom
  int col = 0;          // 0..B-1, left to right
  cv::Rect2d rect;      // the cell's square
  bool in_column = false;  // overlaps the block's central column (one finest cell wide)
};

// The geometry of the fovea for one configuration and one image size: the
// pyramid region, filter kernels and the per-level response lattices. Built
// once per image size and shared by every FovealImage of that size.
class FoveaLayout {
 public:
  // Throws InputError (input "image") when `image` is smaller than
  // MinImageSize(config) in either direction.
  static std::shared_ptr<const FoveaLayout> Create(const FoveaConfig& config, cv::Size image);
  // The smallest image the fovea, the search range and the filter support fit in.
  static cv::Size MinImageSize(const FoveaConfig& config);

  const FoveaConfig& config() const { return config_; }
  cv::Size image_size() const { return image_size_; }
  // The image centre in pixel-index coordinates (pixel centres at integers):
  // ((W - 1) / 2, (H - 1) / 2). Offsets and p_px are measured from it.
  cv::Point2d centre() const { return centre_; }
  // Largest |grid offset| a FovealImage can be sampled at:
  // search_px + cell_px - 1 (the fine search reaches into the neighbour columns).
  int max_offset_px() const { return max_offset_px_; }
  // Length of one column vector: sum over levels of B rows x (cells overlapping
  // the column) x 6 features; 4 x 4 x 2 x 6 = 192 by default.
  int column_dims() const { return column_dims_; }
  // The first element of the column vector that the match at offset_px uses:
  // 0, or with image_centred_levels the start of the finest level whose
  // image-centred block holds both cells of the pair at that offset.
  int ColumnStart(int offset_px) const;
  // Full-resolution region of the image the pyramid is built over.
  cv::Rect pyramid_region() const { return region_; }

  // Every cell of the B x B block of every level for a block centred at
  // x = centre().x + grid_offset_px (for drawing and documentation).
  std::vector<FovealCell> Cells(double grid_offset_px) const;

  struct Level;  // per-level lattice and kernels (fovea.cpp)

  ~FoveaLayout();
  FoveaLayout(const FoveaLayout&) = delete;
  FoveaLayout& operator=(const FoveaLayout&) = delete;

 private:
  FoveaLayout() = default;
  friend class FovealImage;
  FoveaConfig config_;
  cv::Size image_size_;
  cv::Point2d centre_;
  int max_offset_px_ = 0;
  int column_dims_ = 0;
  std::vector<int> column_start_;  // ColumnStart(o) for o = 0..max_offset_px_
  cv::Rect region_;
  std::vector<Level> levels_;
  // For each grid offset o in [-max, max] and each (level, cell in column):
  // the lattice index and linear-interpolation weight of the cell centre.
  struct Tap {
    int index;
    float weight;
  };
  std::vector<Tap> taps_;  // (2 max + 1) x taps_per_offset_
  int taps_per_offset_ = 0;
};

// The foveal representation of one grayscale image along the horizontal
// search strip (see the file comment).
class FovealImage {
 public:
  // `gray`: CV_8UC1 of layout->image_size(). Filters only the search strip.
  FovealImage(const cv::Mat& gray, std::shared_ptr<const FoveaLayout> layout);

  const FoveaLayout& layout() const { return *layout_; }

  // The column vector (layout().column_dims() floats, order: level, cell row,
  // overlapping cell left to right, feature) of the block centred at
  // x = centre + offset_px, |offset_px| <= max_offset_px(). Levels coarser than
  // 0 are sampled between their 1-level-pixel lattice points by linear interpolation.
  void Column(int offset_px, float* out) const;
  std::vector<float> Column(int offset_px) const;

 private:
  std::shared_ptr<const FoveaLayout> layout_;
  std::vector<float> responses_;  // per level: B rows x lattice points x 6 features
};

}  // namespace verge
