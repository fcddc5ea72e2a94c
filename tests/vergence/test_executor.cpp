// Executor semantics with a scripted camera and axis (unit-test doubles; the
// real path is tested in tests/harness with the simulator and CAN stack).
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "common/event_loop.h"
#include "learning/learned_policy.h"
#include "vergence/executor.h"

namespace verge {
namespace {

// Frames every 1/30 s; the world: p_px = gain * (target - vergence).
class FakeWorld : public StereoCamera, public HeadAxis {
 public:
  explicit FakeWorld(EventLoop& loop) : loop_(loop) {}
  std::optional<StereoPair> WaitForPairExposedAfter(double t_s, double deadline_s) override {
    if (frames_missing) {
      loop_.RunUntil([] { return false; }, deadline_s);
      return std::nullopt;
    }
    const double frame = 1.0 / 30.0;
    const double exposure = std::ceil(t_s / frame - 1e-9) * frame;
    const double ready = exposure + 0.05;
    if (ready > deadline_s) {
      loop_.RunUntil([] { return false; }, deadline_s);
      return std::nullopt;
    }
    loop_.RunUntil([] { return false; }, ready);
    StereoPair p;
    p.left = cv::Mat(8, 8, CV_8U, cv::Scalar(black ? 0 : 100));
    cv::randu(p.left, 20, 200);
    if (black) p.left.setTo(0);
    p.right = p.left.clone();
    p.exposure_s = exposure;
    p.ready_s = ready;
    last_vergence = PositionAt(exposure);
    last_ = p;
    return p;
  }
  double PositionAt(double t) const { return (t >= move_end_) ? target_ : start_ + (target_ - start_) * (t - move_begin_) / (move_end_ - move_begin_); }

  const std::string& name() const override { return name_; }
  AxisResult Boot() override { return AxisResult::kOk; }
  AxisResult Enable(double) override { return AxisResult::kOk; }
  AxisResult Recover(double) override { return injected_fault ? AxisResult::kFault : AxisResult::kOk; }
  AxisResult Disable(double) override { return AxisResult::kOk; }
  AxisResult MoveTo(double angle_deg, bool relative, double) override {
    ++moves;
    start_ = PositionAt(loop_.Now());
    target_ = relative ? target_ + angle_deg : angle_deg;
    move_begin_ = loop_.Now();
    move_end_ = loop_.Now() + (move_durations.empty() ? 0.5 : move_durations.front());
    if (!move_durations.empty()) move_durations.pop_front();
    const double end = move_end_;
    loop_.CallAt(end, [this, end] {
      if (end == move_end_ && cb_) {
        auto cb = std::move(cb_);
        cb_ = nullptr;
        cb();
      }
    });
    return AxisResult::kOk;
  }
  AxisResult WaitTargetReached(double timeout_s) override {
    return loop_.RunUntil([&] { return target_reached(); }, loop_.Now() + timeout_s) ? AxisResult::kOk : AxisResult::kTimeout;
  }
  void OnTargetReached(std::function<void()> cb) override {
    cb_ = std::move(cb);
    if (cb_ && target_reached()) {
      auto c = std::move(cb_);
      cb_ = nullptr;
      c();
    }
  }
  bool target_reached() const override { return loop_.Now() >= move_end_; }
  double actual_position_deg() const override { return PositionAt(loop_.Now()); }
  std::optional<AxisFault> fault() const override { return injected_fault; }
  AxisState state() const override {
    return injected_fault ? AxisState::kFault : target_reached() ? AxisState::kIdle : AxisState::kMoving;
  }
  double last_setpoint_sent_s() const override { return move_begin_; }

  std::deque<double> move_durations;
  std::optional<AxisFault> injected_fault;  // what fault() reports (EMCY, bus-off, heartbeat lost)
  bool frames_missing = false;
  bool black = false;
  int moves = 0;
  double world_target_deg = 3.0;
  std::optional<StereoPair> last_;
  double last_vergence = 0;

