#include "vergence_component/vergence_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <opencv2/core.hpp>

#include "can/bus_factory.h"
#include "can/cia402_axis.h"
#include "common/error.h"
#include "common/log.h"
#include "dds/convert.h"
#include "profiles/profile_file.h"
#include "profiles/statistics.h"

namespace verge::component {
namespace {

std::shared_ptr<spdlog::logger> Log() {
  static auto log = log::Get("vergence");
  return log;
}

double Clamp(double v, double lim) { return std::isfinite(v) ? std::clamp(v, -lim, lim) : 0.0; }

dds::msg::DriveState DriveStateOf(const HeadAxis& axis) {
  switch (axis.state()) {
    case AxisState::kIdle: return dds::msg::DRIVE_IDLE;
    case AxisState::kMoving: return dds::msg::DRIVE_MOVING;
    case AxisState::kFault: return dds::msg::DRIVE_FAULT;
    case AxisState::kDisabled: break;
  }
  return dds::msg::DRIVE_DISABLED;
}

// The table as online learning continues it: its step-size floor, and the
// measured reward (a head has no ground truth).
QTable ForOnlineLearning(const QTable& table, double min_alpha) {
  LearningConfig cfg = table.config();
  cfg.min_alpha = min_alpha;
  cfg.reward = LearningConfig::Reward::kMeasured;
  QTable out(cfg);
  out.raw_q() = table.raw_q();
  out.raw_visits_sa() = table.raw_visits_sa();
  out.raw_visits_s() = table.raw_visits_s();
  return out;
}

FoveaConfig FoveaConfigFor(MatcherKind matcher) {
  FoveaConfig f;
  f.matcher = matcher;
  return f;
}

}  // namespace

VergenceApp::VergenceApp(VergenceConfig config)
    : config_(std::move(config)),
      matcher_(FoveaConfigFor(config_.matcher)),
      tracker_(config_.task),
      pin_(config_.grants.scheduler_participant) {
  ValidateVergenceConfig(config_, "vergence_component configuration");
  limits_ = dds::GrantLimits{.period_s = config_.executor.tick_period_s / config_.time_scale,
                             .period_tolerance = config_.grants.period_tolerance,
                             .max_duration_s = config_.grants.max_duration_s,
                             .max_start_ahead_s = config_.grants.max_start_ahead_s,
                             .max_pending = static_cast<size_t>(config_.grants.max_pending)};
  LoadOrTrain();
  // After training (its evaluator threads must not run SCHED_FIFO), before
  // the loop, DDS and CAN threads exist: they inherit the policy.
  cv::setNumThreads(config_.opencv_threads);
  const std::string sched = ApplyRealtime(config_.realtime);
  loop_ = EventLoop::MakeReal(config_.time_scale);
  clock_.emplace(*loop_);
  // DDS before the drives: creating a participant takes a while, and once the
  // axes are up the loop must keep running to keep the heartbeats going.
  participant_ = std::make_unique<dds::Participant>(dds::ParticipantOptionsFor(config_.dds, "vergence-" + config_.task));
  skew_ = std::make_unique<dds::ClockSkewMonitor>(dds::ClockSkewOptions{.tolerance_s = config_.clock_skew_tolerance_s});
  if (config_.camera_source == "dds") {
    camera_ = std::make_unique<DdsStereoCamera>(*loop_, *clock_, *participant_, config_.sync_tolerance_s, skew_.get());
  } else {
    camera_ = std::make_unique<VideoStereoCamera>(*loop_, config_.video);
  }
  profile_writer_ = std::make_unique<dds::Writer<dds::msg::PerformanceProfile>>(*participant_);
  outcome_writer_ = std::make_unique<dds::Writer<dds::msg::TaskOutcome>>(*participant_);
  telemetry_writer_ = std::make_unique<dds::Writer<dds::msg::VergenceTelemetry>>(*participant_);
  BootAxes();
  // Peer names first (the known ones are replayed now): the pin needs them.
  participant_->OnPeerEvent([this](const dds::PeerEvent& e) {
    pin_.OnPeer(e.name, e.guid_prefix, e.kind == dds::PeerEvent::Kind::kDiscovered);
  });
  // The grant reader last: no grant arrives before everything that serves it exists.
  grant_reader_ = std::make_unique<dds::Reader<dds::msg::CycleGrant>>(
      *participant_,
      dds::Reader<dds::msg::CycleGrant>::Options{
          .on_sample = [this](const dds::msg::CycleGrant& g, const dds::SampleMeta& meta) { OnGrant(g, meta); },
          .on_matched =
              [this](const dds::MatchEvent& e) {
                pin_.OnWriter(e.participant, e.peer, e.matched);
                // A grant writer matched (again, after a cut longer than the
                // lease): that scheduler has forgotten this task; the profiles
                // again (a durable sample is not delivered twice to one reader).
                if (e.matched) loop_->Post([this] { PublishProfiles(); });
              }});
  Log()->info("up task={} bus={} {} time_scale={} K={} profiles={} camera={} scheduling='{}'", config_.task,
              bus_->name(), dds::Describe(config_.dds), config_.time_scale, max_k_, profiles_.size(), config_.camera_source,
              sched);
}

VergenceApp::~VergenceApp() {
  // Reverse order of creation: the grant reader, the axes, the master and the
  // bus, then the other DDS entities and the participant.
  grant_reader_.reset();
  axes_.clear();
  master_.reset();
  bus_.reset();
  telemetry_writer_.reset();
  outcome_writer_.reset();
  profile_writer_.reset();
  camera_.reset();
  participant_.reset();
}

void VergenceApp::LoadOrTrain() {
  if (config_.train.enabled) {
    Learned learned = TrainAndEvaluate(config_.train, config_.task, config_.matcher);
    learner_ = std::move(learned.learner);
    profiles_ = std::move(learned.profiles);
  } else {
    learner_ = std::make_unique<LearnerState>(LoadLearnerState(config_.qtable));
    RequireMatcher(*learner_, config_.matcher, config_.qtable);
    profiles_ = LoadProfiles(config_.profiles);
  }
  max_k_ = learner_->table.config().max_cycles;
  if (profiles_.empty()) throw InputError(config_.profiles, "holds no profile");
  for (auto& p : profiles_) {
    p.task = config_.task;
    if (p.max_k() != max_k_) {
      throw InputError(config_.profiles, "profile '" + p.policy + "' has K = " + std::to_string(p.max_k()) +
                                             " but the Q-table has K = " + std::to_string(max_k_));
    }
  }
  if (config_.online.enabled) {
    if (config_.online.checkpoint.empty()) config_.online.checkpoint = config_.qtable + ".online.yaml";
    // Online learning resumes from its own last checkpoint (a restart after a
    // crash or SIGKILL loses at most checkpoint_every grants); a corrupt or
    // mismatched checkpoint is refused (InputError naming it), never overwritten.
    if (!config_.train.enabled && std::filesystem::exists(config_.online.checkpoint)) {
      LearnerState resumed = LoadLearnerState(config_.online.checkpoint);
      RequireCompatible(resumed.table.config(), learner_->table.config(), config_.online.checkpoint);
      RequireMatcher(resumed, config_.matcher, config_.online.checkpoint);
      Log()->warn("online learning resumes from {} at trial {} (the Q-table file {} is at trial {})",
                  config_.online.checkpoint, resumed.trials_done, config_.qtable, learner_->trials_done);
      *learner_ = std::move(resumed);
    }
    if (learner_->table.config().reward == LearningConfig::Reward::kTruth) {
      // A head has no ground truth: online updates reward the measured match.
      Log()->info("online learning rewards -|p_px| of the measured match (the table was trained on the simulator's truth)");
    }
    learner_->table = ForOnlineLearning(learner_->table, config_.online.min_alpha);
    explorer_ = std::make_unique<Explorer>(learner_->table, learner_->seed ^ 0x9e3779b97f4a7c15ULL);
    if (!learner_->explorer_rng.empty()) explorer_->LoadRng(learner_->explorer_rng);
  }
}

void VergenceApp::BootAxes() {
  bus_ = can::MakeBus(*loop_, config_.bus);
  can::MasterConfig mc;
  mc.sync_period_s = config_.sync_period_s;
  master_ = std::make_unique<can::CanOpenMaster>(*loop_, *bus_, mc);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                             std::chrono::duration<double>(config_.boot_wait_s));
  for (const std::string& file : config_.axes) {
    can::AxisConfig axis = can::ScaleHeartbeats(can::LoadAxisConfig(file), config_.time_scale);
    axes_.push_back(std::make_unique<can::Cia402Axis>(*master_, axis));
    HeadAxis& a = *axes_.back();
    AxisResult r = a.Boot();
    while (r != AxisResult::kOk && std::chrono::steady_clock::now() < give_up && !stop_) r = a.Boot();
    if (r != AxisResult::kOk) {
      throw std::runtime_error("axis " + axis.name + " (node 0x" + fmt::format("{:02x}", axis.node_id) +
                               ") did not boot on " + bus_->name() + " within " + std::to_string(config_.boot_wait_s) +
                               " s: " + ToString(r) + (a.fault() ? " (" + a.fault()->message + ")" : ""));
    }
    if ((r = a.Enable(1.0)) != AxisResult::kOk) {
      throw std::runtime_error("axis " + axis.name + " did not enable: " + ToString(r));
    }
    if (axis.name == "vergence") vergence_ = &a;
    if (axis.name == "pan") pan_ = &a;
    if (axis.name == "tilt") tilt_ = &a;
    Log()->info("axis={} booted and enabled position_deg={:.3f}", axis.name, a.actual_position_deg());
  }
  if (!vergence_) throw InputError("axes", "no axis named 'vergence' among the axis files");
  head_still_since_s_ = loop_->Now();
}

