// The simulated StereoCamera on an EventLoop.
#include <gtest/gtest.h>

#include <random>

#include "common/event_loop.h"
#include "sim/drive_model.h"
#include "sim/sim_camera.h"

namespace verge {
namespace {

TEST(SimStereoCameraTest, DeliversTheFirstPairExposedAfterTheRequestOnTheVirtualClock) {
  auto loop = EventLoop::MakeVirtual();
  std::mt19937_64 rng(1);
  const Scene scene = Instantiate(DefaultSceneSpec(), rng, 1.5);
  const StereoHead head(scene.head);
  DriveModel verg(DefaultVergenceDrive(), 2);
  verg.SetPosition(0, head.VergenceForDistance(1.5));
  SimStereoCamera cam(*loop, scene, CameraTiming{}, [&](double t) { return HeadPose{0, 0, verg.Position(t)}; }, 3);

  auto pair = cam.WaitForPairExposedAfter(0.05, 1.0);
  ASSERT_TRUE(pair);
  const auto& tm = cam.timing();
  const int64_t k = tm.FirstFrameStartingAtOrAfter(0.05);
  EXPECT_EQ(pair->sequence, uint64_t(k));
  EXPECT_GE(tm.ExposureStartS(k), 0.05);
  EXPECT_DOUBLE_EQ(pair->exposure_s, tm.MidExposureS(k));
  EXPECT_DOUBLE_EQ(pair->ready_s, tm.ReadyS(k));
  EXPECT_DOUBLE_EQ(loop->Now(), pair->ready_s);
  EXPECT_EQ(pair->left.size(), cv::Size(512, 480));
  ASSERT_TRUE(cam.last_truth());
  EXPECT_NEAR(cam.last_truth()->vergence_error_deg, 0, 0.1);

  // A move under way at exposure is seen where the axis is at mid-exposure.
  verg.StartMove(loop->Now(), head.VergenceForDistance(1.5) + 2.0, 0, 0, 0);
  const double done = verg.reached_at_s();
  pair = cam.WaitForPairExposedAfter(done, done + 1.0);
  ASSERT_TRUE(pair);
  EXPECT_GE(pair->exposure_s, done);
  EXPECT_NEAR(cam.last_truth()->vergence_error_deg, -2.0, 0.1);

  // A deadline before the frame is ready: nullopt, clock at the deadline.
  const double now = loop->Now();
  EXPECT_FALSE(cam.WaitForPairExposedAfter(now, now + 0.01));
  EXPECT_DOUBLE_EQ(loop->Now(), now + 0.01);
}

TEST(SimStereoCameraTest, RunsInRealTimeToo) {
  auto loop = EventLoop::MakeReal(20.0);  // 20 x faster than the wall clock
  std::mt19937_64 rng(1);
  const Scene scene = Instantiate(DefaultSceneSpec(), rng, 2.0);
  SimStereoCamera cam(*loop, scene, CameraTiming{}, [](double) { return HeadPose{0, 0, 4}; }, 3);
  const double t0 = loop->Now();
  const auto pair = cam.WaitForPairExposedAfter(t0 + 0.2, t0 + 2.0);
  ASSERT_TRUE(pair);
  EXPECT_GE(loop->Now(), pair->ready_s - 1e-3);
  EXPECT_GE(pair->exposure_s, t0 + 0.2);
}

}  // namespace
}  // namespace verge
