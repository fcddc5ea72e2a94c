// Faults inside a perception-action cycle: the REAL BudgetExecutor
// drives the real Cia402Axis over a CanOpenMaster and a DriveEmulator on the
// in-memory CAN bus (the master's port wrapped by the fault-injecting bus),
// all on one virtual clock, with a scripted StereoCamera and the real foveal
// matcher. docs/RELIABILITY.md ("Faults: CAN bus and cameras in a cycle")
// lists the cases and the bounds.
//
// CAN: bus-off, EMCY, a silent drive and a set-point never acknowledged, each
// during a move and/or at the set-point: the budget ends within a bound
// derived from the configured timeouts, BudgetOutcome::failure names the
// cause, no set-point reaches the bus after the failure.
// Cameras: a missing frame, a late frame (timeout mid-budget), black,
// saturated and uniform frames: the cycle is invalid with the reason, no
// set-point is issued from it, the next good cycle moves again.
//
// "No motor command" is proved twice: HeadAxis::MoveTo calls (a counting
// wrapper around the axis) and set-points on the wire (RPDO1 with controlword
// bit 4 rising, seen by a sniffer port on the bus hub). Every test runs under
// a wall-clock watchdog: a hang fails it instead of blocking ctest.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "can/axis_config.h"
#include "can/canopen.h"
#include "can/canopen_master.h"
#include "can/cia402.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/fault_bus.h"
#include "can/memory_bus.h"
#include "common/event_loop.h"
#include "vergence/executor.h"
#include "vision/stereo_match.h"
#include "vision/synthetic_pair.h"