void VergenceApp::PublishProfiles() {
  // The overall profiles; a conditional one goes out when the state changes.
  for (const PerformanceProfile& p : profiles_) {
    if (!p.condition.empty()) continue;
    if (profile_writer_->Write(dds::ToMsg(p))) ++stats_.profile_publications;
  }
  last_republish_unix_s_ = UnixTimeNow();
  profiles_dirty_ = false;
}

void VergenceApp::PublishConditionalProfile(const MatchResult& latest) {
  // The profile conditioned on the state of the latest valid frame,
  // published (freshly timestamped) whenever that state changes.
  const std::string label = ConditionLabel(PQuantizer::Default().Bin(std::abs(latest.p_px)), latest.reliable);
  if (label == last_condition_) return;
  last_condition_ = label;
  for (PerformanceProfile& p : profiles_) {
    if (p.condition != label) continue;
    p.computed_at_unix_s = UnixTimeNow();
    if (profile_writer_->Write(dds::ToMsg(p))) ++stats_.profile_publications;
  }
}

void VergenceApp::RejectGrant(const dds::msg::CycleGrant& grant, const std::string& why) {
  const uint64_t n = ++rejected_;
  // The first 20, then every 1000th: a flood must not flood the log.
  if (n <= 20 || n % 1000 == 0) {
    Log()->warn("grant {} rev {} rejected (#{}): {}", dds::ToString(grant.id()), grant.revision(), n, why);
  }
  loop_->Post([this] { stats_.grants_rejected = rejected_.load(); });
}

