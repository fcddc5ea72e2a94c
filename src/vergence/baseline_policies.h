// Baselines the learned policies are compared with (paper section 5.2 and 4).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "vergence/policy.h"

namespace verge {

// Piecewise-linear interpolation of a Theta table `points` ((|p_px|,
// |delta_deg|) pairs sorted by p, at least one): proportional to the first
// point below it (0 -> 0), linear between points, the last slope extrapolated
// beyond the table. Used by ThetaTablePolicy and by the gain actions on Theta_m.
double InterpolateThetaTable(const std::vector<std::pair<double, double>>& points, double abs_p_px);

// A hand-calibrated table Theta: |p_px| -> |delta theta| (total vergence, deg),
// piecewise linear between calibration points, direction sign(p). Theta_m
// turns the mean of the calibrated p distribution into the fovea, Theta_s
// (conservative) the edge of the distribution (`verge calibrate`).
class ThetaTablePolicy : public VergencePolicy {
 public:
  // `points`: (|p_px|, |delta_deg|) pairs; sorted by p here; at least one.
  ThetaTablePolicy(std::string name, std::vector<std::pair<double, double>> points);
  std::string name() const override { return name_; }
  double Adjustment(const Observation& obs) override;
  double Lookup(double abs_p_px) const;
  const std::vector<std::pair<double, double>>& points() const { return points_; }

 private:
  std::string name_;
  std::vector<std::pair<double, double>> points_;
};

// The traditional closed-loop PD controller (Hansen and Sommer 1996), in the
// discrete perception-action cycle: e_k = the vergence error the match implies,
// 2 atan(p_px / f) in degrees of total vergence; u_k = Kp e_k + Kd (e_k - e_{k-1}).
// Gains are tuned on the simulator (docs/LEARNING.md).
class PdPolicy : public VergencePolicy {
 public:
  PdPolicy(double kp, double kd, double focal_px, double max_step_deg = 10.0);
  std::string name() const override { return "pd"; }
  void BeginTrial(int) override { have_prev_ = false; }
  double Adjustment(const Observation& obs) override;
  double kp() const { return kp_; }
  double kd() const { return kd_; }

 private:
  double kp_, kd_, focal_px_, max_step_deg_;
  bool have_prev_ = false;
  double prev_error_deg_ = 0.0;
};

}  // namespace verge
