// Drive dynamics of one head axis in profile-position mode (CiA 402 mode 1):
// a trapezoidal velocity profile bounded by velocity, acceleration and
// deceleration limits, followed by settling into a small random error band.
//
// Units are the axis' physical units (degrees, deg/s, deg/s^2) and seconds on
// the caller's clock. The CiA 402 drive emulator (src/can) converts to counts.
//
// This header and drive_model.cpp use only the standard library (no OpenCV,
// no DDS) so that the CAN stack and its statically linked kernel test can link
// them (library verge_drive).
#pragma once

#include <cstdint>
#include <random>

namespace verge {

struct DriveLimits {
  double max_velocity = 60.0;   // deg/s
  double max_accel = 400.0;     // deg/s^2
  double max_decel = 400.0;     // deg/s^2
};

// The parts of a move after the trapezoid: settling and reached-position error.
// Documented in docs/SIMULATOR.md ("Drive side"); DefaultVergenceDrive() holds
// the values that reproduce the paper's Table 1 together with the camera side.
//
// Settling time of a move of size |delta| (axis units):
//   settle = settle_base_s + U(0, settle_jitter_s)
//          + [with probability slow_move_probability]  E(|delta|) * U(0,1)^slow_move_tail_exponent
//   E(|delta|) = slow_move_extra_s + stiction_extra_s * exp(-|delta| / stiction_scale)
// The rare slow move is a stiction stall: the axis sticks short of the
// in-position window and the position loop's integrator needs time to break it
// free. Small moves suffer the longest stalls (their initial position error,
// hence drive torque, is smallest), which is what Table 1's maxima show
// (1.64 s and 1.74 s at 0.1 and 0.2 deg, about 1.23 s from 0.5 deg up).
struct SettlingModel {
  double settle_base_s = 0.0;        // always spent settling after the profile ends
  double settle_jitter_s = 0.0;      // + uniform [0, jitter] seconds
  double position_error_sd = 0.0;    // reached position = target + N(0, sd) (deg)
  double slow_move_probability = 0.0;  // a rare slow move (e.g. a stiction recovery)
  double slow_move_extra_s = 0.0;      // + uniform [0, extra] seconds when it happens
  // Additions; the defaults keep the behaviour above.
  double stiction_extra_s = 0.0;        // extra bound for small moves (see E above)
  double stiction_scale = 1.0;          // axis units (deg) over which it decays
  double slow_move_tail_exponent = 1.0; // 1: uniform; > 1: short stalls more common
  // The transmission between the motor (whose encoder the drive reports in
  // 0x6064 and whose target-reached bit it sets) and the load (the camera):
  // docs/SIMULATOR.md "Drive imperfection". The defaults (0) make
  // the load follow the motor exactly.
  //   output(t) = anchor_out + (1 + G) (motor(t) - anchor_motor)
  //   load(t)   = play(output(t), backlash_deg): the load stays put while the
  //               output crosses the dead band after a reversal, then follows
  //               it at a distance backlash_deg / 2
  // G ~ N(0, gain_error_sd) is drawn by the rig once per trial from the
  // trial's seed and set with SetTransmissionGain() at the trial's start pose.
  double backlash_deg = 0.0;   // total play of the transmission (axis units)
  double gain_error_sd = 0.0;  // relative sd of the effective gain (0.03 = 3 %)
};

// Limits and settling of one axis, and the presets of the simulated head.
struct DriveConfig {
  DriveLimits limits;
  SettlingModel settling;
};

// The vergence axis (total vergence angle, deg): fast (250 deg/s, 30000 deg/s^2)
// with a long in-position settle (0.502 s) and the stiction stall above; with
// the camera side (sim/camera_timing.h) and kHostComputeS it reproduces the
// paper's Table 1 and Figure 6 (docs/SIMULATOR.md derives the numbers).
DriveConfig DefaultVergenceDrive();
// Pan and tilt of the platform (moved between trials, not within a cycle).
DriveConfig DefaultPanDrive();
DriveConfig DefaultTiltDrive();

// Duration of a trapezoidal (or triangular) profile over `distance` from rest
// to rest with cruise velocity v, acceleration a and deceleration d (> 0).
double ProfileDurationS(double distance, double v, double a, double d);

class DriveModel {
 public:
  DriveModel(DriveLimits limits, SettlingModel settling, uint64_t seed);
  DriveModel(const DriveConfig& config, uint64_t seed) : DriveModel(config.limits, config.settling, seed) {}