void VergenceApp::OnGrant(const dds::msg::CycleGrant& grant, const dds::SampleMeta& meta) {
  const double received = UnixTimeNow();
  if (grant.task().to_string() != config_.task) {  // another task's: not ours to judge
    loop_->Post([this] { ++stats_.grants_ignored; });
    return;
  }
  if (const std::string why = pin_.Check(meta.participant); !why.empty()) return RejectGrant(grant, why);
  skew_->Observe({"scheduler", "verge/cycle_grant", "issued_at_unix_s"}, grant.issued_at_unix_s(), received);
  const auto r = tracker_.Accept(grant, received, meta.writer);
  if (r.decision == dds::GrantTracker::Decision::kRejectForeignWriter) return RejectGrant(grant, r.reason);
  if (!r.acts()) {
    Log()->info("grant {} rev {} ignored: {} {}", dds::ToString(grant.id()), grant.revision(), ToString(r.decision),
                r.reason);
    loop_->Post([this] { ++stats_.grants_ignored; });
    return;
  }
  loop_->Post([this, grant, r, received] { ApplyDecision(grant, r, received); });
}

// A new grant or a larger revision beyond the `grants:` limits is refused; a
// refused new grant gets its one outcome (nothing executed, the reason).
bool VergenceApp::RefusedByLimits(const dds::msg::CycleGrant& grant, bool revision, double received) {
  const std::string why = dds::CheckGrantLimits(grant, limits_, received, queue_.size(), revision);
  if (why.empty()) return false;
  RejectGrant(grant, why);
  if (!revision) {
    Pending p{grant, grant.cycles(), grant.revision(), received};
    PublishOutcome(p, 0, 0, grant.cycles(), nullptr, "grant refused: " + why);
  }
  return true;
}

