#include "scheduler/scheduler_core.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.h"
#include "common/log.h"
#include "common/yaml_util.h"
#include "profiles/profile_file.h"

namespace verge::sched {

struct SchedulerCore::TaskState {
  bool alive = false;
  bool grant_reader = false;  // matched (only with config.require_grant_reader)
  std::map<std::string, PerformanceProfile> overall;  // by policy
  std::optional<PerformanceProfile> conditional;
  double conditional_received_s = 0.0;
  TaskRequest request;
};

struct SchedulerCore::GrantRecord {
  CycleGrant grant;
  int start_slot = 0;  // frame-relative
  bool outcome = false;
  bool missing = false;  // its outcome was overdue (config.outcome_grace_s); stays a miss if it comes later
};

namespace {
std::shared_ptr<spdlog::logger> Log() { return log::Get("sched"); }
}  // namespace

SchedulerConfig SchedulerConfig::FromYaml(const YAML::Node& n, const std::string& where) {
  SchedulerConfig c;
  if (!n || n.IsNull()) return c;
  RejectUnknownKeys(n, {"horizon_slots", "period_s", "policy", "utility", "use_conditional_profiles", "max_k",
                        "calibration_margin", "calibration_min_outcomes", "frame_start_tolerance_slots"},
                    where);
  c.horizon_slots = YamlGet<int>(n, "horizon_slots", where, c.horizon_slots);
  RequireInRange(c.horizon_slots, 1, 100000, where + ": horizon_slots");
  c.period_s = RequireInRange(YamlGet<double>(n, "period_s", where, c.period_s), 1e-3, 3600, where + ": period_s");
  c.policy = YamlGet<std::string>(n, "policy", where, c.policy);
  MakePolicy(c.policy, where + ": policy");
  if (n["utility"]) c.utility = UtilityFunction::FromYaml(n["utility"], where + ": utility");
  c.use_conditional_profiles = YamlGet<bool>(n, "use_conditional_profiles", where, c.use_conditional_profiles);
  c.max_k = YamlGet<int>(n, "max_k", where, c.max_k);
  RequireInRange(c.max_k, 1, 65535, where + ": max_k");
  c.calibration_margin = RequireInRange(YamlGet<double>(n, "calibration_margin", where, c.calibration_margin), 0, 1,
                                        where + ": calibration_margin");
  c.calibration_min_outcomes = YamlGet<int>(n, "calibration_min_outcomes", where, c.calibration_min_outcomes);
  RequireInRange(c.calibration_min_outcomes, 1, 1e9, where + ": calibration_min_outcomes");
  c.frame_start_tolerance_slots =
      RequireInRange(YamlGet<double>(n, "frame_start_tolerance_slots", where, c.frame_start_tolerance_slots), 0, 0.9,
                     where + ": frame_start_tolerance_slots");
  return c;
}

SchedulerCore::SchedulerCore(SchedulerConfig config)
    : cfg_(std::move(config)),
      policy_(MakePolicy(cfg_.policy, "scheduler: policy")),
      calibration_(cfg_.calibration_margin, cfg_.calibration_min_outcomes) {
  RequireInRange(cfg_.horizon_slots, 1, 100000, "scheduler: horizon_slots");
  RequireInRange(cfg_.period_s, 1e-6, 3600, "scheduler: period_s");
  RequireInRange(cfg_.max_k, 1, 65535, "scheduler: max_k");
}

SchedulerCore::~SchedulerCore() = default;

void SchedulerCore::SetFrameSink(std::function<void(const FrameRecord&)> sink) { sink_ = std::move(sink); }

std::vector<CycleGrant> SchedulerCore::TakeGrants() { return std::exchange(outbox_, {}); }

double SchedulerCore::next_frame_start_s() const {
  if (!started_) return cfg_.first_frame_s;
  return frames_.back().start_s + cfg_.frame_length_s();
}

const FrameRecord* SchedulerCore::current_frame() const { return started_ ? &frames_.back() : nullptr; }

std::vector<std::string> SchedulerCore::live_tasks() const {
  std::vector<std::string> out;
  for (const auto& [name, ts] : tasks_)
    if (ts->alive) out.push_back(name);
  return out;
}

Verdict SchedulerCore::Reject(double now_s, const std::string& what, const std::string& task, const std::string& reason) {
  Log()->warn("rejected {} task={} reason=\"{}\"", what, task.empty() ? "-" : task, reason);
  if (rejections_.size() >= 256) rejections_.erase(rejections_.begin());
  rejections_.push_back({now_s, what, task, reason});
  return {false, reason};
}

const PerformanceProfile* SchedulerCore::PlanningProfileOf(const TaskState& ts, double now_s) const {
  const PerformanceProfile* serving = nullptr;
  for (const auto& [policy, p] : ts.overall)
    if (p.serving) serving = &p;
  if (!serving && ts.overall.size() == 1) serving = &ts.overall.begin()->second;
  if (cfg_.use_conditional_profiles && ts.conditional && now_s - ts.conditional_received_s < cfg_.frame_length_s() &&
      (!serving || ts.conditional->policy == serving->policy))
    return &*ts.conditional;
  return serving;
}

bool SchedulerCore::Plannable(const TaskState& ts) const {
  return ts.alive && (ts.grant_reader || !cfg_.require_grant_reader);
}

const PerformanceProfile* SchedulerCore::PlanningProfile(const std::string& task, double now_s) const {
  const auto it = tasks_.find(task);
  return it == tasks_.end() ? nullptr : PlanningProfileOf(*it->second, now_s);
}

double SchedulerCore::ColumnsOf(const std::string& task, double p_px, double now_s) const {
  const PerformanceProfile* p = PlanningProfile(task, now_s);
  return p_px / (p ? p->column_px : PerformanceProfile{}.column_px);
}

Verdict SchedulerCore::OnProfile(const PerformanceProfile& p, double now_s) { return OnProfile(p, now_s, now_s); }

Verdict SchedulerCore::OnProfile(const PerformanceProfile& p, double now_s, double published_s) {
  if (std::string why = ValidateProfile(p, cfg_.max_k); !why.empty()) return Reject(now_s, "profile", p.task, why);
  auto& slot = tasks_[p.task];
  if (!slot) slot = std::make_unique<TaskState>();
  TaskState& ts = *slot;
  const PerformanceProfile* before = PlanningProfileOf(ts, now_s);
  const std::vector<double> before_curve = before ? cfg_.utility.Curve(*before) : std::vector<double>{};
  const bool was_alive = ts.alive;
  ts.alive = true;
  if (p.condition.empty()) {
    if (p.serving)
      for (auto& [policy, other] : ts.overall) other.serving = false;
    ts.overall[p.policy] = p;
  } else {
    ts.conditional = p;
    ts.conditional_received_s = std::min(published_s, now_s);
  }
  const PerformanceProfile* after = PlanningProfileOf(ts, now_s);
  if (!was_alive || (after && cfg_.utility.Curve(*after) != before_curve)) Plan(now_s, "profile");
  return {};
}

Verdict SchedulerCore::OnRequest(const TaskRequest& r, double now_s) {
  const auto it = tasks_.find(r.task);
  if (it == tasks_.end() || !it->second->alive) return Reject(now_s, "request", r.task, "unknown task (no profile, or not alive)");
  if (!(std::isfinite(r.weight) && r.weight >= 0 && r.weight <= 1e6))
    return Reject(now_s, "request", r.task, fmt::format("weight {} is not in [0, 1e6]", r.weight));
  if (r.required_success && !(*r.required_success >= 0 && *r.required_success <= 1))
    return Reject(now_s, "request", r.task, fmt::format("required success {} is not in [0, 1]", *r.required_success));
  if (r.deadline_after_frame_start_s &&
      !(std::isfinite(*r.deadline_after_frame_start_s) && *r.deadline_after_frame_start_s >= 0))
    return Reject(now_s, "request", r.task, fmt::format("deadline {} s is negative or not finite", *r.deadline_after_frame_start_s));
  if (r.max_k < -1 || r.max_k > cfg_.max_k)
    return Reject(now_s, "request", r.task, fmt::format("max_k {} is not in -1..{}", r.max_k, cfg_.max_k));
  it->second->request = r;
  Plan(now_s, "request");
  return {};
}

Verdict SchedulerCore::OnOutcome(const TaskOutcome& o, double now_s) {
  const auto it = grants_.find(o.grant);
  if (it == grants_.end())
    return Reject(now_s, "outcome", o.task, fmt::format("unknown grant {}.{}", o.grant.epoch, o.grant.sequence));
  GrantRecord& g = *it->second;
  if (g.grant.task != o.task)
    return Reject(now_s, "outcome", o.task, fmt::format("grant {} belongs to task '{}'", o.grant.sequence, g.grant.task));
  if (g.outcome) return Reject(now_s, "outcome", o.task, fmt::format("second outcome for grant {}", o.grant.sequence));
  if (o.cycles_executed < 0 || o.cycles_executed > g.grant.cycles)
    return Reject(now_s, "outcome", o.task, fmt::format("cycles_executed {} not in 0..{}", o.cycles_executed, g.grant.cycles));
  if (!std::isfinite(o.final_p_cols)) return Reject(now_s, "outcome", o.task, "final_p_cols is not finite");
  g.outcome = true;
  // Success and utility follow from what was executed: a grant that ran no
  // cycle achieved nothing, whatever it reports.
  const bool success = o.success && o.cycles_executed > 0;
  if (calibration_.Record(o.task, g.grant.cycles, g.grant.predicted_success, success)) {
    Log()->warn("calibration task={} worst_error={:.3f} margin={:.3f} note=\"profile disagrees with outcomes\"", o.task,
                calibration_.worst_error(o.task), calibration_.margin());
  }
  if (FrameRecord* fr = FindFrame(g.grant.frame)) {
    for (TaskPlan& tp : fr->tasks) {
      if (tp.grant == o.grant) tp.realised = tp.weight * cfg_.utility.Realised(success, o.final_p_cols, o.cycles_executed);
    }
    Summarise(*fr);
    ReportFrames(false);
  }
  return {};
}

void SchedulerCore::OnTaskJoined(const std::string& task, double now_s) {
  auto& slot = tasks_[task];
  if (!slot) slot = std::make_unique<TaskState>();
  if (slot->alive) return;
  slot->alive = true;
  Plan(now_s, "joined");
}

void SchedulerCore::OnTaskLeft(const std::string& task, double now_s) {
  if (tasks_.erase(task) == 0) return;
  Log()->info("task left task={}", task);
  Plan(now_s, "left");
}

void SchedulerCore::OnLivelinessLost(const std::string& task, double now_s) {
  const auto it = tasks_.find(task);
  if (it == tasks_.end() || !it->second->alive) return;
  it->second->alive = false;
  Log()->warn("liveliness lost task={}", task);
  Plan(now_s, "liveliness");
}

void SchedulerCore::SetGrantReader(const std::string& task, bool matched, double now_s) {
  const auto it = tasks_.find(task);
  if (it == tasks_.end() || it->second->grant_reader == matched) return;
  it->second->grant_reader = matched;
  if (cfg_.require_grant_reader && it->second->alive) Plan(now_s, matched ? "grant-reader" : "grant-reader-lost");
}

void SchedulerCore::CheckOutcomes(double now_s) {
  latest_now_s_ = std::max(latest_now_s_, now_s);
  if (cfg_.outcome_grace_s < 0) return;
  for (FrameRecord& fr : frames_)
    if (MarkMissing(fr, now_s, false)) Summarise(fr);
}

bool SchedulerCore::MarkMissing(FrameRecord& fr, double now_s, bool aged) {
  if (cfg_.outcome_grace_s < 0) return false;
  bool changed = false;
  for (const TaskPlan& tp : fr.tasks) {
    // A task that left or lost liveliness had its grant cut: no outcome is expected of it.
    if (!tp.grant || tp.cycles <= 0 || tp.realised || !tp.active) continue;
    const auto it = grants_.find(*tp.grant);
    if (it == grants_.end()) continue;
    GrantRecord& g = *it->second;
    if (g.outcome || g.missing || g.grant.cycles <= 0) continue;
    const double overdue_s = now_s - (g.grant.deadline_s + cfg_.outcome_grace_s);
    if (!aged && overdue_s < 0) continue;
    g.missing = changed = true;
    ++outcomes_missing_;
    Log()->warn("outcome missing task={} grant={}.{} frame={} cycles={} ended_s_ago={:.3f} "
                "note=\"counted as a deadline miss\"",
                g.grant.task, g.grant.id.epoch, g.grant.id.sequence, fr.frame, g.grant.cycles,
                now_s - g.grant.deadline_s);
  }
  return changed;
}

void SchedulerCore::OnTime(double now_s) {
  CheckOutcomes(now_s);
  const double len = cfg_.frame_length_s();
  // Tolerates rounding: n * len and start + len may differ in the last bit.
  if (now_s < next_frame_start_s() - 1e-9 * len) return;
  const uint64_t n = static_cast<uint64_t>(std::floor((now_s - cfg_.first_frame_s) / len + 1e-9));
  if (started_ && n <= frames_.back().frame) return;
  FrameRecord fr;
  fr.frame = n;
  fr.start_s = cfg_.first_frame_s + static_cast<double>(n) * len;
  fr.policy = cfg_.policy;
  frames_.push_back(std::move(fr));
  started_ = true;
  ReportFrames(false);
  const double start = frames_.back().start_s;
  Plan(now_s - start < cfg_.frame_start_tolerance_slots * cfg_.period_s ? start : now_s, "frame");
}

FrameRecord* SchedulerCore::FindFrame(uint64_t frame) {
  for (auto& f : frames_)
    if (f.frame == frame) return &f;
  return nullptr;
}

void SchedulerCore::Issue(GrantRecord& g) {
  FrameRecord& fr = frames_.back();
  g.grant.start_s = fr.start_s + g.start_slot * cfg_.period_s;
  g.grant.deadline_s = g.grant.start_s + g.grant.cycles * cfg_.period_s;
  outbox_.push_back(g.grant);
}

namespace {

// The index in fr.tasks of the plan of task `name` (added when missing).
size_t PlanIndexOf(FrameRecord& fr, const std::string& name) {
  for (size_t i = 0; i < fr.tasks.size(); ++i)
    if (fr.tasks[i].task == name) return i;
  fr.tasks.push_back(TaskPlan{});
  fr.tasks.back().task = name;
  return fr.tasks.size() - 1;
}

}  // namespace

// One plan of the current frame from slot `now`: withdraw the grants of tasks
// that are gone, build every live task's demand over the rest of the frame,
// let the policy allocate, reconcile the allocation with the grants already
// issued (new grants, revisions), and log the plan.
void SchedulerCore::Plan(double now_s, const char* why) {
  if (!started_) return;
  const auto t0 = std::chrono::steady_clock::now();
  FrameRecord& fr = frames_.back();
  const int H = cfg_.horizon_slots;
  const double rel = (now_s - fr.start_s) / cfg_.period_s;
  const int now_slot = std::clamp(static_cast<int>(std::ceil(rel - 1e-9)), 0, H);
  if (now_slot >= H) return;

  WithdrawGone(fr, now_slot, now_s);
  std::vector<PlanEntry> entries;
  const AllocationProblem prob = BuildDemands(fr, now_slot, now_s, entries);
  const Allocation a = policy_->Allocate(prob);
  for (const PlanEntry& e : entries) fr.tasks[e.plan].unmet_reason.clear();
  for (const auto& u : a.unmet) fr.tasks[entries[static_cast<size_t>(u.task)].plan].unmet_reason = u.reason;
  Reconcile(fr, now_slot, a, entries);

  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  fr.decision_us.push_back(us);
  ++fr.plans;
  Summarise(fr);
  LogPlan(fr, why, now_slot, us);
}

void SchedulerCore::WithdrawGone(FrameRecord& fr, int now_slot, double now_s) {
  // Tasks that are gone: withdraw grants not started, cut running ones.
  for (TaskPlan& tp : fr.tasks) {
    const auto it = tasks_.find(tp.task);
    const bool live = it != tasks_.end() && Plannable(*it->second) && PlanningProfileOf(*it->second, now_s);
    if (live || !tp.active) continue;
    tp.active = false;
    if (!tp.grant) continue;
    GrantRecord& g = *grants_[*tp.grant];
    const int end = g.start_slot + g.grant.cycles;
    if (g.grant.cycles == 0 || end <= now_slot) continue;
    const int keep = std::max(0, now_slot - g.start_slot);
    g.grant.cycles = keep;
    if (keep == 0) g.start_slot = now_slot;
    ++g.grant.revision;
    ++fr.shortened;
    tp.cycles = keep;
    Issue(g);
  }
}

AllocationProblem SchedulerCore::BuildDemands(FrameRecord& fr, int now_slot, double now_s,
                                              std::vector<PlanEntry>& entries) {
  // The problem over the rest of the frame.
  AllocationProblem prob;
  prob.horizon_slots = cfg_.horizon_slots - now_slot;
  for (const auto& [name, ts] : tasks_) {
    if (!Plannable(*ts)) continue;
    const PerformanceProfile* prof = PlanningProfileOf(*ts, now_s);
    if (!prof) continue;
    const size_t plan_index = PlanIndexOf(fr, name);
    TaskPlan& tp = fr.tasks[plan_index];
    tp.active = true;
    GrantRecord* g = tp.grant ? grants_[*tp.grant].get() : nullptr;
    int elapsed = -1;
    if (g && g->grant.cycles > 0) {
      if (g->start_slot + g->grant.cycles <= now_slot) continue;  // done in this frame
      if (g->start_slot < now_slot) elapsed = now_slot - g->start_slot;
    }
    const TaskRequest& req = ts->request;
    const int kmax = std::min(prof->max_k(), req.max_k >= 0 ? req.max_k : cfg_.max_k);
    tp.weight = req.weight;
    tp.required_success = req.required_success;
    tp.deadline_slot = req.deadline_after_frame_start_s
                           ? static_cast<int>(std::floor(*req.deadline_after_frame_start_s / cfg_.period_s + 1e-9))
                           : -1;
    tp.utility = cfg_.utility.Curve(*prof, kmax);
    tp.success.assign(static_cast<size_t>(kmax) + 1, 0.0);
    for (int k = 0; k <= kmax; ++k) tp.success[static_cast<size_t>(k)] = prof->success_rate(k);
    tp.condition = prof->condition;

    TaskDemand d;
    d.name = name;
    d.weight = tp.weight;
    d.required_success = tp.required_success;
    if (tp.deadline_slot >= 0) d.deadline_slot = std::max(0, tp.deadline_slot - now_slot);
    const int offset = std::max(elapsed, 0);
    const int top = elapsed >= 0 ? std::min(g->grant.cycles, kmax) : kmax;
    for (int k = offset; k <= std::max(top, offset); ++k) {
      const size_t kk = static_cast<size_t>(std::min(k, kmax));
      d.utility.push_back(tp.utility[kk]);
      d.success.push_back(tp.success[kk]);
    }
    d.pinned_first = elapsed >= 0;
    prob.tasks.push_back(std::move(d));
    entries.push_back({plan_index, elapsed});
  }
  return prob;
}

void SchedulerCore::Reconcile(FrameRecord& fr, int now_slot, const Allocation& a,
                              const std::vector<PlanEntry>& entries) {
  for (size_t i = 0; i < entries.size(); ++i) {
    TaskPlan& tp = fr.tasks[entries[i].plan];
    const int elapsed = entries[i].elapsed;
    const int x = a.cycles[i];
    const int total = std::max(elapsed, 0) + x;
    const int start = elapsed >= 0 ? -1 : now_slot + std::max(a.start_slot[i], 0);
    const double r = tp.success[static_cast<size_t>(std::min<size_t>(total, tp.success.size() - 1))];
    GrantRecord* g = tp.grant ? grants_[*tp.grant].get() : nullptr;
    tp.cycles = total;
    if (!g) {
      if (total == 0) continue;
      auto rec = std::make_unique<GrantRecord>();
      rec->grant.id = {cfg_.epoch, next_sequence_++};
      rec->grant.task = tp.task;
      rec->grant.frame = fr.frame;
      rec->grant.period_s = cfg_.period_s;
      rec->grant.cycles = total;
      rec->grant.predicted_success = r;
      rec->grant.profile_condition = tp.condition;
      rec->start_slot = start;
      tp.grant = rec->grant.id;
      Issue(*rec);
      grants_[rec->grant.id] = std::move(rec);
      continue;
    }
    const bool changed = total != g->grant.cycles || (elapsed < 0 && start != g->start_slot) ||
                         tp.condition != g->grant.profile_condition;
    if (!changed) continue;
    if (total < g->grant.cycles) ++fr.shortened;
    g->grant.cycles = total;
    if (elapsed < 0) g->start_slot = start;
    g->grant.predicted_success = r;
    g->grant.profile_condition = tp.condition;
    ++g->grant.revision;
    Issue(*g);
  }
}

void SchedulerCore::LogPlan(const FrameRecord& fr, const char* why, int now_slot, double decision_us) const {
  std::string grants, unmet;
  for (const TaskPlan& tp : fr.tasks) {
    grants += fmt::format("{}{}:{}", grants.empty() ? "" : ",", tp.task, tp.cycles);
    if (!tp.unmet_reason.empty()) unmet += fmt::format("{}{}: {}", unmet.empty() ? "" : "; ", tp.task, tp.unmet_reason);
  }
  Log()->info("plan frame={} why={} slot={} policy={} predicted_utility={:.4f} grants={} unmet=\"{}\" decision_us={:.1f}",
              fr.frame, why, now_slot, cfg_.policy, fr.predicted_utility, grants, unmet, decision_us);
}

void SchedulerCore::Summarise(FrameRecord& fr) {
  fr.predicted_utility = fr.realised_utility = 0;
  fr.grants = fr.outcomes = fr.requirements = fr.requirements_met = fr.deadline_misses = fr.outcomes_missing = 0;
  for (const TaskPlan& tp : fr.tasks) {
    if (tp.utility.empty()) continue;
    const size_t k = static_cast<size_t>(std::min<size_t>(tp.cycles, tp.utility.size() - 1));
    fr.predicted_utility += tp.weight * tp.utility[k];
    if (tp.cycles > 0) {
      ++fr.grants;
      if (tp.realised) {
        ++fr.outcomes;
        fr.realised_utility += *tp.realised;
      }
      const GrantRecord& g = *grants_[*tp.grant];
      if (g.missing) ++fr.outcomes_missing;
      if (g.missing || (tp.deadline_slot >= 0 && g.start_slot + g.grant.cycles > tp.deadline_slot)) ++fr.deadline_misses;
    } else {
      fr.realised_utility += tp.weight * tp.utility[0];
    }
    if (tp.required_success) {
      ++fr.requirements;
      if (tp.success[k] >= *tp.required_success) ++fr.requirements_met;
    }
  }
}

void SchedulerCore::ReportFrames(bool force_all) {
  while (!frames_.empty()) {
    FrameRecord& f = frames_.front();
    const bool current = frames_.size() == 1 && started_;
    const bool aged = !current && !f.complete() && frames_.size() > 2;
    const bool ready = force_all || (!current && (f.complete() || frames_.size() > 2));
    if (!ready) break;
    // Reported without all its outcomes: those overdue (or, two frames on, all) are missing.
    if (MarkMissing(f, latest_now_s_, aged)) Summarise(f);
    Log()->info("frame frame={} predicted_utility={:.4f} realised_utility={:.4f} outcomes={}/{} requirements_met={}/{} "
                "deadline_misses={} outcomes_missing={} shortened={}",
                f.frame, f.predicted_utility, f.realised_utility, f.outcomes, f.grants, f.requirements_met,
                f.requirements, f.deadline_misses, f.outcomes_missing, f.shortened);
    if (sink_) sink_(f);
    for (const TaskPlan& tp : f.tasks)
      if (tp.grant) grants_.erase(*tp.grant);
    if (current) started_ = false;
    frames_.pop_front();
    if (current) break;
  }
}

void SchedulerCore::Finish() { ReportFrames(true); }

}  // namespace verge::sched
