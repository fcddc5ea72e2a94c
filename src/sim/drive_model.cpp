#include "sim/drive_model.h"

#include <algorithm>
#include <cmath>

namespace verge {

DriveConfig DefaultVergenceDrive() {
  DriveConfig c;
  c.limits.max_velocity = 250.0;   // deg/s of total vergence
  c.limits.max_accel = 30000.0;    // deg/s^2
  c.limits.max_decel = 30000.0;
  c.settling.settle_base_s = 0.502;   // command latency + in-position dwell + servo settling
  c.settling.settle_jitter_s = 0.010;
  c.settling.position_error_sd = 0.02;  // deg of total vergence (about 0.1 px per image)
  c.settling.slow_move_probability = 0.03;
  c.settling.slow_move_extra_s = 0.35;
  c.settling.stiction_extra_s = 1.0;
  c.settling.stiction_scale = 0.3;
  c.settling.slow_move_tail_exponent = 1.5;
  return c;
}

DriveConfig DefaultPanDrive() {
  DriveConfig c;
  c.limits.max_velocity = 120.0;
  c.limits.max_accel = 1200.0;
  c.limits.max_decel = 1200.0;
  c.settling.settle_base_s = 0.10;
  c.settling.settle_jitter_s = 0.02;
  c.settling.position_error_sd = 0.02;
  return c;
}

DriveConfig DefaultTiltDrive() {
  DriveConfig c = DefaultPanDrive();
  c.limits.max_velocity = 90.0;
  c.limits.max_accel = 900.0;
  c.limits.max_decel = 900.0;
  return c;
}

double ProfileDurationS(double distance, double v, double a, double d) {
  distance = std::abs(distance);
  if (distance <= 0) return 0.0;
  const double d_acc = v * v / (2 * a), d_dec = v * v / (2 * d);
  if (d_acc + d_dec >= distance) {
    const double vp = std::sqrt(2 * distance * a * d / (a + d));
    return vp / a + vp / d;
  }
  return v / a + v / d + (distance - d_acc - d_dec) / v;
}

DriveModel::DriveModel(DriveLimits limits, SettlingModel settling, uint64_t seed)
    : limits_(limits), settling_(settling), rng_(seed) {}

double DriveModel::LoadPosition(double t_s) const {
  const double out = OutputAt(Position(t_s));
  const double half = 0.5 * settling_.backlash_deg;
  if (half <= 0) return out;
  // Play: during a monotone profile in direction dir the load stays where it
  // was until the output has taken up the dead band, then trails it by half of it.
  return profile_.dir > 0 ? std::max(load_start_, out - half) : std::min(load_start_, out + half);
}

void DriveModel::AnchorLoad(double t_s) { load_start_ = LoadPosition(t_s); }

void DriveModel::SetTransmissionGain(double t_s, double gain_error) {
  // The scale restarts at the current pose: the output is put back on the
  // motor (the error of the previous gain does not carry over); the load keeps
  // its side of the play.
  const double load = LoadPosition(t_s);
  const double motor = Position(t_s);
  const double half = 0.5 * settling_.backlash_deg;
  anchor_motor_ = anchor_out_ = motor;
  gain_ = gain_error;
  load_start_ = std::clamp(load, motor - half, motor + half);
}

DriveModel::Profile DriveModel::Plan(double t0, double p0, double v0, double p_end, double v, double a, double d) {
  // Plans a trapezoid that starts at rest. Simplification: a set-point that
  // replaces a move under way restarts from zero velocity (v0 is ignored).
  Profile pr;
  pr.t0 = t0;
  pr.p0 = p0;
  pr.v0 = 0;
  pr.p_end = p_end;
  pr.a = a;
  pr.d = d;
  const double dist = std::abs(p_end - p0);
  pr.dir = (p_end >= p0) ? 1 : -1;
  if (dist <= 0) return pr;
  // Triangular if the cruise speed is never reached.
  const double d_acc = v * v / (2 * a), d_dec = v * v / (2 * d);
  if (d_acc + d_dec >= dist) {
    const double vp = std::sqrt(2 * dist * a * d / (a + d));
    pr.v = vp;
    pr.t_acc = vp / a;
    pr.t_dec = vp / d;
    pr.t_cruise = 0;
  } else {
    pr.v = v;
    pr.t_acc = v / a;
    pr.t_dec = v / d;
    pr.t_cruise = (dist - d_acc - d_dec) / v;
  }
  (void)v0;
  return pr;
}

double DriveModel::Eval(double t_s, double* velocity) const {
  const Profile& p = profile_;
  double t = t_s - p.t0;
  double s = 0, vel = 0;
  if (t <= 0) {
    s = 0;
    vel = 0;
  } else if (t < p.t_acc) {
    s = 0.5 * p.a * t * t;
    vel = p.a * t;
  } else if (t < p.t_acc + p.t_cruise) {
    s = 0.5 * p.a * p.t_acc * p.t_acc + p.v * (t - p.t_acc);
    vel = p.v;
  } else if (t < p.t_acc + p.t_cruise + p.t_dec) {
    const double td = t - p.t_acc - p.t_cruise;
    s = 0.5 * p.a * p.t_acc * p.t_acc + p.v * p.t_cruise + p.v * td - 0.5 * p.d * td * td;
    vel = p.v - p.d * td;
  } else {
    if (velocity) *velocity = 0;
    return p.p_end;
  }
  if (velocity) *velocity = p.dir * vel;
  return p.p0 + p.dir * s;
}

double DriveModel::Position(double t_s) const { return Eval(t_s, nullptr); }

double DriveModel::Velocity(double t_s) const {
  double v = 0;
  Eval(t_s, &v);
  return v;
}

void DriveModel::StartMove(double t_s, double target, double velocity, double accel, double decel) {
  const double v = (velocity > 0) ? std::min(velocity, limits_.max_velocity) : limits_.max_velocity;
  const double a = (accel > 0) ? std::min(accel, limits_.max_accel) : limits_.max_accel;
  const double d = (decel > 0) ? std::min(decel, limits_.max_decel) : limits_.max_decel;
  const double p0 = Position(t_s);
  AnchorLoad(t_s);
  double err = 0;
  if (settling_.position_error_sd > 0) err = std::normal_distribution<double>(0, settling_.position_error_sd)(rng_);
  target_ = target;
  profile_ = Plan(t_s, p0, Velocity(t_s), target + err, v, a, d);
  double settle = settling_.settle_base_s;
  if (settling_.settle_jitter_s > 0) settle += std::uniform_real_distribution<double>(0, settling_.settle_jitter_s)(rng_);
  last_move_slow_ = false;
  if (settling_.slow_move_probability > 0 &&
      std::uniform_real_distribution<double>(0, 1)(rng_) < settling_.slow_move_probability) {
    const double bound = settling_.slow_move_extra_s +
                         settling_.stiction_extra_s * std::exp(-std::abs(target - p0) / settling_.stiction_scale);
    const double u = std::uniform_real_distribution<double>(0, 1)(rng_);
    settle += bound * std::pow(u, settling_.slow_move_tail_exponent);
    last_move_slow_ = true;
  }
  last_motion_s_ = profile_.t_acc + profile_.t_cruise + profile_.t_dec;
  last_settle_s_ = settle;
  reached_at_s_ = t_s + last_motion_s_ + settle;
}

void DriveModel::Stop(double t_s, double decel) {
  const double d = (decel > 0) ? std::min(decel, limits_.max_decel) : limits_.max_decel;
  double v = 0;
  const double p = Eval(t_s, &v);
  const double stop_dist = v * v / (2 * d);
  AnchorLoad(t_s);
  const double p_end = p + (v >= 0 ? stop_dist : -stop_dist);
  Profile pr;
  pr.t0 = t_s;
  pr.p0 = p;
  pr.p_end = p_end;
  pr.a = d;
  pr.d = d;
  pr.dir = (v >= 0) ? 1 : -1;
  pr.v = std::abs(v);
  pr.t_acc = 0;
  pr.t_cruise = 0;
  pr.t_dec = std::abs(v) / d;
  profile_ = pr;
  target_ = p_end;
  reached_at_s_ = t_s + pr.t_dec;
}

void DriveModel::SetPosition(double t_s, double position) {
  anchor_motor_ = anchor_out_ = load_start_ = position;  // homing: the load is where the motor is
  profile_ = Profile{};
  profile_.t0 = t_s;
  profile_.p0 = position;
  profile_.p_end = position;
  target_ = position;
  reached_at_s_ = t_s;
}

}  // namespace verge