int VergenceApp::RunBudgetFor(int total) const {
  return config_.online.enabled ? total : std::min(total, max_k_);
}

void VergenceApp::ApplyDecision(const dds::msg::CycleGrant& grant, dds::GrantTracker::Result r, double received) {
  using D = dds::GrantTracker::Decision;
  const auto key = dds::KeyOf(grant.id());
  if (r.decision != D::kRevoke && RefusedByLimits(grant, r.decision == D::kRevise, received)) return;
  if (r.decision == D::kStart) {
    ++stats_.grants_started;
    queue_.push_back(Pending{grant, r.cycles, grant.revision(), received});
    return;
  }
  ++stats_.revisions;
  if (current_ && dds::KeyOf(current_->grant.id()) == key) {
    current_->total = r.cycles;
    current_->revision = grant.revision();
    if (current_executor_) current_executor_->SetBudget(RunBudgetFor(r.cycles));
    Log()->info("grant {} revised to {} cycles (rev {})", dds::ToString(grant.id()), r.cycles, grant.revision());
    return;
  }
  for (auto it = queue_.begin(); it != queue_.end(); ++it) {
    if (dds::KeyOf(it->grant.id()) != key) continue;
    it->total = r.cycles;
    it->revision = grant.revision();
    if (r.cycles == 0) {
      Pending p = *it;
      queue_.erase(it);
      PublishOutcome(p, 0, 0, 0, nullptr, "");
    }
    return;
  }
}

void VergenceApp::PublishTelemetry(const Pending& p, const CycleRecord& rec) {
  Log()->debug("grant {} cycle {} dropped={} valid={} reason='{}' p_px={:.2f} action_deg={:.2f} duration_s={:.3f}",
               dds::ToString(p.grant.id()), rec.tick, rec.dropped, rec.valid, rec.invalid_reason, rec.obs.p_px,
               rec.adjustment_deg, rec.duration_s);
  dds::msg::VergenceTelemetry t;
  t.task(config_.task);
  t.grant_id(p.grant.id());
  t.cycle_index(static_cast<uint16_t>(std::clamp(rec.tick, 0, 65535)));
  // The pair's own number: the camera keeps only its last few pairs, which a
  // cycle's move outlasts (SequenceOf found none and reported 0).
  t.frame_sequence(rec.frame_sequence);
  t.dropped(rec.dropped);
  t.match_valid(rec.valid);
  t.p_col(std::clamp(rec.obs.p_col, -dds::kMaxAbsColumn, dds::kMaxAbsColumn));
  t.p2_col(std::clamp(rec.obs.p2_col, -dds::kMaxAbsColumn, dds::kMaxAbsColumn));
  t.p_px(Clamp(rec.obs.p_px, dds::kMaxAbsPPx));
  t.action_deg(Clamp(rec.adjustment_deg, 360.0));
  t.vergence_deg(Clamp(vergence_->actual_position_deg(), 360.0));
  t.pan_deg(pan_ ? Clamp(pan_->actual_position_deg(), 360.0) : 0.0);
  t.tilt_deg(tilt_ ? Clamp(tilt_->actual_position_deg(), 360.0) : 0.0);
  t.cycle_duration_s(std::isfinite(rec.duration_s) ? std::clamp(rec.duration_s, 0.0, dds::kMaxCycleDurationS) : 0.0);
  t.drive_state(DriveStateOf(*vergence_));
  t.t_unix_s(UnixTimeNow());
  if (telemetry_writer_->Write(t)) ++stats_.telemetry;
}

