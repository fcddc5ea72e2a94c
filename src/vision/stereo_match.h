// Symmetric column-wise stereo match on the foveal representation
// (paper section 2, Figure 5). API fixed early so that the simulator and the
// learner can code against it; the implementation is issue 2's.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace verge {

struct FoveaConfig {
  int levels = 4;        // L: number of resolution levels
  int block = 4;         // B: each level is a B x B block of cells
  int cell_px = 8;       // side of a finest-level cell in full-resolution pixels
  int search_px = 64;    // symmetric search range: column centres c in [-search_px, +search_px]
};

struct MatchResult {
  int p_col = 0;          // best column index (0 = image centre; one column = cell_px pixels)
  int p2_col = 0;         // second-best column index
  double p_px = 0.0;      // p refined to signed full-resolution pixels from the image centre
  double column_px = 0;   // width of one column in pixels (= cell_px)
  bool reliable = false;  // the paper's success bit: p and p' adjacent (|p_col - p2_col| == 1)
  double score = 0.0;     // NCC of the best pair
  double score2 = 0.0;    // NCC of the second-best pair
};

}  // namespace verge