  // Starts a move at clock time `t_s` from where the axis is at `t_s` towards
  // `target`, with profile velocity/accel/decel (clamped to the limits; a
  // non-positive value means the limit). Any move under way is replaced.
  void StartMove(double t_s, double target, double velocity, double accel, double decel);
  // Stops as fast as `decel` allows (quick stop / halt); a non-positive decel means max_decel.
  void Stop(double t_s, double decel);

  // The motor (encoder) side: what the drive reports.
  double Position(double t_s) const;
  double Velocity(double t_s) const;
  // The load side (what the camera's pose is): Position() through the
  // transmission (gain error G and backlash; equal to Position() when both are 0).
  double LoadPosition(double t_s) const;
  // Sets the transmission's gain error G (load travel = (1 + G) x motor
  // travel from here on), anchored at the current motor position: the output
  // returns onto the motor (the previous gain's error does not accumulate from
  // trial to trial; call it with the head at rest), the load keeps its side of
  // the play. The timing draws (settling, stalls) are unchanged by it.
  void SetTransmissionGain(double t_s, double gain_error);
  double transmission_gain() const { return 1.0 + gain_; }
  // True once the profile has ended and the axis has settled (CiA 402 bit 10).
  bool TargetReached(double t_s) const { return t_s >= reached_at_s_; }
  // When TargetReached() becomes true for the current move.
  double reached_at_s() const { return reached_at_s_; }
  double commanded_target() const { return target_; }
  // Sets the position with no motion (power-on, homing).
  void SetPosition(double t_s, double position);

  const DriveLimits& limits() const { return limits_; }
  const SettlingModel& settling() const { return settling_; }

  // What the last StartMove() drew (diagnostics and the timing model):
  // the profile's duration, the settling time, whether it was a slow move.
  double last_motion_s() const { return last_motion_s_; }
  double last_settle_s() const { return last_settle_s_; }
  bool last_move_slow() const { return last_move_slow_; }

 private:
  // The trapezoid: from p0 at t0 with signed direction dir, phases accel/cruise/decel.
  struct Profile {
    double t0 = 0, p0 = 0, v0 = 0;   // start time, position and velocity
    double p_end = 0;                // where the profile ends (target + error)
    double a = 0, d = 0, v = 0;      // accel, decel, cruise speed (magnitudes)
    double t_acc = 0, t_cruise = 0, t_dec = 0;
    int dir = 0;
  };
  static Profile Plan(double t0, double p0, double v0, double p_end, double v, double a, double d);
  double Eval(double t_s, double* velocity) const;
  double OutputAt(double motor) const { return anchor_out_ + (1.0 + gain_) * (motor - anchor_motor_); }
  // Re-anchors the load's play state at t_s (before the profile changes).
  void AnchorLoad(double t_s);

  DriveLimits limits_;
  SettlingModel settling_;
  std::mt19937_64 rng_;
  Profile profile_;
  double target_ = 0.0;
  double reached_at_s_ = 0.0;
  double last_motion_s_ = 0.0;
  double last_settle_s_ = 0.0;
  bool last_move_slow_ = false;
  // Transmission state (see SettlingModel): the gain's anchor, and the load
  // position at the start of the current profile.
  double gain_ = 0.0;
  double anchor_motor_ = 0.0, anchor_out_ = 0.0;
  double load_start_ = 0.0;
};

}  // namespace verge