void VergenceApp::PublishOutcome(const Pending& p, int executed, int dropped, int returned, const BudgetOutcome* out,
                                 const std::string& failure) {
  dds::msg::TaskOutcome o;
  o.grant_id(p.grant.id());
  o.revision(p.revision);
  o.task(config_.task);
  o.cycles_executed(static_cast<uint16_t>(executed));
  o.cycles_dropped(static_cast<uint16_t>(dropped));
  o.cycles_returned(static_cast<uint16_t>(std::max(0, returned)));
  if (out && out->final_valid) PublishConditionalProfile(out->final_match);
  // A grant's success is what its cycles achieved: with none executed (all
  // dropped, withdrawn, no usable frame) the final match, however good, is
  // not the grant's doing, and the grant reports no success.
  const bool success = executed > 0 && out && out->final_valid && out->final_match.reliable;
  o.success(success);
  o.final_p_px(out && out->final_valid ? Clamp(out->final_match.p_px, dds::kMaxAbsPPx) : 0.0);
  // The task's own score, as the paper scores a trial: 1 for success (p, p'
  // adjacent), else 0. The scheduler scores the outcome with its utility rule
  // from success, final_p_px and cycles_executed (scheduler/utility.h).
  o.utility(success ? 1.0 : 0.0);
  o.finished_at_unix_s(UnixTimeNow());
  o.failure(failure.substr(0, dds::msg::kMaxReasonLength));
  if (outcome_writer_->Write(o)) ++stats_.outcomes;
  tracker_.Finish(p.grant.id());
}

// When the first set-point of a grant went out and what followed (the
// latency figures of docs/BENCHMARKS.md).
struct VergenceApp::GrantTiming {
  double first_setpoint_unix = 0, first_setpoint_s = 0, first_move_done_s = 0, first_frame_ready_s = 0;
  double last_match_wall_s = 0;  // wall time of the latest stereo match
};

ExecutorConfig VergenceApp::ExecutorConfigFor(double period_s) const {
  ExecutorConfig ec = config_.executor;
  ec.tick_period_s = period_s;
  // Set-point acknowledges and frame deliveries cross processes: their
  // timeouts are wall-clock tolerances, scaled with a faster clock.
  const double wall = std::max(1.0, config_.time_scale);
  ec.setpoint_timeout_s *= wall;
  ec.frame_timeout_s *= wall;
  return ec;
}

std::string VergenceApp::RecoverDrive(const dds::msg::CycleGrant& g) {
  if (!vergence_->fault()) return "";
  Log()->warn("vergence drive in fault before grant {}: {}, recovering", dds::ToString(g.id()), vergence_->fault()->message);
  const AxisResult r = vergence_->Recover(1.0);
  if (r == AxisResult::kOk) return "";
  const std::optional<AxisFault> f = vergence_->fault();
  return std::string("vergence drive unavailable: ") + ToString(r) + (f ? ": " + f->message : "");
}

std::string VergenceApp::FailureOf(const BudgetOutcome& out, const std::string& drive_problem) const {
  if (!out.failure.empty()) return out.failure;
  if (stop_ && out.budget_final < out.budget_initial) return "component shutting down";
  // Nothing ran and nothing said why: name it (the drive, or no usable frame).
  if (out.executed == 0 && out.invalid > 0) {
    return !drive_problem.empty() ? drive_problem
                                  : fmt::format("no cycle executed: {} invalid (no usable stereo frame, or the move "
                                                "was refused)",
                                                out.invalid);
  }
  return "";
}

