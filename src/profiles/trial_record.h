// One evaluated trial: what the executor measured (the learner's view) and the
// simulator's ground truth (evaluation only; the learner never sees it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace verge {

struct TrialRecord {
  std::string policy;
  int budget = 0;              // cycles granted (k)
  int executed = 0;            // cycles executed
  int dropped = 0;             // cycles dropped at their tick
  bool final_valid = false;    // the final stereo match had a valid frame
  bool success = false;        // the paper's success: final p and p' adjacent
  int final_p_col = 0;         // final best column
  double final_p_px = 0.0;     // final refined p in pixels
  double column_px = 0.0;      // the final match's column width (px; 0: no valid final match)
  double true_error_deg = 0.0; // ground truth: total vergence error at the end
  double true_offset_px = 0.0; // ground truth: per-image offset of the target at the end
  std::string scene_class;
  // The trial's world (everything in it derives from `seed`): its index in
  // the policy's trials, the seed, the texture in the class' pool and the
  // photograph of a photo class (else ""), the target's distance and the
  // starting error as commanded (deg of total vergence).
  int64_t trial = 0;
  uint64_t seed = 0;
  int texture_index = 0;
  std::string photo;
  double distance_m = 0.0;
  double start_error_deg = 0.0;
  // The state the trial started in (its first valid observation): the |p|
  // bin of learning/q_learning.h's default quantiser and the neighbour bit;
  // -1 when no cycle saw a valid frame. Conditional profiles group by it.
  int start_p_bin = -1;
  bool start_neighbours = false;
  std::vector<double> cycle_durations_s;  // executed cycles, acquisition to move completion
  std::vector<double> cycle_actions_deg;  // |adjustment| of each executed cycle
};

}  // namespace verge
