// Drive dynamics (issue 3): trapezoidal profile, settling, reached-position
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
