// Vergence policies: Theta(p, p', s_r) -> signed change of the total vergence
// angle in degrees (each camera turns by half of it). Positive converges.
#pragma once

#include <string>

namespace verge {

// What a policy sees at the start of a perception-action cycle.
struct Observation {
  double p_px = 0.0;     // refined best column, signed pixels from the image centre
  int p_col = 0;         // best column
  int p2_col = 0;        // second-best column
  bool reliable = false; // p and p' adjacent
  int s_r = 0;           // ticks left in the budget after this cycle (paper: s_r)
  int executed = 0;      // cycles executed before this one in the trial
  int budget = 0;        // the budget the trial started with
};

// Direction of a vergence adjustment from p_px (section 4.1: the sign of p;
// the system never diverges when the match demands convergence). At
// p_px == 0 exactly the rule is +1 (converge); docs/LEARNING.md explains why
// this is harmless: the smallest action is learned for the central bin.
inline int AdjustmentDirection(double p_px) { return p_px < 0 ? -1 : +1; }

class VergencePolicy {
 public:
  virtual ~VergencePolicy() = default;
  virtual std::string name() const = 0;
  // Called at the start of every trial (a PD controller resets its memory).
  virtual void BeginTrial(int budget) {}
  // The adjustment for this cycle, in degrees of total vergence (signed).
  virtual double Adjustment(const Observation& obs) = 0;
  // Called once at the end of a trial with the final match (learning policies
  // update their Q-table here). `final_valid` false: the final frame was missing.
  virtual void EndTrial(const Observation& final_obs, bool final_valid) {}
};

}  // namespace verge