void VergenceApp::LogGrantTiming(const dds::msg::CycleGrant& g, const BudgetOutcome& out, const GrantTiming& t) const {
  // Wall microseconds: grant received -> first set-point sent; the motor
  // (set-point -> target reached); the wait for a fresh frame after the last
  // move (end of the final perception minus the last move's end, minus the
  // final match).
  double last_move_done_s = t.first_move_done_s;
  for (const CycleRecord& c : out.cycles) last_move_done_s = std::max(last_move_done_s, c.move_done_s);
  const double scale = clock_->scale();
  // The first cycle's frame was at hand when it had arrived before the
  // grant; otherwise the set-point waited for it (first_frame_wait_us).
  const double first_frame_wait_us =
      std::max(0.0, (t.first_frame_ready_s - clock_->ToLoop(current_->received_unix_s)) / scale * 1e6);
  Log()->info("grant timing id={} k={} recv_to_setpoint_us={:.0f} motor_us={:.0f} fresh_frame_wait_us={:.0f} "
              "final_match_us={:.0f} executed={} recv_unix={:.6f} first_frame_wait_us={:.0f}",
              dds::ToString(g.id()), out.budget_initial, (t.first_setpoint_unix - current_->received_unix_s) * 1e6,
              (last_move_done_s - t.first_setpoint_s) / scale * 1e6,
              ((out.end_s - last_move_done_s) / scale - t.last_match_wall_s) * 1e6, t.last_match_wall_s * 1e6,
              out.executed, current_->received_unix_s, first_frame_wait_us);
}

// One grant: fit its ticks to the deadline, recover the drive if it is in
// fault, run the budget (telemetry per cycle), then the outcome.
void VergenceApp::Execute(Pending pending) {
  current_ = pending;
  const dds::msg::CycleGrant& g = current_->grant;
  // A grant's period is wall-clock seconds (the scheduler divides its clock
  // period by its time scale); the executor ticks on this process' clock.
  const double period = g.period_s() > 0 ? g.period_s() * config_.time_scale : config_.executor.tick_period_s;
  const double start_s = clock_->ToLoop(g.start_unix_s());
  int run = RunBudgetFor(current_->total);
  if (g.deadline_unix_s() > 0) {
    // Only ticks whose cycle can end by the deadline are run; the rest are returned.
    const double fit = std::floor((clock_->ToLoop(g.deadline_unix_s()) - std::max(start_s, loop_->Now())) / period + 1e-9);
    run = std::clamp(static_cast<int>(fit), 0, run);
  }
  GrantTiming timing;
  BudgetExecutor executor(*loop_, *camera_, *vergence_,
                          [this, &timing](const cv::Mat& l, const cv::Mat& r) {
                            const auto t = std::chrono::steady_clock::now();
                            MatchResult m = matcher_.Match(l, r);
                            timing.last_match_wall_s =
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
                            return m;
                          },
                          ExecutorConfigFor(period));
  GreedyQPolicy greedy(learner_->table, GreedyQPolicy::Mode::kSpecialised, max_k_, "specialised");
  std::unique_ptr<LearningPolicy> learning;
  if (config_.online.enabled) learning = std::make_unique<LearningPolicy>(learner_->table, *explorer_);
  VergencePolicy& policy = learning ? static_cast<VergencePolicy&>(*learning) : greedy;
  const std::string drive_problem = RecoverDrive(g);  // the failure when no cycle could run because of the drive
  current_executor_ = &executor;
  if (stop_) executor.SetBudget(0);
  std::vector<bool> reported;  // by tick: telemetry published
  BudgetOutcome out = executor.Run(run, policy, start_s, head_still_since_s_, [&](const CycleRecord& rec) {
    if (rec.tick >= static_cast<int>(reported.size())) reported.resize(static_cast<size_t>(rec.tick) + 1, false);
    if (reported[static_cast<size_t>(rec.tick)]) return;
    reported[static_cast<size_t>(rec.tick)] = true;
    if (rec.valid && timing.first_setpoint_unix == 0) {  // the first set-point of the grant (benchmarks)
      timing.first_setpoint_s = vergence_->last_setpoint_sent_s();
      timing.first_setpoint_unix = clock_->ToUnix(timing.first_setpoint_s);
      timing.first_move_done_s = rec.move_done_s;
      timing.first_frame_ready_s = rec.frame_ready_s;
    }
    PublishTelemetry(*current_, rec);
  });
  current_executor_ = nullptr;
  // The executor does not report a cycle dropped while a move was under way: one telemetry per tick all the same.
  for (const CycleRecord& c : out.cycles) {
    if (c.tick < static_cast<int>(reported.size()) && reported[static_cast<size_t>(c.tick)]) continue;
    PublishTelemetry(*current_, c);
  }
  // When the head came to rest: the last finished move (the next grant's
  // first cycle may use a frame exposed after it).
  for (const CycleRecord& c : out.cycles) {
    if (c.valid && c.move_done_s > 0) head_still_since_s_ = std::max(head_still_since_s_, c.move_done_s);
  }
  if (!out.failure.empty()) head_still_since_s_ = loop_->Now();
  const std::string failure = FailureOf(out, drive_problem);
  if (timing.first_setpoint_unix > 0) LogGrantTiming(g, out, timing);
  // Invalid cycles (no usable frame, axis refused) issued no motor command: reported as dropped.
  const int used = out.executed + out.dropped + out.invalid;
  PublishOutcome(*current_, out.executed, out.dropped + out.invalid, current_->total - used, &out, failure);
  if (config_.online.enabled && out.executed > 0) LearnOnline(out.budget_final, out);
  current_.reset();
}

