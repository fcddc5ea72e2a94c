#include "vergence/baseline_policies.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace verge {

ThetaTablePolicy::ThetaTablePolicy(std::string name, std::vector<std::pair<double, double>> points)
    : name_(std::move(name)), points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("ThetaTablePolicy " + name_ + ": no calibration points");
  for (const auto& [p, d] : points_) {
    if (!std::isfinite(p) || !std::isfinite(d) || p < 0 || d < 0) {
      throw std::invalid_argument("ThetaTablePolicy " + name_ + ": points must be finite and non-negative");
    }
  }
  std::sort(points_.begin(), points_.end());
}

double InterpolateThetaTable(const std::vector<std::pair<double, double>>& points, double abs_p_px) {
  const double p = std::abs(abs_p_px);
  if (p <= points.front().first) {
    // Below the first point: proportional to it (0 -> 0).
    const auto& [p0, d0] = points.front();
    return p0 > 0 ? d0 * p / p0 : d0;
  }
  if (p >= points.back().first) {
    // Beyond the table: extrapolate the last slope.
    if (points.size() < 2) return points.back().second;
    const auto& [p1, d1] = points[points.size() - 2];
    const auto& [p2, d2] = points.back();
    return p2 > p1 ? d2 + (d2 - d1) / (p2 - p1) * (p - p2) : d2;
  }
  auto it = std::upper_bound(points.begin(), points.end(), std::make_pair(p, -1.0));
  const auto& [pb, db] = *it;
  const auto& [pa, da] = *(it - 1);
  return pb > pa ? da + (db - da) * (p - pa) / (pb - pa) : da;
}

double ThetaTablePolicy::Lookup(double abs_p_px) const { return InterpolateThetaTable(points_, abs_p_px); }

double ThetaTablePolicy::Adjustment(const Observation& obs) {
  return AdjustmentDirection(obs.p_px) * Lookup(obs.p_px);
}

PdPolicy::PdPolicy(double kp, double kd, double focal_px, double max_step_deg)
    : kp_(kp), kd_(kd), focal_px_(focal_px), max_step_deg_(max_step_deg) {
  if (!(focal_px > 0)) throw std::invalid_argument("PdPolicy: focal length must be > 0");
}

double PdPolicy::Adjustment(const Observation& obs) {
  constexpr double kRadToDeg = 180.0 / M_PI;
  const double error_deg = 2.0 * std::atan(obs.p_px / focal_px_) * kRadToDeg;
  const double derivative = have_prev_ ? error_deg - prev_error_deg_ : 0.0;
  prev_error_deg_ = error_deg;
  have_prev_ = true;
  return std::clamp(kp_ * error_deg + kd_ * derivative, -max_step_deg_, max_step_deg_);
}

}  // namespace verge
