// ClockSkewMonitor (src/dds/clock_skew.h) on synthetic timestamps: no DDS,
// no clock, deterministic.
#include "dds/clock_skew.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "common/error.h"

namespace verge::dds {
namespace {

const ClockSkewStream kGrants{"scheduler", "verge/cycle_grant", "issued_at_unix_s", 0.0};
const ClockSkewStream kFrames{"camera", "verge/stereo_frame", "exposure_unix_s", 0.5};
const ClockSkewStream kProfiles{"vergence", "verge/performance_profile", "computed_at_unix_s", kOnlyFutureStamps};

struct Recorder {
  std::vector<std::pair<ClockSkewStream, ClockSkewEstimate>> warnings;
  void Attach(ClockSkewMonitor& m) {
    m.OnWarning([this](const ClockSkewStream& s, const ClockSkewEstimate& e, double) { warnings.emplace_back(s, e); });
  }
};

TEST(ClockSkew, SynchronisedPeerWithDeliveryJitterNeverWarns) {
  ClockSkewMonitor m;  // default tolerance 20 ms
  Recorder r;
  r.Attach(m);
  // 0.1 ms delivery with occasional 15-80 ms scheduling delays on a loaded host.
  double t = 1000.0;
  for (int i = 0; i < 2000; ++i, t += 0.1) {
    const double delay = (i % 7 == 3) ? 0.015 + 0.065 * ((i * 37) % 11) / 10.0 : 0.0001 + 0.00005 * (i % 3);
    m.Observe(kGrants, t - delay, t);
  }
  EXPECT_TRUE(r.warnings.empty());
  const auto e = m.Estimate("scheduler", "verge/cycle_grant", "issued_at_unix_s");
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->offset_s, 0.0001, 1e-9);  // the minimum, not the mean
  EXPECT_NEAR(e->skew_s, 0.0001, 1e-9);  // delivery itself (max_delay_s 0 allows none beyond it)
  EXPECT_TRUE(e->within);
  EXPECT_EQ(e->samples, 2000u);
  EXPECT_EQ(m.warnings(), 0u);
}

TEST(ClockSkew, StampsFromTheFutureWarnAtOnce) {
  ClockSkewMonitor m;
  Recorder r;
  r.Attach(m);
  EXPECT_TRUE(m.Observe(kGrants, 101.0, 100.0002));  // stamped 1 s ahead: the first sample suffices
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].first.peer, "scheduler");
  EXPECT_NEAR(r.warnings[0].second.offset_s, -0.9998, 1e-9);
  EXPECT_NEAR(r.warnings[0].second.skew_s, -0.9998, 1e-9);
  EXPECT_FALSE(r.warnings[0].second.within);
}

TEST(ClockSkew, PeerBehindNeedsMinSamples) {
  ClockSkewOptions o;
  o.min_samples = 3;
  ClockSkewMonitor m(o);
  Recorder r;
  r.Attach(m);
  // Every grant stamped 50 ms before its receipt: the scheduler's clock runs 50 ms behind.
  EXPECT_FALSE(m.Observe(kGrants, 10.0 - 0.05, 10.0));
  EXPECT_FALSE(m.Observe(kGrants, 11.0 - 0.05, 11.0));
  EXPECT_TRUE(m.Observe(kGrants, 12.0 - 0.05, 12.0));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NEAR(r.warnings[0].second.skew_s, 0.05, 1e-9);
  // One fast delivery proves the clocks closer than 50 ms: the minimum drops.
  m.Observe(kGrants, 13.0 - 0.0002, 13.0);
  EXPECT_TRUE(m.Estimate("scheduler", "verge/cycle_grant", "issued_at_unix_s")->within);
}

// Alike WindowForgetsOldSamples on purpose: each case spells out the options it tests.
TEST(ClockSkew, WithinToleranceBothWays) {
  ClockSkewOptions o;
  o.tolerance_s = 0.005;
  o.min_samples = 1;
  ClockSkewMonitor m(o);
  Recorder r;
  r.Attach(m);
  m.Observe(kGrants, 1.004, 1.0);        // 4 ms ahead: within 5 ms
  m.Observe({"b", "t", "f", 0.0}, 1.0, 1.0049);  // 4.9 ms behind
  EXPECT_TRUE(r.warnings.empty());
  m.Observe({"c", "t", "f", 0.0}, 1.0, 1.0051);  // 5.1 ms behind
  m.Observe({"d", "t", "f", 0.0}, 1.0051, 1.0);  // 5.1 ms ahead
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0].first.peer, "c");
  EXPECT_EQ(r.warnings[1].first.peer, "d");
}

TEST(ClockSkew, FramesAllowTheirPipelineLatency) {
  ClockSkewMonitor m;
  Recorder r;
  r.Attach(m);
  // 67 ms camera pipeline: normal for frames (max_delay 0.5 s).
  for (int i = 0; i < 100; ++i) m.Observe(kFrames, i / 30.0, i / 30.0 + 0.0667);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_NEAR(m.Estimate("camera", "verge/stereo_frame", "exposure_unix_s")->offset_s, 0.0667, 1e-9);
  // A camera host 1 s behind: frames look 1.07 s old.
  for (int i = 100; i < 110; ++i) m.Observe(kFrames, i / 30.0 - 1.0, i / 30.0 + 0.0667);
  EXPECT_TRUE(r.warnings.empty());  // the window still holds the good frames (min)
  for (int i = 0; i < 750; ++i) m.Observe(kFrames, 10 + i / 30.0 - 1.0, 10 + i / 30.0 + 0.0667);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NEAR(r.warnings[0].second.skew_s, 1.0667 - 0.5, 1e-6);
}

