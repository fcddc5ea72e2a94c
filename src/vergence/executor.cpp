#include "vergence/executor.h"

#include <cmath>
#include <cstdio>

#include "common/log.h"

namespace verge {
namespace {

std::string Seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", s);
  return b;
}

}  // namespace

BudgetExecutor::BudgetExecutor(EventLoop& loop, StereoCamera& camera, HeadAxis& vergence_axis, MatchFn match,
                               ExecutorConfig config)
    : loop_(loop), camera_(camera), axis_(vergence_axis), match_(std::move(match)), config_(config) {}

std::string BudgetExecutor::CheckFrame(const StereoPair& pair) const {
  if (pair.left.empty() || pair.right.empty()) return "empty frame";
  if (pair.left.type() != CV_8UC1 || pair.right.type() != CV_8UC1) return "frame is not 8-bit grey";
  if (pair.left.size() != pair.right.size()) return "left and right sizes differ";
  for (const cv::Mat* m : {&pair.left, &pair.right}) {
    cv::Scalar mean, sd;
    cv::meanStdDev(*m, mean, sd);
    if (mean[0] < config_.frame_min_mean) return "black frame";
    if (mean[0] > config_.frame_max_mean) return "saturated frame";
    if (sd[0] < config_.frame_min_stddev) return "blank frame";
  }
  return "";
}

bool BudgetExecutor::Perceive(double after_s, double deadline_s, CycleRecord& rec, MatchResult& match) {
  std::optional<StereoPair> pair = camera_.WaitForPairExposedAfter(after_s, deadline_s);
  if (!pair) {
    rec.invalid_reason = "frame timeout";
    return false;
  }
  rec.frame_exposure_s = pair->exposure_s;
  rec.frame_ready_s = pair->ready_s;
  rec.frame_sequence = pair->sequence;
  if (std::string why = CheckFrame(*pair); !why.empty()) {
    rec.invalid_reason = why;
    return false;
  }
  match = match_(pair->left, pair->right);
  // The host's computation time: measured on a real clock, modelled on a virtual one.
  if (loop_.is_virtual() && config_.host_compute_s > 0) loop_.RunFor(config_.host_compute_s);
  return true;
}

// The observation a policy (or the trial's end) sees from a match.
Observation ObservationOf(const MatchResult& m, int s_r, int executed, int budget) {
  Observation o;
  o.p_px = m.p_px;
  o.p_col = m.p_col;
  o.p2_col = m.p2_col;
  o.reliable = m.reliable;
  o.s_r = s_r;
  o.executed = executed;
  o.budget = budget;
  return o;
}

// One budget being run: the state Run's steps share (the outcome so far and
// the move under way), so that each step is a named function.
class BudgetExecutor::BudgetRun {
 public:
  BudgetRun(BudgetExecutor& ex, VergencePolicy& policy, const CycleObserver& observer, double head_still_since_s)
      : ex_(ex), policy_(policy), observer_(observer), move_done_s_(head_still_since_s) {}
  // The target-reached callback captures this object: it must not outlive
  // the run (a later move outside Run, e.g. the rig's next BeginTrial, would
  // write into a dead frame; ASan stack-buffer-underflow).
  ~BudgetRun() { ex_.axis_.OnTargetReached(nullptr); }
  BudgetRun(const BudgetRun&) = delete;
  BudgetRun& operator=(const BudgetRun&) = delete;

  BudgetOutcome Run(int budget, double start_s) {
    ex_.pending_budget_.reset();
    out_.budget_initial = out_.budget_final = std::max(0, budget);
    t0_ = std::max(start_s, ex_.loop_.Now());
    out_.start_s = t0_;
    policy_.BeginTrial(out_.budget_initial);
    for (int tick = 0; tick < out_.budget_final; ++tick) {
      if (!WaitForTick(tick)) break;
      if (!RunCycle(tick)) break;
    }
    EndMove();
    Finish();
    return std::move(out_);
  }

 private:
  enum class Step { kNext, kStop };

