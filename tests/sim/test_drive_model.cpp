// Drive dynamics: trapezoidal profile, settling, reached-position
// error, the rare slow move and the presets.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/drive_model.h"

namespace verge {
namespace {

TEST(DriveModelTest, TrapezoidRespectsLimitsAndEndsAtTheTarget) {
  DriveLimits lim{100, 1000, 500};
  DriveModel d(lim, SettlingModel{}, 1);
  d.SetPosition(0, 0);
  d.StartMove(1.0, 20, 0, 0, 0);
  const double t_end = 1.0 + ProfileDurationS(20, 100, 1000, 500);
  EXPECT_NEAR(d.reached_at_s(), t_end, 1e-9);
  EXPECT_NEAR(ProfileDurationS(20, 100, 1000, 500), 0.1 + 0.2 + (20 - 5 - 10) / 100.0, 1e-12);
  double prev = 0;
  for (double t = 1.0; t <= t_end + 0.1; t += 0.001) {
    EXPECT_LE(std::abs(d.Velocity(t)), 100 + 1e-9);
    EXPECT_GE(d.Position(t), prev - 1e-12);
    prev = d.Position(t);
  }
  EXPECT_DOUBLE_EQ(d.Position(t_end + 0.01), 20);
  EXPECT_TRUE(d.TargetReached(t_end));
  EXPECT_FALSE(d.TargetReached(t_end - 0.01));
}

TEST(DriveModelTest, VergencePresetSettlesWithASmallErrorAndRareSlowMoves) {
  DriveModel d(DefaultVergenceDrive(), 3);
  d.SetPosition(0, 10);
  double t = 0, sum_sq = 0;
  int slow = 0;
  const int n = 20000;
  double max_settle_small = 0, max_settle_large = 0;
  for (int i = 0; i < n; ++i) {
    const double delta = (i % 2) ? 0.1 : 5.0;
    const double target = d.commanded_target() + ((i / 2) % 2 ? -delta : delta);
    d.StartMove(t, target, 0, 0, 0);
    t = d.reached_at_s();
    sum_sq += std::pow(d.Position(t) - target, 2);
    slow += d.last_move_slow();
    EXPECT_GE(d.last_settle_s(), DefaultVergenceDrive().settling.settle_base_s);
    (delta < 1 ? max_settle_small : max_settle_large) = std::max(delta < 1 ? max_settle_small : max_settle_large, d.last_settle_s());
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), DefaultVergenceDrive().settling.position_error_sd, 0.002);
  EXPECT_NEAR(double(slow) / n, DefaultVergenceDrive().settling.slow_move_probability, 0.005);
  // Stiction: small moves have the longest stalls.
  EXPECT_GT(max_settle_small, max_settle_large + 0.3);
}

// The transmission: the camera (load) is behind a play of
// backlash_deg and turns (1 + G) times what the motor turns.
TEST(DriveModelTest, BacklashAndGainErrorActOnTheLoadOnly) {
  DriveLimits lim{250, 30000, 30000};
  SettlingModel exact;
  DriveModel e(lim, exact, 1);
  e.SetPosition(0, 5);
  e.StartMove(0, 7, 0, 0, 0);
  for (double t = 0; t < 0.05; t += 0.001) EXPECT_DOUBLE_EQ(e.LoadPosition(t), e.Position(t));  // exact drive

  SettlingModel play;
  play.backlash_deg = 0.2;
  DriveModel d(lim, play, 1);
  d.SetPosition(0, 5);
  d.StartMove(0, 6, 0, 0, 0);  // takes up the play, then trails by 0.1
  EXPECT_DOUBLE_EQ(d.Position(1), 6);
  EXPECT_NEAR(d.LoadPosition(1), 5.9, 1e-12);
  d.StartMove(1, 5.85, 0, 0, 0);  // a reversal smaller than the play: the load stays
  EXPECT_NEAR(d.LoadPosition(2), 5.9, 1e-12);
  d.StartMove(2, 5.5, 0, 0, 0);  // the rest of the play, then it follows 0.1 ahead
  EXPECT_NEAR(d.LoadPosition(3), 5.6, 1e-12);
  d.StartMove(3, 5.0, 0, 0, 0);  // same direction: no play to take up
  EXPECT_NEAR(d.LoadPosition(4), 5.1, 1e-12);
  for (double t = 4; t < 4.05; t += 0.001) {  // during a move the load never leaves the play band
    EXPECT_LE(std::abs(d.LoadPosition(t) - d.Position(t)), 0.1 + 1e-12);
  }

  SettlingModel gain;
  DriveModel g(lim, gain, 1);
  g.SetPosition(0, 10);
  g.SetTransmissionGain(0, 0.05);
  EXPECT_DOUBLE_EQ(g.LoadPosition(0), 10);  // anchored here
  g.StartMove(0, 12, 0, 0, 0);
  EXPECT_NEAR(g.LoadPosition(1), 12.1, 1e-12);  // 2 deg of motor -> 2.1 deg of camera
  EXPECT_DOUBLE_EQ(g.Position(1), 12);          // the encoder side is exact
  g.SetTransmissionGain(1, -0.02);              // next trial: the error does not carry over
  EXPECT_NEAR(g.LoadPosition(1), 12, 1e-12);
  g.StartMove(1, 11, 0, 0, 0);
  EXPECT_NEAR(g.LoadPosition(2), 12 - 0.98, 1e-12);
  // With play, re-anchoring keeps the load on its side of the dead band.
  DriveModel bg(lim, play, 1);
  bg.SetPosition(0, 5);
  bg.StartMove(0, 6, 0, 0, 0);
  bg.SetTransmissionGain(1, 0.03);
  EXPECT_NEAR(bg.LoadPosition(1), 5.9, 1e-12);
  bg.StartMove(1, 7, 0, 0, 0);
  EXPECT_NEAR(bg.LoadPosition(2), 6 + 1.03 - 0.1, 1e-12);
}

TEST(DriveModelTest, PresetsAreSane) {
  for (const DriveConfig& c : {DefaultVergenceDrive(), DefaultPanDrive(), DefaultTiltDrive()}) {
    EXPECT_GT(c.limits.max_velocity, 0);
    EXPECT_GT(c.limits.max_accel, 0);
    EXPECT_GE(c.settling.settle_base_s, 0);
  }
  // The camera side and host leave the vergence drive about 0.5 s: 0.1 deg and
  // 5 deg moves must fit within one frame of each other at their fastest.
  const auto v = DefaultVergenceDrive();
  EXPECT_LT(ProfileDurationS(5, v.limits.max_velocity, v.limits.max_accel, v.limits.max_decel) -
                ProfileDurationS(0.1, v.limits.max_velocity, v.limits.max_accel, v.limits.max_decel),
            1.0 / 30);
}

}  // namespace
}  // namespace verge