 private:
  EventLoop& loop_;
  std::string name_ = "vergence";
  double start_ = 0, target_ = 0, move_begin_ = -1, move_end_ = -1;
  std::function<void()> cb_;
};

// p_px from the vergence angle at exposure time of the last frame.
MatchFn MatchFrom(FakeWorld& w) {
  return [&w](const cv::Mat&, const cv::Mat&) {
    MatchResult m;
    m.p_px = 5.4 * (w.world_target_deg - w.last_vergence);
    m.p_col = static_cast<int>(std::lround(m.p_px / 8));
    m.p2_col = m.p_col + 1;
    m.reliable = true;
    return m;
  };
}

// A proportional policy that records what it saw.
struct Recorder : VergencePolicy {
  std::string name() const override { return "recorder"; }
  double Adjustment(const Observation& o) override {
    seen.push_back(o);
    return o.p_px / 5.4;
  }
  void EndTrial(const Observation& f, bool v) override { final_valid = v, final_p = f.p_px; }
  std::vector<Observation> seen;
  bool final_valid = false;
  double final_p = 0;
};

TEST(Executor, RunsKCyclesAtTicksAndEndsWithAFinalMatch) {
  auto loop = EventLoop::MakeVirtual();
  FakeWorld w(*loop);
  BudgetExecutor ex(*loop, w, w, MatchFrom(w));
  Recorder pol;
  const BudgetOutcome out = ex.Run(3, pol, 0.0, 0.0);
  EXPECT_EQ(out.executed, 3);
  EXPECT_EQ(out.dropped, 0);
  ASSERT_EQ(pol.seen.size(), 3u);
  EXPECT_EQ(pol.seen[0].s_r, 2);
  EXPECT_EQ(pol.seen[2].s_r, 0);
  EXPECT_EQ(pol.seen[1].executed, 1);
  EXPECT_TRUE(out.final_valid);
  EXPECT_NEAR(pol.final_p, 0.0, 1e-9);  // the proportional policy converges in one move
  for (const auto& c : out.cycles) {
    EXPECT_GE(c.tick_s, 0.7 * c.tick - 1e-9);
    EXPECT_GT(c.duration_s, 0.5);  // frame exposure -> move completion
    EXPECT_GE(c.frame_exposure_s, c.tick_s - 1e-9);
  }
}

// Alike RunsKCyclesAtTicksAndEndsWithAFinalMatch on purpose: each case's world and budget in full.
TEST(Executor, ACycleWhoseMoveIsLateIsDroppedAndUsesATick) {
  auto loop = EventLoop::MakeVirtual();
  FakeWorld w(*loop);
  w.move_durations = {0.9, 0.5, 0.5};  // the first move outlasts its tick
  BudgetExecutor ex(*loop, w, w, MatchFrom(w));
  Recorder pol;
  const BudgetOutcome out = ex.Run(4, pol, 0.0, 0.0);
  EXPECT_EQ(out.dropped, 1);
  EXPECT_EQ(out.executed, 3);
  ASSERT_EQ(out.cycles.size(), 4u);
  EXPECT_TRUE(out.cycles[1].dropped);
  ASSERT_EQ(pol.seen.size(), 3u);
  EXPECT_EQ(pol.seen[1].s_r, 1);  // tick 2 of 4: one tick left after it
  // The frame of the cycle after the drop was exposed after the long move finished.
  EXPECT_GE(out.cycles[2].frame_exposure_s, out.cycles[0].move_done_s - 1e-9);
  EXPECT_NEAR(out.cycles[0].duration_s, out.cycles[0].move_done_s - out.cycles[0].frame_exposure_s, 1e-12);
}

TEST(Executor, ShortenedBudgetStopsEarly) {
  auto loop = EventLoop::MakeVirtual();
  FakeWorld w(*loop);
  BudgetExecutor ex(*loop, w, w, MatchFrom(w));
  Recorder pol;
  loop->CallAt(0.8, [&] { ex.SetBudget(2); });
  const BudgetOutcome out = ex.Run(5, pol, 0.0, 0.0);
  EXPECT_EQ(out.budget_initial, 5);
  EXPECT_EQ(out.budget_final, 2);
  EXPECT_EQ(out.executed, 2);
  EXPECT_TRUE(out.final_valid);
}

TEST(Executor, MissingOrBlackFramesIssueNoMotorCommand) {
  auto loop = EventLoop::MakeVirtual();
  FakeWorld w(*loop);
  w.frames_missing = true;
  BudgetExecutor ex(*loop, w, w, MatchFrom(w));
  Recorder pol;
  BudgetOutcome out = ex.Run(3, pol, 0.0, 0.0);
  EXPECT_EQ(out.invalid, 3);
  EXPECT_EQ(w.moves, 0);
  EXPECT_FALSE(out.final_valid);
  EXPECT_EQ(out.cycles[0].invalid_reason, "frame timeout");

  w.frames_missing = false;
  w.black = true;
  out = ex.Run(2, pol, loop->Now(), loop->Now());
  EXPECT_EQ(out.invalid, 2);
  EXPECT_EQ(w.moves, 0);
  EXPECT_EQ(out.cycles[0].invalid_reason, "black frame");
}

// A fault the axis reports during a move (the executor is waiting for the
// next tick: drops mode) ends the budget at once, naming it; no further move.
TEST(Executor, AFaultDuringAMoveEndsTheBudgetAtOnce) {
  auto loop = EventLoop::MakeVirtual();
  FakeWorld w(*loop);
  w.move_durations = {2.0};
  BudgetExecutor ex(*loop, w, w, MatchFrom(w));
  Recorder pol;
  loop->CallAt(0.4, [&] { w.injected_fault = AxisFault{0x2310, "vergence: EMCY 0x2310"}; });
  const BudgetOutcome out = ex.Run(3, pol, 0.0, 0.0);
  EXPECT_EQ(out.failure, "move not reached: vergence: EMCY 0x2310");
  EXPECT_DOUBLE_EQ(out.end_s, 0.4);
  EXPECT_EQ(w.moves, 1);
  EXPECT_EQ(out.executed, 1);
  EXPECT_FALSE(out.final_valid);
  loop->RunFor(3.0);  // the move's end comes later: nobody is called back
  EXPECT_EQ(w.moves, 1);
}

TEST(Executor, LearningPolicyUpdatesAlongTheTrial) {
  auto loop = EventLoop::MakeVirtual();
  FakeWorld w(*loop);
  BudgetExecutor ex(*loop, w, w, MatchFrom(w));
  QTable table{LearningConfig{}};
  Explorer explorer(table, 1);
  LearningPolicy pol(table, explorer);
  ex.Run(2, pol, 0.0, 0.0);
  uint64_t updates = 0;
  for (auto v : table.raw_visits_sa()) updates += v;
  EXPECT_EQ(updates, 2u);  // one per executed cycle
  EXPECT_LE(pol.last_reward(), 0.0);
}

}  // namespace
}  // namespace verge