  // Waits for the tick, a fault of the move under way, or a new total that
  // ends the budget before this tick (SetBudget(0) on shutdown ends the wait
  // at once, however long the period). False: the budget ends here.
  bool WaitForTick(int tick) {
    const double tick_s = TickTime(tick);
    const auto cut_here = [&] { return ex_.pending_budget_.has_value() && *ex_.pending_budget_ <= tick; };
    ex_.loop_.RunUntil([&] { return MoveFaulted() || cut_here(); }, tick_s);
    if (MoveFaulted()) {
      out_.failure = MoveFailure();
      Log()->warn("budget ended before tick {}: {}", tick, out_.failure);
      return false;
    }
    if (ex_.pending_budget_) {
      out_.budget_final = std::max(tick, *ex_.pending_budget_);
      ex_.pending_budget_.reset();
      if (tick >= out_.budget_final) return false;
    }
    return true;
  }

  // One perception-action cycle at `tick`. False: the budget ends here.
  bool RunCycle(int tick) {
    CycleRecord rec;
    rec.tick = tick;
    rec.tick_s = TickTime(tick);
    if (moving_ && !std::isnan(reached_at_)) FinishMove();
    if (moving_) {
      if (ex_.config_.simulate_drops) {  // paper section 3: the cycle is simply dropped
        rec.dropped = true;
        ++out_.dropped;
        Record(rec);
        return true;
      }
      if (!WaitForMove(ex_.loop_.Now() + ex_.config_.move_timeout_s)) {
        out_.failure = MoveFailure();
        return false;
      }
    }
    // A cycle starts at its tick with a frame exposed after the previous move
    // finished; the first may use the latest frame if the head is still.
    const double frame_after = (tick == 0) ? move_done_s_ : std::max(rec.tick_s, move_done_s_);
    MatchResult m;
    if (!ex_.Perceive(frame_after, ex_.loop_.Now() + ex_.config_.frame_timeout_s, rec, m)) {
      ++out_.invalid;
      Record(rec);
      return true;
    }
    rec.obs = ObservationOf(m, out_.budget_final - 1 - tick, out_.executed, out_.budget_initial);
    rec.adjustment_deg = policy_.Adjustment(rec.obs);
    if (!std::isfinite(rec.adjustment_deg)) {
      rec.invalid_reason = "policy returned a non-finite adjustment";
      ++out_.invalid;
      Record(rec);
      return true;
    }
    rec.axis = ex_.axis_.MoveTo(rec.adjustment_deg, /*relative=*/true, ex_.config_.setpoint_timeout_s);
    if (rec.axis != AxisResult::kOk) return Refused(std::move(rec));
    StartMove(std::move(rec));
    const bool last = tick + 1 >= out_.budget_final;
    if (last || !ex_.config_.simulate_drops) {
      if (!WaitForMove(ex_.loop_.Now() + ex_.config_.move_timeout_s)) {
        out_.failure = MoveFailure();
        return false;
      }
    }
    return true;
  }

  // A set-point the axis refused. The reason names the cause: the axis'
  // fault (EMCY, bus off, heartbeat lost) or, for a timeout, the
  // unacknowledged set-point. A limit refuses one move, not the budget.
  bool Refused(CycleRecord rec) {
    rec.invalid_reason = std::string("axis: ") + ToString(rec.axis);
    if (rec.axis == AxisResult::kTimeout) {
      rec.invalid_reason += ": set-point not acknowledged within " + Seconds(ex_.config_.setpoint_timeout_s);
    } else if (rec.axis != AxisResult::kLimit) {
      if (const std::optional<AxisFault> f = ex_.axis_.fault()) rec.invalid_reason += ": " + f->message;
    }
    ++out_.invalid;
    // A set-point beyond the software limits is an expected refusal at the
    // edge of the range (logged at debug); anything else is a fault.
    const bool limit = rec.axis == AxisResult::kLimit;
    if (limit) {
      Log()->debug("cycle {}: move refused: {}", rec.tick, ToString(rec.axis));
    } else {
      Log()->warn("cycle {}: move refused: {}", rec.tick, rec.invalid_reason);
    }
    const std::string reason = rec.invalid_reason;
    Record(std::move(rec));
    if (limit) return true;
    out_.failure = reason;
    return false;
  }