namespace verge {
namespace {

using can::BusState;

// TaskOutcome.failure is cut to this many characters (idl/Common.idl
// kMaxReasonLength) and must be printable ASCII (dds::Validate).
constexpr size_t kMaxReasonLength = 128;
constexpr double kEps = 1e-6;

// Kills the test process if a test is still running after `seconds` of wall time.
class Watchdog {
 public:
  explicit Watchdog(double seconds) : thread_([this, seconds] {
    std::unique_lock<std::mutex> lk(mutex_);
    if (!cv_.wait_for(lk, std::chrono::duration<double>(seconds), [this] { return done_; })) {
      std::fprintf(stderr, "watchdog: test still running after %g s of wall time: it hangs\n", seconds);
      std::fflush(stderr);
      std::_Exit(3);
    }
  }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lk(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

// What the camera serves for one WaitForPairExposedAfter call.
enum class Shot { kGood, kMissing, kLate, kBlack, kSaturated, kUniform };

// Frames every 1/30 s, ready 50 ms after exposure; the script says what each
// call (cycle perceptions and the final one, in order) gets.
class ScriptedCamera final : public StereoCamera {
 public:
  static constexpr double kPeriod = 1.0 / 30.0, kLatency = 0.05;

  ScriptedCamera(EventLoop& loop, cv::Size size) : loop_(loop), size_(size) {
    texture_ = cv::Mat(size.height + 64, size.width + 64, CV_8U);
    cv::RNG rng(7);
    rng.fill(texture_, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(texture_, texture_, cv::Size(0, 0), 1.5);
  }

  std::optional<StereoPair> WaitForPairExposedAfter(double t_s, double deadline_s) override {
    const size_t n = calls_++;
    const Shot shot = n < script.size() ? script[n] : fallback;
    served.push_back(shot);
    const double exposure = std::ceil(std::max(0.0, t_s) / kPeriod - 1e-9) * kPeriod;
    double ready = exposure + kLatency;
    if (shot == Shot::kLate) ready += 1.0;  // the camera stalls for a second
    if (shot == Shot::kMissing || ready > deadline_s) {
      loop_.RunUntil([] { return false; }, deadline_s);
      return std::nullopt;
    }
    loop_.RunUntil([] { return false; }, ready);
    StereoPair p;
    switch (shot) {
      case Shot::kGood: std::tie(p.left, p.right) = test::SymmetricPair(texture_, size_, 3.0); break;
      case Shot::kBlack:
        p.left = cv::Mat(size_, CV_8U);
        cv::RNG(3).fill(p.left, cv::RNG::UNIFORM, 0, 4);  // sensor noise around 1.5 grey levels
        p.right = p.left.clone();
        break;
      case Shot::kSaturated:
        p.left = cv::Mat(size_, CV_8U, cv::Scalar(255));
        p.right = p.left.clone();
        break;
      case Shot::kUniform:
        p.left = cv::Mat(size_, CV_8U, cv::Scalar(128));  // lens cap off a grey card: no texture
        p.right = p.left.clone();
        break;
      default: break;
    }
    p.exposure_s = exposure;
    p.ready_s = ready;
    p.sequence = n;
    if (on_delivered) on_delivered(n);
    return p;
  }
  double FirstReadyAfter(double t_s) const override {
    return std::ceil(std::max(0.0, t_s) / kPeriod - 1e-9) * kPeriod + kLatency;
  }

  std::vector<Shot> script;
  Shot fallback = Shot::kGood;
  std::vector<Shot> served;
  std::function<void(size_t call)> on_delivered;  // after a frame is delivered, before it is returned

 private:
  EventLoop& loop_;
  cv::Size size_;
  cv::Mat texture_;
  size_t calls_ = 0;
};

// The axis as the executor sees it, counting motor commands (MoveTo calls).
class CountingAxis final : public HeadAxis {
 public:
  CountingAxis(EventLoop& loop, HeadAxis& inner) : loop_(loop), inner_(inner) {}
  const std::string& name() const override { return inner_.name(); }
  AxisResult Boot() override { return inner_.Boot(); }
  AxisResult Enable(double t) override { return inner_.Enable(t); }
  AxisResult Recover(double t) override { return inner_.Recover(t); }
  AxisResult Disable(double t) override { return inner_.Disable(t); }
  AxisResult MoveTo(double angle_deg, bool relative, double timeout_s) override {
    const size_t n = move_calls.size();
    move_calls.push_back(loop_.Now());
    const AxisResult r = inner_.MoveTo(angle_deg, relative, timeout_s);
    results.push_back(r);
    if (after_move) after_move(n, r);
    return r;
  }
  AxisResult WaitTargetReached(double t) override { return inner_.WaitTargetReached(t); }
  void OnTargetReached(std::function<void()> cb) override { inner_.OnTargetReached(std::move(cb)); }
  bool target_reached() const override { return inner_.target_reached(); }
  double actual_position_deg() const override { return inner_.actual_position_deg(); }
  std::optional<AxisFault> fault() const override { return inner_.fault(); }
  AxisState state() const override { return inner_.state(); }
  double last_setpoint_sent_s() const override { return inner_.last_setpoint_sent_s(); }

  std::vector<double> move_calls;  // clock time of each MoveTo call
  std::vector<AxisResult> results;
  std::function<void(size_t n, AxisResult r)> after_move;

 private:
  EventLoop& loop_;
  HeadAxis& inner_;
};

// The drive's port on the bus; `ignore_setpoints` makes the drive deaf to
// RPDO1 frames carrying a new set-point (controlword bit 4): it never
// acknowledges one, while its heartbeat and TPDOs carry on.
class DrivePort final : public can::CanBus {
 public:
  DrivePort(std::unique_ptr<can::CanBus> inner, uint32_t rpdo1) : inner_(std::move(inner)), rpdo1_(rpdo1) {
    inner_->OnFrame([this](const can::CanFrame& f) {
      if (ignore_setpoints && f.id == rpdo1_ && f.dlc >= 2 && (can::co::GetU16(f.data.data()) & can::cia402::kCwNewSetPoint)) {
        ++ignored;
        return;
      }
      DeliverReceived(f);
    });
  }
  ~DrivePort() override { inner_->OnFrame(nullptr); }
  const std::string& name() const override { return inner_->name(); }
  bool Send(const can::CanFrame& f) override { return AdmitForSend(f) && inner_->Send(f); }
  bool Restart() override { return true; }

  bool ignore_setpoints = false;
  int ignored = 0;

 private:
  std::unique_ptr<can::CanBus> inner_;
  uint32_t rpdo1_;
};

// Moves by a fixed step every cycle (the matcher runs for real on the frames).
struct StepPolicy : VergencePolicy {
  explicit StepPolicy(double step) : step(step) {}
  std::string name() const override { return "step"; }
  double Adjustment(const Observation&) override { return step; }
  void EndTrial(const Observation&, bool valid) override { final_valid = valid; }
  double step;
  bool final_valid = false;
};

can::EmulatedAxis VergenceAxis() {
  return can::LoadEmulatedAxis(std::string(VERGE_SOURCE_DIR) + "/deploy/axes/vergence.yaml");
}

can::MasterConfig Master() {
  can::MasterConfig mc;
  mc.sync_period_s = 0;  // as src/rig/sim_rig: event-driven PDOs
  return mc;
}

// The vergence head of src/rig/sim_rig, with the fault hooks and the probes.
struct Rig {
  Watchdog watchdog{60.0};
  std::unique_ptr<EventLoop> loop = EventLoop::MakeVirtual();
  can::EmulatedAxis emulated = VergenceAxis();
  can::AxisConfig cfg = emulated.axis;
  can::MemoryBusHub hub{*loop};
  can::FaultInjectingBus master_bus{*loop, hub.Connect()};
  DrivePort drive_bus{hub.Connect(), can::co::kRpdo1 + cfg.node_id};
  std::unique_ptr<can::CanBus> sniffer = hub.Connect();
  can::CanOpenMaster master{*loop, master_bus, Master()};
  can::DriveEmulator drive{*loop, drive_bus, emulated, 11};
  can::Cia402Axis axis{master, cfg};
  CountingAxis counted{*loop, axis};
  FovealMatcher matcher;
  ScriptedCamera camera{*loop, Size(matcher)};
  ExecutorConfig ec;
  std::unique_ptr<BudgetExecutor> executor;
  std::vector<double> setpoints_on_wire;  // clock times of RPDO1 frames with bit 4 rising
  std::vector<std::pair<double, CycleRecord>> observed;  // observer calls: clock time, record
  bool last_bit4 = false;

  static cv::Size Size(const FovealMatcher& m) {
    const cv::Size min = m.MinImageSize();
    return {std::max(min.width, 320), std::max(min.height, 240)};
  }

  Rig() {
    sniffer->OnFrame([this](const can::CanFrame& f) {
      if (f.id != can::co::kRpdo1 + cfg.node_id || f.dlc < 2) return;
      const bool bit4 = can::co::GetU16(f.data.data()) & can::cia402::kCwNewSetPoint;
      if (bit4 && !last_bit4) setpoints_on_wire.push_back(loop->Now());
      last_bit4 = bit4;
    });
    executor = std::make_unique<BudgetExecutor>(
        *loop, camera, counted, [this](const cv::Mat& l, const cv::Mat& r) { return matcher.Match(l, r); }, ec);
  }
  // Boots and enables the drive; true when it is in OPERATION ENABLED.
  bool Up() {
    return axis.Boot() == AxisResult::kOk && axis.Enable(2.0) == AxisResult::kOk &&
           drive.state() == can::cia402::State::kOperationEnabled;
  }
  // `fault` strikes 50 ms into move `move` (a move started OK); `*t_fault`
  // becomes the clock time it struck.
  void FaultDuringMove(size_t move, double* t_fault, std::function<void()> fault) {
    counted.after_move = [this, move, t_fault, fault](size_t n, AxisResult res) {
      if (n == move && res == AxisResult::kOk) {
        loop->CallAfter(0.05, [this, t_fault, fault] {
          *t_fault = loop->Now();
          fault();
        });
      }
    };
  }
  // `fault` strikes when the camera has delivered frame `frame` (while the
  // cycle perceives, before its set-point); `*t_fault` becomes that time.
  void FaultAtFrame(size_t frame, double* t_fault, std::function<void()> fault) {
    camera.on_delivered = [this, frame, t_fault, fault](size_t n) {
      if (n == frame) {
        *t_fault = loop->Now();
        fault();
      }
    };
  }
  BudgetOutcome Run(int budget, StepPolicy& policy) {
    observed.clear();
    const double now = loop->Now();
    return executor->Run(budget, policy, now, now,
                         [this](const CycleRecord& c) { observed.emplace_back(loop->Now(), c); });
  }
  size_t SetpointsAfter(double t) const {
    size_t n = 0;
    for (double s : setpoints_on_wire) n += s > t + kEps;
    return n;
  }
  // The observer's clock time for the first record of `tick` with a reason.
  double InvalidAt(int tick) const {
    for (const auto& [t, c] : observed) {
      if (c.tick == tick && !c.invalid_reason.empty()) return t;
    }
    return std::nan("");
  }
};

// The outcome in one string, for failure messages.
std::string Describe(const BudgetOutcome& out) {
  std::string d = "failure='" + out.failure + "' end_s=" + std::to_string(out.end_s) +
                  " final_valid=" + std::to_string(out.final_valid);
  for (const CycleRecord& c : out.cycles) {
    d += "\n  tick " + std::to_string(c.tick) + " at " + std::to_string(c.tick_s) + (c.dropped ? " dropped" : "") +
         (c.valid ? " valid" : " invalid: " + c.invalid_reason) + " adj=" + std::to_string(c.adjustment_deg) +
         " axis=" + ToString(c.axis) + " move_done_s=" + std::to_string(c.move_done_s);
  }
  return d;
}

// The measured figures (docs/RELIABILITY.md quotes them).
void Figure(const char* what, double fault_s, double failed_s, const BudgetOutcome& out) {
  std::printf("[ figure   ] %s: failed %.3f ms after the fault, budget ended %.3f ms after it: '%s'\n", what,
              (failed_s - fault_s) * 1e3, (out.end_s - fault_s) * 1e3, out.failure.c_str());
}

bool Printable(const std::string& s) {
  for (char ch : s) {
    if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) > 0x7e) return false;
  }
  return true;
}

// What every CAN fault must leave: a named failure that survives TaskOutcome,
// and no set-point on the wire or MoveTo call after it, even once the loop
// runs on (the bus restarted, heartbeats going).
void ExpectFailureEndsMotorCommands(Rig& r, const BudgetOutcome& out, const std::string& cause, size_t moves_before) {
  EXPECT_NE(out.failure.find(cause), std::string::npos) << Describe(out);
  EXPECT_LE(out.failure.size(), kMaxReasonLength) << out.failure;
  EXPECT_TRUE(Printable(out.failure)) << out.failure;
  EXPECT_EQ(r.counted.move_calls.size(), moves_before);
  const double end = out.end_s;
  r.loop->RunFor(2.0);
  EXPECT_EQ(r.SetpointsAfter(end), 0u);
  EXPECT_EQ(r.counted.move_calls.size(), moves_before);
}

// ---------------------------------------------------------------- CAN bus

// Bus-off 50 ms into the first move (the master restarts the controller
// after its restart_delay_s; the fault is reported all the same).
TEST(FaultsCycleCan, BusOffDuringAMoveEndsTheBudgetAtOnce) {
  Rig r;
  ASSERT_TRUE(r.Up());
  double t_fault = -1;
  r.FaultDuringMove(0, &t_fault, [&] { r.master_bus.InjectState(BusState::kBusOff); });
  StepPolicy pol(3.0);
  const BudgetOutcome out = r.Run(3, pol);
  ASSERT_GT(t_fault, 0);
  Figure("bus-off mid-move", t_fault, out.end_s, out);
  // Bound: the bus-off is reported synchronously by the transport; the
  // executor stops waiting on the event that set the axis' fault.
  EXPECT_LE(out.end_s - t_fault, kEps) << "ended " << out.end_s - t_fault << " s after the bus-off";
  EXPECT_FALSE(out.final_valid);
  EXPECT_EQ(out.executed, 1);
  EXPECT_EQ(r.setpoints_on_wire.size(), 1u);
  ExpectFailureEndsMotorCommands(r, out, "is off", 1);
  EXPECT_EQ(r.master_bus.state(), BusState::kErrorActive);  // restarted meanwhile: still no command
  // The next budget runs normally on the restarted bus.
  EXPECT_FALSE(r.axis.fault());
  const BudgetOutcome next = r.Run(2, pol);
  EXPECT_EQ(next.failure, "") << Describe(next);
  EXPECT_EQ(next.executed, 2);
  EXPECT_TRUE(next.final_valid);
}

// Bus-off while the cycle perceives: the set-point is refused, nothing
// reaches the wire.
// Alike BusOffDuringAMoveEndsTheBudgetAtOnce on purpose: parallel scenarios, each set up in full.
TEST(FaultsCycleCan, BusOffBeforeTheSetPointRefusesIt) {
  Rig r;
  ASSERT_TRUE(r.Up());
  double t_fault = -1;
  r.FaultAtFrame(1, &t_fault, [&] { r.master_bus.InjectState(BusState::kBusOff); });
  StepPolicy pol(3.0);
  const BudgetOutcome out = r.Run(3, pol);
  ASSERT_GT(t_fault, 0);
  ASSERT_EQ(r.counted.results.size(), 2u);
  EXPECT_EQ(r.counted.results[1], AxisResult::kBusError);
  EXPECT_EQ(r.setpoints_on_wire.size(), 1u);  // cycle 0's only
  const double t_fail = r.InvalidAt(1);
  Figure("bus-off before the set-point", t_fault, t_fail, out);
  // Bound: the refusal comes at the set-point, host_compute_s after the frame.
  EXPECT_LE(t_fail - t_fault, r.ec.host_compute_s + kEps);
  EXPECT_LE(out.end_s - t_fail, r.ec.frame_timeout_s + r.ec.host_compute_s + kEps);  // + the final perception
  EXPECT_EQ(out.cycles.back().invalid_reason.rfind("axis: bus-error", 0), 0u) << out.cycles.back().invalid_reason;
  ExpectFailureEndsMotorCommands(r, out, "is off", 2);
}

// EMCY 0x2310 (over-current) 50 ms into a move: the drive's fault reaction
// stops the motor and reports FAULT (with target reached at standstill).
class FaultsCycleEmcy : public ::testing::TestWithParam<int> {};

TEST_P(FaultsCycleEmcy, EmcyDuringAMoveEndsTheBudget) {
  const int faulty_move = GetParam();  // 0: a move the executor does not wait for (drops); 2: the last one
  Rig r;
  ASSERT_TRUE(r.Up());
  double t_fault = -1;
  r.FaultDuringMove(static_cast<size_t>(faulty_move), &t_fault,
                    [&] { r.drive.InjectFault(can::co::kEmcyOverCurrent); });
  StepPolicy pol(3.0);
  const BudgetOutcome out = r.Run(3, pol);
  ASSERT_GT(t_fault, 0);
  Figure(faulty_move == 0 ? "EMCY mid-move (not awaited)" : "EMCY mid-move (last, awaited)", t_fault, out.end_s, out);
  // Bound: the EMCY is one 8-byte frame on the 1 Mbit/s bus (< 0.2 ms).
  EXPECT_LE(out.end_s - t_fault, 0.001) << "ended " << out.end_s - t_fault << " s after the EMCY";
  EXPECT_GE(out.end_s, t_fault);
  EXPECT_FALSE(out.final_valid);
  EXPECT_EQ(out.executed, faulty_move + 1);
  ASSERT_TRUE(r.axis.fault());
  EXPECT_EQ(r.axis.fault()->error_code, can::co::kEmcyOverCurrent);
  // The faulty move never counts as reached.
  const CycleRecord& moved = out.cycles.back();
  EXPECT_TRUE(moved.valid);
  EXPECT_EQ(moved.move_done_s, 0.0);
  ExpectFailureEndsMotorCommands(r, out, "EMCY 0x2310", static_cast<size_t>(faulty_move) + 1);
  EXPECT_EQ(r.drive.state(), can::cia402::State::kFault);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
  // After a fault reset (what the component does before its next grant) the next budget runs.
  ASSERT_EQ(r.axis.Enable(2.0), AxisResult::kOk);
  StepPolicy back(-1.0);
  const BudgetOutcome next = r.Run(2, back);
  EXPECT_EQ(next.failure, "") << Describe(next);
  EXPECT_EQ(next.executed, 2);
  EXPECT_TRUE(next.final_valid);
}
INSTANTIATE_TEST_SUITE_P(Moves, FaultsCycleEmcy, ::testing::Values(0, 2));

// EMCY while the cycle perceives (the drive idle between moves): the
// set-point is refused with the EMCY named.
TEST(FaultsCycleCan, EmcyBeforeTheSetPointRefusesIt) {
  Rig r;
  ASSERT_TRUE(r.Up());
  double t_fault = -1;
  r.FaultAtFrame(1, &t_fault, [&] { r.drive.InjectFault(can::co::kEmcyOverCurrent); });
  StepPolicy pol(3.0);
  const BudgetOutcome out = r.Run(3, pol);
  ASSERT_GT(t_fault, 0);
  ASSERT_EQ(r.counted.results.size(), 2u);
  EXPECT_EQ(r.counted.results[1], AxisResult::kFault);
  const double t_fail = r.InvalidAt(1);
  Figure("EMCY before the set-point", t_fault, t_fail, out);
  // Bound: the refusal comes at the set-point, host_compute_s after the frame.
  EXPECT_LE(t_fail - t_fault, r.ec.host_compute_s + kEps);
  EXPECT_LE(out.end_s - t_fail, r.ec.frame_timeout_s + r.ec.host_compute_s + kEps);
  EXPECT_EQ(r.setpoints_on_wire.size(), 1u);  // cycle 0's only
  ExpectFailureEndsMotorCommands(r, out, "axis: fault: node 19 (0x13, vergence): EMCY 0x2310", 2);
}

// The drive goes silent 50 ms into the first move: no TPDO, no heartbeat, no
// SDO answer.
TEST(FaultsCycleCan, SilentDriveDuringAMoveEndsTheBudgetByHeartbeat) {
  Rig r;
  ASSERT_TRUE(r.Up());
  double t_fault = -1;
  r.FaultDuringMove(0, &t_fault, [&] { r.drive.PowerOff(); });
  StepPolicy pol(3.0);
  const BudgetOutcome out = r.Run(3, pol);
  ASSERT_GT(t_fault, 0);
  Figure("silent drive mid-move", t_fault, out.end_s, out);
  // Bound: the heartbeat consumer fires controller_consumer_ms after the last
  // heartbeat, which came at most drive_producer_ms before the silence.
  const double consumer = r.cfg.controller_consumer_ms / 1000.0, producer = r.cfg.drive_heartbeat_ms / 1000.0;
  EXPECT_LE(out.end_s - t_fault, consumer + 0.001) << "ended " << out.end_s - t_fault << " s after the silence";
  EXPECT_GE(out.end_s - t_fault, consumer - producer - 0.001);
  EXPECT_FALSE(out.final_valid);
  EXPECT_EQ(out.executed, 1);
  ExpectFailureEndsMotorCommands(r, out, "heartbeat lost", 1);
  // ... and it answers no SDO: the read times out after sdo_timeout_s.
  const double t0 = r.loop->Now();
  const can::SdoResult sdo = r.axis.sdo().Read(0x1000, 0);
  EXPECT_EQ(sdo.abort_code, can::co::kAbortTimeout) << sdo.error;
  EXPECT_NEAR(r.loop->Now() - t0, r.cfg.sdo_timeout_s, 0.001);
}

// The drive goes silent while the cycle perceives (before its heartbeat is
// missed): the set-point is never acknowledged.
TEST(FaultsCycleCan, SilentDriveAtTheSetPointTimesOut) {
  Rig r;
  ASSERT_TRUE(r.Up());
  double t_fault = -1;
  r.FaultAtFrame(1, &t_fault, [&] { r.drive.PowerOff(); });
  StepPolicy pol(3.0);
  const BudgetOutcome out = r.Run(3, pol);
  ASSERT_GT(t_fault, 0);
  ASSERT_EQ(r.counted.results.size(), 2u);
  EXPECT_EQ(r.counted.results[1], AxisResult::kTimeout);
  const double t_fail = r.InvalidAt(1);
  Figure("silent drive at the set-point", t_fault, t_fail, out);
  // Bound: host_compute_s, then the set-point acknowledge timeout.
  EXPECT_LE(t_fail - t_fault, r.ec.host_compute_s + r.ec.setpoint_timeout_s + kEps);
  EXPECT_LE(t_fail - r.counted.move_calls[1], r.ec.setpoint_timeout_s + kEps);
  EXPECT_LE(out.end_s - t_fail, r.ec.frame_timeout_s + r.ec.host_compute_s + kEps);
  ExpectFailureEndsMotorCommands(r, out, "set-point not acknowledged", 2);
}

// The drive ignores the set-point RPDO (never sets statusword bit 12) but is
// otherwise alive: heartbeat and TPDO1 carry on.
TEST(FaultsCycleCan, SetPointNeverAcknowledgedEndsTheBudget) {
  Rig r;
  ASSERT_TRUE(r.Up());
  r.camera.on_delivered = [&](size_t n) {
    if (n == 1) r.drive_bus.ignore_setpoints = true;
  };
  StepPolicy pol(3.0);
  const uint64_t drive_setpoints = r.drive.counters().setpoints;
  const BudgetOutcome out = r.Run(4, pol);
  ASSERT_EQ(r.counted.results.size(), 2u);
  EXPECT_EQ(r.counted.results[0], AxisResult::kOk);
  EXPECT_EQ(r.counted.results[1], AxisResult::kTimeout);
  EXPECT_EQ(r.drive.counters().setpoints, drive_setpoints + 1);  // cycle 0's; the second never arrived
  EXPECT_GE(r.drive_bus.ignored, 1);
  const double t_fail = r.InvalidAt(1);
  Figure("set-point never acknowledged (from MoveTo)", r.counted.move_calls[1], t_fail, out);
  // Bound: setpoint_timeout_s after the command.
  EXPECT_LE(t_fail - r.counted.move_calls[1], r.ec.setpoint_timeout_s + kEps);
  EXPECT_LE(out.end_s - t_fail, r.ec.frame_timeout_s + r.ec.host_compute_s + kEps);
  EXPECT_EQ(out.executed, 1);
  EXPECT_FALSE(r.axis.fault());  // the drive is fine; the set-point was not taken
  ExpectFailureEndsMotorCommands(r, out, "set-point not acknowledged within 0.05 s", 2);
  EXPECT_EQ(r.drive.velocity_deg_s(), 0.0);
}

// ---------------------------------------------------------------- cameras

// Good, black, saturated, uniform, missing, late (stalled camera: a timeout
// mid-budget), good, good; then the final perception (good).
TEST(FaultsCycleCamera, BadFramesIssueNoMotorCommandAndLaterCyclesProceed) {
  Rig r;
  ASSERT_TRUE(r.Up());
  r.camera.script = {Shot::kGood, Shot::kBlack, Shot::kSaturated, Shot::kUniform,
                     Shot::kMissing, Shot::kLate, Shot::kGood, Shot::kGood};
  StepPolicy pol(1.0);
  const BudgetOutcome out = r.Run(8, pol);
  EXPECT_EQ(out.failure, "") << Describe(out);
  ASSERT_EQ(out.cycles.size(), 8u) << Describe(out);
  const char* want[] = {"", "black frame", "saturated frame", "blank frame", "frame timeout", "frame timeout", "", ""};
  for (int i = 0; i < 8; ++i) {
    const CycleRecord& c = out.cycles[static_cast<size_t>(i)];
    SCOPED_TRACE("cycle " + std::to_string(i));
    EXPECT_FALSE(c.dropped);
    EXPECT_EQ(c.invalid_reason, want[i]);
    EXPECT_EQ(c.valid, want[i][0] == '\0');
    if (!c.valid) {
      // No set-point on the wire from this cycle's tick to the next.
      for (double s : r.setpoints_on_wire) EXPECT_FALSE(s >= c.tick_s && s < c.tick_s + r.ec.tick_period_s) << s;
      // Bound: a frame timeout ends the cycle frame_timeout_s after it began waiting.
      EXPECT_LE(r.InvalidAt(i) - c.tick_s, r.ec.frame_timeout_s + kEps);
    }
  }
  EXPECT_EQ(out.invalid, 5);
  EXPECT_EQ(out.executed, 3);
  EXPECT_EQ(r.counted.move_calls.size(), 3u);
  EXPECT_EQ(r.setpoints_on_wire.size(), 3u);
  EXPECT_TRUE(out.final_valid);
  EXPECT_NEAR(r.axis.actual_position_deg(), r.emulated.drive.power_on_deg + 3.0, 0.01);  // three 1-deg moves, no more
}

// The camera delivers nothing at all: every cycle times out, no command;
// the next budget with frames moves again.
TEST(FaultsCycleCamera, NoFramesAtAllThenFramesAgain) {
  Rig r;
  ASSERT_TRUE(r.Up());
  r.camera.fallback = Shot::kMissing;
  StepPolicy pol(1.0);
  const double t0 = r.loop->Now();
  BudgetOutcome out = r.Run(3, pol);
  EXPECT_EQ(out.invalid, 3);
  EXPECT_EQ(out.executed, 0);
  EXPECT_FALSE(out.final_valid);
  EXPECT_FALSE(pol.final_valid);
  for (const CycleRecord& c : out.cycles) EXPECT_EQ(c.invalid_reason, "frame timeout");
  EXPECT_TRUE(r.counted.move_calls.empty());
  EXPECT_TRUE(r.setpoints_on_wire.empty());
  // Bound: the last tick plus two frame timeouts (its cycle and the final perception).
  EXPECT_LE(out.end_s - t0, 2 * r.ec.tick_period_s + 2 * r.ec.frame_timeout_s + kEps);
  EXPECT_EQ(out.failure, "");  // a camera fault invalidates cycles; it does not end the budget

  r.camera.fallback = Shot::kGood;
  out = r.Run(3, pol);
  EXPECT_EQ(out.executed, 3) << Describe(out);
  EXPECT_TRUE(out.final_valid);
  EXPECT_EQ(r.counted.move_calls.size(), 3u);
  EXPECT_EQ(r.setpoints_on_wire.size(), 3u);
}

}  // namespace
}  // namespace verge