#include "vergence/baseline_policies.h"

namespace verge {
namespace {

TEST(ThetaTable, InterpolatesAndKeepsTheSignOfP) {
  ThetaTablePolicy t("theta-m", {{10, 1.0}, {0, 0.0}, {30, 4.0}});
  EXPECT_NEAR(t.Lookup(5), 0.5, 1e-12);
  EXPECT_NEAR(t.Lookup(20), 2.5, 1e-12);
  EXPECT_NEAR(t.Lookup(40), 5.5, 1e-12);  // last slope extrapolated
  Observation o;
  o.p_px = -20;
  EXPECT_NEAR(t.Adjustment(o), -2.5, 1e-12);
  EXPECT_THROW(ThetaTablePolicy("x", {}), std::invalid_argument);
}

TEST(PdController, ProportionalPartInvertsTheGeometryAndDerivativeDamps) {
  const double f = 620;
  PdPolicy p(1.0, 0.0, f);
  Observation o;
  o.p_px = f * std::tan(0.5 * M_PI / 180);  // 1 deg of total vergence error
  EXPECT_NEAR(p.Adjustment(o), 1.0, 1e-9);
  PdPolicy pd(0.8, 0.3, f);
  pd.BeginTrial(3);
  const double u1 = pd.Adjustment(o);
  o.p_px *= 0.5;
  const double u2 = pd.Adjustment(o);
  EXPECT_NEAR(u1, 0.8, 1e-9);
  EXPECT_NEAR(u2, 0.8 * 0.5 + 0.3 * (0.5 - 1.0), 1e-4);  // atan is nearly linear here
}

}  // namespace
}  // namespace verge