  void StartMove(CycleRecord rec) {
    rec.valid = true;
    ++out_.executed;
    reached_at_ = std::nan("");
    moving_ = true;
    out_.cycles.push_back(std::move(rec));
    moving_cycle_ = static_cast<int>(out_.cycles.size()) - 1;
    ex_.axis_.OnTargetReached([this] { reached_at_ = ex_.loop_.Now(); });
  }

  // Completes the cycle whose move has now reached its target.
  void FinishMove() {
    moving_ = false;
    move_done_s_ = reached_at_;
    if (moving_cycle_ >= 0) {
      CycleRecord& c = out_.cycles[static_cast<size_t>(moving_cycle_)];
      c.move_done_s = move_done_s_;
      const double next_ready = ex_.camera_.FirstReadyAfter(move_done_s_);
      c.duration_s = std::isfinite(next_ready) ? next_ready - c.frame_ready_s : move_done_s_ - c.frame_exposure_s;
      if (observer_) observer_(c);
    }
    moving_cycle_ = -1;
  }

  // A fault the axis reports while its move is under way (EMCY, bus-off,
  // heartbeat lost) ends the wait at once: the move will not be reached.
  bool MoveFaulted() const { return moving_ && std::isnan(reached_at_) && ex_.axis_.fault().has_value(); }

  bool WaitForMove(double deadline_s) {
    ex_.loop_.RunUntil([&] { return !std::isnan(reached_at_) || MoveFaulted(); }, deadline_s);
    if (std::isnan(reached_at_)) return false;
    FinishMove();
    return true;
  }

  // Why the move under way was not reached, naming the axis' fault if any.
  std::string MoveFailure() const {
    const std::optional<AxisFault> f = ex_.axis_.fault();
    return "move not reached: " + (f ? f->message : "timeout after " + Seconds(ex_.config_.move_timeout_s));
  }

  // After the last tick: the move under way is waited for (or named as the failure).
  void EndMove() {
    if (moving_ && out_.failure.empty()) WaitForMove(ex_.loop_.Now() + ex_.config_.move_timeout_s);
    if (moving_) {
      ex_.axis_.OnTargetReached(nullptr);
      if (out_.failure.empty()) out_.failure = MoveFailure();
    }
  }

  // The final stereo match gives the trial's result (and the reward).
  void Finish() {
    CycleRecord fin;
    MatchResult m;
    out_.final_valid = !moving_ && ex_.Perceive(move_done_s_, ex_.loop_.Now() + ex_.config_.frame_timeout_s, fin, m);
    out_.final_match = m;
    out_.final_obs = ObservationOf(m, 0, out_.executed, out_.budget_initial);
    policy_.EndTrial(out_.final_obs, out_.final_valid);
    out_.end_s = ex_.loop_.Now();
  }

  void Record(CycleRecord rec) {
    out_.cycles.push_back(std::move(rec));
    if (observer_ && !moving_) observer_(out_.cycles.back());
  }

  double TickTime(int tick) const { return t0_ + tick * ex_.config_.tick_period_s; }

  static std::shared_ptr<spdlog::logger> Log() {
    static auto log = log::Get("executor");
    return log;
  }

  BudgetExecutor& ex_;
  VergencePolicy& policy_;
  const CycleObserver& observer_;
  BudgetOutcome out_;
  double t0_ = 0;
  double move_done_s_;               // when the head last came to rest
  bool moving_ = false;              // the last commanded move has not reached its target
  double reached_at_ = std::nan(""); // set by the axis' target-reached callback
  int moving_cycle_ = -1;            // index in out_.cycles of the cycle whose move is under way
};

BudgetOutcome BudgetExecutor::Run(int budget, VergencePolicy& policy, double start_s, double head_still_since_s,
                                  const CycleObserver& observer) {
  BudgetRun run(*this, policy, observer, head_still_since_s);
  return run.Run(budget, start_s);
}

}  // namespace verge
