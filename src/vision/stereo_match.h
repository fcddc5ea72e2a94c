// Symmetric column-wise stereo match on the foveal representation
// (paper section 2, Figure 5). FoveaConfig and MatchResult are the API the
// simulator and the learner code against.
//
// Geometry and sign convention. Offsets are full-resolution pixels from the
// image centre ((W - 1) / 2, (H - 1) / 2), positive to the right (+x). For a
// candidate offset c the left image's foveal block is centred at x = cx + c
// and the right image's at x = cx - c (symmetric vergence, Figure 2); the
// match scores the two central columns. So
//
//   p_px > 0: the best-matching feature lies p_px pixels to the right of the
//             centre in the left image and p_px pixels to the left of the
//             centre in the right image: the cameras must converge (increase
//             the vergence angle). A feature at infinity seen by parallel
//             cameras has p_px = 0; a nearer one has p_px > 0.
//   p_px < 0: the cameras must diverge.
//
// The simulator defines the true per-image offset with the same sign: a
// world point imaged at x = cx + s in the left image and x = cx - s in the
// right image has true offset s (disparity x_left - x_right = 2 s).
//
// The match, step by step (FoveaConfig::peak_aligned_columns = true, the
// the default):
//  1. Coarse: score the symmetric pair by the normalised cross-correlation
//     (NCC) of the two concatenated column vectors (fovea.h) at every integer
//     offset c in [-R - 1, R + 1], R = K * cell_px + cell_px / 2 - 1,
//     K = search_px / cell_px (-68..68 by default). The peak c* is the best
//     offset in [-R, R]; p_col = lround(c* / cell_px), the column nearest to it.
//  2. Columns are counted from the peak: window j holds the offsets whose
//     distance from c* rounds (half away from zero) to j columns; p2_col =
//     p_col + j2, where window j2 != 0 has the best score (its best offset's).
//     reliable (the paper's success bit, section 3 and 5.1): |j2| == 1, i.e.
//     |p_col - p2_col| == 1, and the image has texture (`textured`). Whatever
//     the peak's phase inside its column, p' competes against the peak's own
//     shoulder cell_px / 2 .. 3 cell_px / 2 - 1 px away (with a fixed grid a
//     centred peak's neighbours were scored 6 px from it and lost to distant
//     columns more often: converging made the bit worse). Whether |p_col| <= 1
//     (the outcome the bit predicts) is a separate question the caller asks.
//  3. Refinement: a parabola through c* and its two neighbours gives p_px
//     (sub-pixel; |p_px| <= R + 0.5).
// With peak_aligned_columns = false (the earlier fixed grid): each column
// k in [-K, K] is scored at `column_samples` offsets evenly spaced inside it
// (default 2: c = k * cell_px -+ cell_px / 4; 1: the column centre only, as in
// the paper), p_col is the best column, p2_col the second best, reliable when
// they are adjacent; the fine search scores every integer c within
// cell_px - 1 of the best sample offset of column p_col and fits the parabola.
//
// With FoveaConfig::matcher = kFixed the match is the paper's literal one
// (fixed_fovea.h): both results come as the same MatchResult, p_col and
// p2_col then counted in columns of column_px = the fixed layout's finest
// cell width, and the trace holding one score per column (its run's) and
// no fine search.
//
// A column vector whose RMS (mean removed) is below min_feature_rms (grey
// levels, scale-normalised derivative units) is flat: its NCC is undefined and
// the column is left out. With fewer than two defined columns the image pair
// is not textured: p_col = p2_col = 0, p_px = 0, scores 0, not reliable.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "vision/fixed_fovea.h"
#include "vision/fovea.h"

namespace verge {

struct MatchResult {
  int p_col = 0;          // best column index (0 = image centre; one column = cell_px pixels)
  int p2_col = 0;         // second-best column index
  double p_px = 0.0;      // p refined to signed full-resolution pixels from the image centre
  double column_px = 0;   // width of one column in pixels (= cell_px)
  bool reliable = false;  // the paper's success bit: p and p' adjacent (|p_col - p2_col| == 1;
                          // fixed matcher with FixedTies::kGroup: adjacent runs of columns)
  double score = 0.0;     // NCC of the best pair
  double score2 = 0.0;    // NCC of the second-best pair
  // Matcher options:
  bool textured = false;  // at least two columns had feature vectors above min_feature_rms
};

// The score curves behind a MatchResult (for plots, drawings and tests).
struct MatchTrace {
  std::vector<int> columns;         // -K..K
  std::vector<double> scores;       // score per column (best of its samples); NaN where flat
  std::vector<int> sample_offsets_px;  // every coarse sample offset, column by column
  std::vector<double> sample_scores;   // NCC per sample offset; NaN where flat
  std::vector<int> fine_offsets_px; // integer offsets of the fine search
  std::vector<double> fine_scores;  // NCC per fine offset; NaN where flat
};

class FovealMatcher {
 public:
  // Validates `config` (InputError "fovea configuration: ..." on a bad field).
  explicit FovealMatcher(const FoveaConfig& config = {});

  const FoveaConfig& config() const { return config_; }

  // The layout for one image size; cached (thread-safe, shared by copies of
  // this matcher), built on first use of a size.
  // Throws InputError ("image: is WxH, too small ...") below MinImageSize().
  std::shared_ptr<const FoveaLayout> Layout(cv::Size image) const;
  // The same for the fixed representation (used whatever config().matcher says).
  std::shared_ptr<const FixedFoveaLayout> FixedLayoutFor(cv::Size image) const;
  // The smallest image the configured matcher works on.
  cv::Size MinImageSize() const;

  // The dense / fixed foveal representation of one CV_8UC1 image.
  FovealImage Foveate(const cv::Mat& gray) const;
  FixedFovealImage FoveateFixed(const cv::Mat& gray) const;

  // Foveates both images with the configured matcher and matches them. Both CV_8UC1, the same size, at
  // least MinImageSize(). Throws InputError naming "left image" or
  // "right image" on an empty image, a wrong type, a size mismatch or a size
  // too small. Thread-safe.
  MatchResult Match(const cv::Mat& left_gray, const cv::Mat& right_gray, MatchTrace* trace = nullptr) const;
  // Matches two foveated images of the same layout (dense; fixed: MatchFixed).
  MatchResult Match(const FovealImage& left, const FovealImage& right, MatchTrace* trace = nullptr) const;
  MatchResult Match(const FixedFovealImage& left, const FixedFovealImage& right, MatchTrace* trace = nullptr) const {
    return MatchFixed(left, right, trace);
  }

 private:
  struct LayoutCache {
    std::mutex mutex;
    std::shared_ptr<const FoveaLayout> layout;
    std::shared_ptr<const FixedFoveaLayout> fixed;
  };
  FoveaConfig config_;
  std::shared_ptr<LayoutCache> cache_ = std::make_shared<LayoutCache>();  // copies share it
};

}  // namespace verge
