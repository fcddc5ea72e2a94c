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

BudgetOutcome BudgetExecutor::Run(int budget, VergencePolicy& policy, double start_s, double head_still_since_s,
                                  const CycleObserver& observer) {
  static auto log = log::Get("executor");
  pending_budget_.reset();
  BudgetOutcome out;
  out.budget_initial = out.budget_final = std::max(0, budget);
  const double t0 = std::max(start_s, loop_.Now());
  out.start_s = t0;
  policy.BeginTrial(out.budget_initial);

  double move_done_s = head_still_since_s;  // when the head last came to rest
  bool moving = false;                      // the last commanded move has not reached its target
  double reached_at = std::nan("");         // set by the axis' target-reached callback
  int moving_cycle = -1;                    // index in out.cycles of the cycle whose move is under way
  // The target-reached callback captures these locals: it must not outlive
  // Run (a later move outside Run, e.g. the rig's next BeginTrial, would write
  // into a dead frame; ASan stack-buffer-underflow). Cleared on every return.
  struct ClearReachedCallback {
    HeadAxis& axis;
    ~ClearReachedCallback() { axis.OnTargetReached(nullptr); }
  } clear_reached{axis_};

  auto record = [&](CycleRecord rec) {
    out.cycles.push_back(std::move(rec));
    if (observer && !moving) observer(out.cycles.back());
  };
  // Completes the cycle whose move has now reached its target.
  auto finish_move = [&] {
    moving = false;
    move_done_s = reached_at;
    if (moving_cycle >= 0) {
      CycleRecord& c = out.cycles[static_cast<size_t>(moving_cycle)];
      c.move_done_s = move_done_s;
      const double next_ready = camera_.FirstReadyAfter(move_done_s);
      c.duration_s = std::isfinite(next_ready) ? next_ready - c.frame_ready_s : move_done_s - c.frame_exposure_s;
      if (observer) observer(c);
    }
    moving_cycle = -1;
  };
  // A fault the axis reports while its move is under way (EMCY, bus-off,
  // heartbeat lost) ends the wait at once: the move will not be reached.
  auto move_faulted = [&] { return moving && std::isnan(reached_at) && axis_.fault().has_value(); };
  auto wait_for_move = [&](double deadline_s) {
    loop_.RunUntil([&] { return !std::isnan(reached_at) || move_faulted(); }, deadline_s);
    if (!std::isnan(reached_at)) {
      finish_move();
      return true;
    }
    return false;
  };
  // Why the move under way was not reached, naming the axis' fault if any.
  auto move_failure = [&] {
    const std::optional<AxisFault> f = axis_.fault();
    return "move not reached: " + (f ? f->message : "timeout after " + Seconds(config_.move_timeout_s));
  };

  for (int tick = 0; tick < out.budget_final; ++tick) {
    const double tick_s = t0 + tick * config_.tick_period_s;
    // Wait for the tick, a fault of the move under way, or a new total that
    // ends the budget before this tick (SetBudget(0) on shutdown ends the
    // wait at once, however long the period).
    const auto cut_here = [&] { return pending_budget_.has_value() && *pending_budget_ <= tick; };
    loop_.RunUntil([&] { return move_faulted() || cut_here(); }, tick_s);
    if (move_faulted()) {
      out.failure = move_failure();
      log->warn("budget ended before tick {}: {}", tick, out.failure);
      break;
    }
    if (pending_budget_) {
      out.budget_final = std::max(tick, *pending_budget_);
      pending_budget_.reset();
      if (tick >= out.budget_final) break;
    }
    CycleRecord rec;
    rec.tick = tick;
    rec.tick_s = tick_s;
    if (moving && !std::isnan(reached_at)) finish_move();
    if (moving) {
      if (config_.simulate_drops) {  // paper section 3: the cycle is simply dropped
        rec.dropped = true;
        ++out.dropped;
        record(rec);
        continue;
      }
      if (!wait_for_move(loop_.Now() + config_.move_timeout_s)) {
        out.failure = move_failure();
        break;
      }
    }
    // A cycle starts at its tick with a frame exposed after the previous move
    // finished; the first may use the latest frame if the head is still.
    const double frame_after = (tick == 0) ? move_done_s : std::max(tick_s, move_done_s);
    MatchResult m;
    if (!Perceive(frame_after, loop_.Now() + config_.frame_timeout_s, rec, m)) {
      ++out.invalid;
      record(rec);
      continue;
    }
    rec.obs.p_px = m.p_px;
    rec.obs.p_col = m.p_col;
    rec.obs.p2_col = m.p2_col;
    rec.obs.reliable = m.reliable;
    rec.obs.s_r = out.budget_final - 1 - tick;
    rec.obs.executed = out.executed;
    rec.obs.budget = out.budget_initial;
    rec.adjustment_deg = policy.Adjustment(rec.obs);
    if (!std::isfinite(rec.adjustment_deg)) {
      rec.invalid_reason = "policy returned a non-finite adjustment";
      ++out.invalid;
      record(rec);
      continue;
    }
    rec.axis = axis_.MoveTo(rec.adjustment_deg, /*relative=*/true, config_.setpoint_timeout_s);
    if (rec.axis != AxisResult::kOk) {
      // The reason names the cause: the axis' fault (EMCY, bus off, heartbeat
      // lost) or, for a timeout, the unacknowledged set-point.
      rec.invalid_reason = std::string("axis: ") + ToString(rec.axis);
      if (rec.axis == AxisResult::kTimeout) {
        rec.invalid_reason += ": set-point not acknowledged within " + Seconds(config_.setpoint_timeout_s);
      } else if (rec.axis != AxisResult::kLimit) {
        if (const std::optional<AxisFault> f = axis_.fault()) rec.invalid_reason += ": " + f->message;
      }
      ++out.invalid;
      // A set-point beyond the software limits is an expected refusal at the
      // edge of the range (logged at debug); anything else is a fault.
      if (rec.axis == AxisResult::kLimit) {
        log->debug("cycle {}: move refused: {}", tick, ToString(rec.axis));
      } else {
        log->warn("cycle {}: move refused: {}", tick, rec.invalid_reason);
      }
      record(rec);
      if (rec.axis == AxisResult::kLimit) continue;  // a limit refuses one move, not the budget
      out.failure = rec.invalid_reason;
      break;
    }
    rec.valid = true;
    ++out.executed;
    reached_at = std::nan("");
    moving = true;
    out.cycles.push_back(rec);
    moving_cycle = static_cast<int>(out.cycles.size()) - 1;
    axis_.OnTargetReached([&] { reached_at = loop_.Now(); });
    const bool last = tick + 1 >= out.budget_final;
    if (last || !config_.simulate_drops) {
      if (!wait_for_move(loop_.Now() + config_.move_timeout_s)) {
        out.failure = move_failure();
        break;
      }
    }
  }
  if (moving && out.failure.empty()) wait_for_move(loop_.Now() + config_.move_timeout_s);
  if (moving) {
    axis_.OnTargetReached(nullptr);
    if (out.failure.empty()) out.failure = move_failure();
  }

  // The final stereo match gives the trial's result (and the reward).
  CycleRecord fin;
  MatchResult m;
  out.final_valid = !moving && Perceive(move_done_s, loop_.Now() + config_.frame_timeout_s, fin, m);
  out.final_match = m;
  out.final_obs.p_px = m.p_px;
  out.final_obs.p_col = m.p_col;
  out.final_obs.p2_col = m.p2_col;
  out.final_obs.reliable = m.reliable;
  out.final_obs.executed = out.executed;
  out.final_obs.budget = out.budget_initial;
  policy.EndTrial(out.final_obs, out.final_valid);
  out.end_s = loop_.Now();
  return out;
}

}  // namespace verge