void VergenceApp::LearnOnline(int budget, const BudgetOutcome& out) {
  TrialRecord rec;
  rec.policy = "specialised";
  rec.budget = std::clamp(budget, 1, max_k_);
  rec.executed = out.executed;
  rec.dropped = out.dropped;
  rec.final_valid = out.final_valid;
  rec.success = out.final_valid && out.final_match.reliable;
  rec.final_p_col = out.final_match.p_col;
  rec.column_px = out.final_valid ? out.final_match.column_px : 0.0;
  rec.final_p_px = out.final_match.p_px;
  rec.true_error_deg = rec.true_offset_px = std::nan("");
  rec.scene_class = "online";
  for (const auto& c : out.cycles) {
    if (c.valid) {
      rec.cycle_durations_s.push_back(c.duration_s);
      rec.cycle_actions_deg.push_back(std::abs(c.adjustment_deg));
    }
  }
  recent_.push_back(std::move(rec));
  while (static_cast<int>(recent_.size()) > config_.online.window) recent_.pop_front();
  ++learner_->trials_done;
  profiles_dirty_ = true;
  if (++grants_since_checkpoint_ >= config_.online.checkpoint_every) {
    grants_since_checkpoint_ = 0;
    learner_->explorer_rng = explorer_->SaveRng();
    try {
      SaveLearnerState(config_.online.checkpoint, *learner_);  // atomic: temporary file, fsync, rename
      ++stats_.checkpoints;
    } catch (const std::exception& e) {
      Log()->error("checkpoint {} failed: {}", config_.online.checkpoint, e.what());
    }
  }
}

void VergenceApp::Stop() {
  stop_ = true;
  loop_->Post([this] {
    if (current_executor_) current_executor_->SetBudget(0);
  });
}

// Online learning: the serving profile's budgets with enough recent trials
// are re-evaluated and written again.
void VergenceApp::RepublishLearnedProfiles() {
  const std::vector<TrialRecord> window(recent_.begin(), recent_.end());
  const auto fresh = ProfilesFromTrials(window, config_.task, max_k_, UnixTimeNow());
  for (auto& p : profiles_) {
    if (!p.serving) continue;
    for (const auto& f : fresh) {
      if (f.policy != p.policy) continue;
      for (size_t k = 0; k < f.budgets.size() && k < p.budgets.size(); ++k) {
        if (static_cast<int>(f.budgets[k].trials) >= config_.online.min_trials) p.budgets[k] = f.budgets[k];
      }
      p.computed_at_unix_s = f.computed_at_unix_s;
    }
    profile_writer_->Write(dds::ToMsg(p));
    ++stats_.profile_publications;
  }
  last_republish_unix_s_ = UnixTimeNow();
  profiles_dirty_ = false;
}