TEST(ClockSkew, OldStampsOfTransientLocalProfilesAreNotSkew) {
  ClockSkewMonitor m;
  Recorder r;
  r.Attach(m);
  for (int i = 0; i < 10; ++i) m.Observe(kProfiles, 100.0, 3700.0 + i);  // computed an hour before we joined
  EXPECT_TRUE(r.warnings.empty());
  m.Observe(kProfiles, 3800.5, 3800.0);  // but a profile from the future is
  EXPECT_EQ(r.warnings.size(), 1u);
}

TEST(ClockSkew, WarningsAreRateLimitedPerStreamAndCounted) {
  ClockSkewOptions o;
  o.warn_interval_s = 10.0;
  ClockSkewMonitor m(o);
  Recorder r;
  r.Attach(m);
  for (int i = 0; i < 100; ++i) m.Observe(kGrants, i * 0.5 + 1.0, i * 0.5);  // 1 s ahead, 50 s of grants
  // Warnings at 0, 10, 20, 30, 40 s.
  EXPECT_EQ(r.warnings.size(), 5u);
  const auto e = m.Estimate("scheduler", "verge/cycle_grant", "issued_at_unix_s");
  EXPECT_EQ(e->beyond, 100u);
  EXPECT_EQ(e->warnings, 5u);
  // Another stream has its own limit.
  m.Observe({"task_a", "verge/task_outcome", "finished_at_unix_s", 0.0}, 26.0, 25.0);
  EXPECT_EQ(r.warnings.size(), 6u);
  EXPECT_EQ(m.warnings(), 6u);
}

// Alike WithinToleranceBothWays on purpose: each case spells out the options it tests.
TEST(ClockSkew, WindowForgetsOldSamples) {
  ClockSkewOptions o;
  o.window_s = 30.0;
  o.min_samples = 1;
  ClockSkewMonitor m(o);
  Recorder r;
  r.Attach(m);
  m.Observe(kGrants, 0.0 - 0.0001, 0.0);  // one fast delivery at t = 0
  for (int i = 1; i <= 25; ++i) m.Observe(kGrants, i - 0.1, i);  // then the scheduler's clock steps 100 ms back
  EXPECT_TRUE(r.warnings.empty());  // the fast one is still in the window
  for (int i = 26; i <= 35; ++i) m.Observe(kGrants, i - 0.1, i);
  ASSERT_EQ(r.warnings.size(), 1u);  // at t = 30.x it left the window
  EXPECT_NEAR(r.warnings[0].second.offset_s, 0.1, 1e-9);
}

TEST(ClockSkew, RecoversWhenTheOffsetReturns) {
  ClockSkewOptions o;
  o.window_s = 5.0;
  ClockSkewMonitor m(o);
  Recorder r;
  r.Attach(m);
  m.Observe(kGrants, 2.0, 1.0);
  EXPECT_FALSE(m.Estimate("scheduler", "verge/cycle_grant", "issued_at_unix_s")->within);
  for (int i = 0; i < 20; ++i) m.Observe(kGrants, 10.0 + i - 0.0001, 10.0 + i);
  EXPECT_TRUE(m.Estimate("scheduler", "verge/cycle_grant", "issued_at_unix_s")->within);
  EXPECT_EQ(r.warnings.size(), 1u);
}

TEST(ClockSkew, ZeroToleranceIsOffAndBadInputIsIgnored) {
  ClockSkewOptions o;
  o.tolerance_s = 0;
  ClockSkewMonitor off(o);
  EXPECT_FALSE(off.Observe(kGrants, 100.0, 1.0));
  EXPECT_EQ(off.samples(), 0u);
  ClockSkewMonitor m;
  EXPECT_FALSE(m.Observe(kGrants, std::nan(""), 1.0));
  EXPECT_FALSE(m.Observe(kGrants, 1.0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(m.samples(), 0u);
}

TEST(ClockSkew, SummaryNamesEveryStream) {
  ClockSkewMonitor m;
  m.Observe(kGrants, 1.0, 1.0001);
  m.Observe(kFrames, 1.0, 1.07);
  const auto lines = m.Summary();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("camera:verge/stereo_frame.exposure_unix_s offset_ms=70.000"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("scheduler:verge/cycle_grant.issued_at_unix_s offset_ms=0.100 samples=1"), std::string::npos)
      << lines[1];
}

TEST(ClockSkew, ObserveFromManyThreads) {
  ClockSkewMonitor m;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&m, t] {
      for (int i = 0; i < 1000; ++i) m.Observe({"p" + std::to_string(t), "x", "y", 0.0}, i, i + 0.0001);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(m.samples(), 4000u);
  EXPECT_EQ(m.warnings(), 0u);
}

TEST(ClockSkew, ToleranceChecks) {
  EXPECT_EQ(CheckClockSkewTolerance(0.0, "x"), 0.0);
  EXPECT_EQ(CheckClockSkewTolerance(0.02, "x"), 0.02);
  EXPECT_THROW(CheckClockSkewTolerance(-1, "x"), InputError);
  EXPECT_THROW(CheckClockSkewTolerance(1e-6, "x"), InputError);
  EXPECT_THROW(CheckClockSkewTolerance(std::nan(""), "x"), InputError);
  EXPECT_THROW(CheckClockSkewTolerance(100, "x"), InputError);
}

}  // namespace
}  // namespace verge::dds
