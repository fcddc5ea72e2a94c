// Cycle timing: over 10,000 cycles the minimum per adjustment size
// is within 5 % of the paper's Table 1 and the maximum within 25 %; cycles
// begin at frame times (Figure 6) and the drive side rises with move size.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/camera_timing.h"
#include "sim/drive_model.h"

namespace verge {
namespace {

class Timing : public ::testing::TestWithParam<uint64_t> {};

TEST_P(Timing, TenThousandCyclesReproduceTable1) {
  const uint64_t seed = GetParam();
  CameraTimingConfig cc;
  cc.seed = seed;
  const CameraTiming camera(cc);
  DriveModel drive(DefaultVergenceDrive(), seed + 1);
  const auto samples = SimulateCycles(10000, camera, drive, kHostComputeS, seed + 2);
  const auto stats = SummariseCycles(samples);
  ASSERT_EQ(stats.size(), std::size(kPaperTable1));
  for (size_t i = 0; i < stats.size(); ++i) {
    const auto& s = stats[i];
    const auto& p = kPaperTable1[i];
    SCOPED_TRACE(testing::Message() << "adjustment " << p.adjustment_deg << " deg");
    EXPECT_GT(s.count, 1400);
    EXPECT_NEAR(s.min_s, p.min_s, 0.05 * p.min_s);
    EXPECT_NEAR(s.max_s, p.max_s, 0.25 * p.max_s);
  }
  // Larger adjustments take slightly longer (Figure 6), on average.
  EXPECT_GT(stats.back().mean_s, stats.front().mean_s + 0.01);
  // Most cycles fit the paper's 0.7 s schedule; the rare slow moves do not.
  int over = 0;
  for (const auto& s : samples) over += s.duration_s > 0.7;
  EXPECT_GT(over, 50);
  EXPECT_LT(over, 600);
}
INSTANTIATE_TEST_SUITE_P(Seeds, Timing, ::testing::Values(1, 2, 3));

TEST(CameraTimingTest, CyclesBeginAtFrameTimes) {
  const CameraTiming camera;
  DriveModel drive(DefaultVergenceDrive(), 5);
  const auto samples = SimulateCycles(2000, camera, drive, kHostComputeS, 6);
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    // Frame to frame the duration is a whole number of frames; what the host
    // measures differs from it by the delivery jitter only.
    const double frames = double(samples[i + 1].frame - samples[i].frame) / 30.0;
    EXPECT_NEAR(samples[i].duration_s, frames, camera.config().delivery_jitter_s + 1e-9);
  }
}

TEST(CameraTimingTest, FrameTimesAreAPureFunctionOfTheFrame) {
  CameraTimingConfig cc;
  cc.phase_s = 0.01;
  const CameraTiming camera(cc);
  EXPECT_EQ(camera.FirstFrameStartingAtOrAfter(0.01), 0);
  EXPECT_EQ(camera.FirstFrameStartingAtOrAfter(0.0101), 1);
  EXPECT_EQ(camera.FirstFrameStartingAtOrAfter(0.01 + 1.0 / 30), 1);
  for (int64_t k : {0, 1, 100, 12345}) {
    EXPECT_DOUBLE_EQ(camera.ReadyS(k), camera.ReadyS(k));
    EXPECT_GE(camera.ReadyS(k) - camera.ExposureStartS(k), cc.pipeline_latency_s);
    EXPECT_LE(camera.ReadyS(k) - camera.ExposureStartS(k), cc.pipeline_latency_s + cc.delivery_jitter_s);
  }
}

}  // namespace
}  // namespace verge