// After the serving loop: every queued grant answered, outcomes acknowledged,
// the learner saved, the drives disabled, the counters logged.
void VergenceApp::Shutdown() {
  // Grants that never started still get their one outcome.
  while (!queue_.empty()) {
    PublishOutcome(queue_.front(), 0, 0, queue_.front().total, nullptr, "component shutting down");
    queue_.pop_front();
  }
  grant_reader_.reset();
  const auto t_stop = std::chrono::steady_clock::now();
  auto since_stop = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_stop).count(); };
  const bool acked = outcome_writer_->WaitForAcknowledgments(1.0);
  Log()->info("shutdown: outcomes acknowledged={} after {:.3f} s", acked, since_stop());
  if (config_.online.enabled && learner_) {
    learner_->explorer_rng = explorer_->SaveRng();
    SaveLearnerState(config_.online.checkpoint, *learner_);
  }
  // Drives stopped: disable every axis (the drive decelerates to standstill).
  for (auto it = axes_.rbegin(); it != axes_.rend(); ++it) (*it)->Disable(0.5);
  Log()->info("shutdown: axes disabled after {:.3f} s", since_stop());
  stats_.grants_rejected = rejected_.load();
  Log()->info("stopped grants={} ignored={} rejected={} source_conflicts={} revisions={} outcomes={} telemetry={}",
              stats_.grants_started, stats_.grants_ignored, stats_.grants_rejected, pin_.conflicts(), stats_.revisions,
              stats_.outcomes, stats_.telemetry);
  for (const auto& line : skew_->Summary()) Log()->info("clock {}", line);
}

int VergenceApp::Run() {
  SignalWatch signals(*loop_, [this](int signo) {
    if (signo == SIGUSR1) return;
    Log()->info("signal={} stopping", signo);
    stop_ = true;
    if (current_executor_) current_executor_->SetBudget(0);  // the grant under way ends at its next tick
  });
  // Serve only with a camera that delivers: wait (bounded) for the first pair.
  const double first_frame_deadline = loop_->Now() + config_.boot_wait_s * config_.time_scale;
  loop_->RunUntil([this] { return stop_.load() || camera_->pushed() > 0; }, first_frame_deadline);
  if (camera_->pushed() == 0) {
    Log()->warn("no stereo pair within {} s; serving anyway (cycles will be invalid until frames arrive)",
                config_.boot_wait_s);
  }
  PublishProfiles();
  // Stopped longer than a DDS lease (SIGSTOP, a stalled host), this process
  // was forgotten by the scheduler, which will not get the profiles again
  // from the same writer: write them again (common/stall_watch.h).
  stall_watch_ = std::make_unique<StallWatch>(*loop_, config_.time_scale, 0.25, kStallWallS, [this](double gap_s) {
    Log()->warn("process did not run for {:.2f} s (longer than a DDS lease may be): profiles written again", gap_s);
    PublishProfiles();
  });
  // The queued grant that starts first; it enters the executor once its start
  // is at most kStartLeadS (wall) away, so that a grant starting far ahead (a
  // valid one may start up to a day ahead) waits in the queue instead of
  // holding up the grants that start before it.
  constexpr double kStartLeadS = 0.5;
  auto earliest = [this] {
    return std::min_element(queue_.begin(), queue_.end(), [](const Pending& a, const Pending& b) {
      return a.grant.start_unix_s() < b.grant.start_unix_s();
    });
  };
  while (!stop_) {
    // Wake on a new grant, or when the earliest queued grant is due.
    double wake = loop_->Now() + 0.25 * config_.time_scale;
    if (auto next = earliest(); next != queue_.end()) {
      wake = std::min(wake, clock_->ToLoop(next->grant.start_unix_s() - kStartLeadS));
    }
    const uint64_t arrivals = stats_.grants_started;
    loop_->RunUntil([this, arrivals] { return stop_.load() || stats_.grants_started != arrivals; }, wake);
    if (profiles_dirty_ && UnixTimeNow() - last_republish_unix_s_ >= config_.online.republish_min_interval_s) {
      RepublishLearnedProfiles();
    }
    if (auto next = earliest(); !stop_ && next != queue_.end() &&
                                 next->grant.start_unix_s() - UnixTimeNow() <= kStartLeadS) {
      Pending p = *next;
      queue_.erase(next);
      Execute(std::move(p));
    }
  }
  Shutdown();
  return kExitOk;
}

}  // namespace verge::component
