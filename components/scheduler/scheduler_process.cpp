#include "scheduler_process.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "common/atomic_file.h"
#include "common/clock.h"
#include "common/clock_map.h"
#include "common/error.h"
#include "common/event_loop.h"
#include "common/log.h"
#include "common/yaml_util.h"
#include "dds/clock_skew.h"
#include "dds/convert.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"
#include "dds/validate.h"
#include "scheduler/frame_log.h"
#include "scheduler/grant_reader_gate.h"
#include "scheduler/task_owners.h"

namespace verge::sched {
namespace {

std::shared_ptr<spdlog::logger> Log() { return log::Get("scheduler"); }

// The volatile-reader discovery race (eProsima/Fast-DDS#2641): the grant
// writer may match a task's reader (the gate opens) before that reader has
// matched the writer; a grant written in between reaches the reader while it
// does not know the writer, and the reader, volatile, then treats it as
// history and never delivers it. So every grant and revision written within
// kRepeatWindowWallS of a task becoming reachable is written again, the same
// id and revision, at these wall-clock delays (unless a later revision of it
// was written meanwhile), stamped with the time of writing; the task's
// GrantTracker ignores a repeat it already has (kIgnoreRepeated), so delivery
// stays idempotent.
constexpr double kRepeatWindowWallS = 3.0;
constexpr double kRepeatDelaysWallS[] = {0.2, 0.6, 1.5, 3.0};

}  // namespace

SchedulerProcessOptions SchedulerProcessOptions::FromYaml(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  RejectUnknownKeys(root, {"scheduler", "time_scale", "frames", "duration_s", "first_frame_s", "request_grace_s",
                           "grant_reader_report_s", "grant_reader_settle_s", "outcome_grace_s", "csv", "domain",
                           "qos_profile",
                           "clock_skew_tolerance_s"},
                    path);
  SchedulerProcessOptions o;
  o.scheduler = SchedulerConfig::FromYaml(root["scheduler"], path + ": scheduler");
  o.time_scale = RequireInRange(YamlGet<double>(root, "time_scale", path, o.time_scale), 1e-3, 1000, path + ": time_scale");
  o.frames = YamlGet<int>(root, "frames", path, o.frames);
  RequireInRange(o.frames, 0, 1e9, path + ": frames");
  o.duration_s = RequireInRange(YamlGet<double>(root, "duration_s", path, o.duration_s), 0, 1e9, path + ": duration_s");
  o.first_frame_s =
      RequireInRange(YamlGet<double>(root, "first_frame_s", path, o.first_frame_s), 0, 3600, path + ": first_frame_s");
  o.request_grace_s =
      RequireInRange(YamlGet<double>(root, "request_grace_s", path, o.request_grace_s), 0, 600, path + ": request_grace_s");
  o.grant_reader_report_s = RequireInRange(YamlGet<double>(root, "grant_reader_report_s", path, o.grant_reader_report_s),
                                           0, 3600, path + ": grant_reader_report_s");
  o.grant_reader_settle_s = RequireInRange(YamlGet<double>(root, "grant_reader_settle_s", path, o.grant_reader_settle_s),
                                           0, 10, path + ": grant_reader_settle_s");
  o.outcome_grace_s = RequireInRange(YamlGet<double>(root, "outcome_grace_s", path, o.outcome_grace_s), 0, 3600,
                                     path + ": outcome_grace_s");
  o.csv_path = YamlGet<std::string>(root, "csv", path, o.csv_path);
  dds::ReadDdsKeys(root, path, o.dds);
  o.clock_skew_tolerance_s = dds::CheckClockSkewTolerance(
      YamlGet<double>(root, "clock_skew_tolerance_s", path, o.clock_skew_tolerance_s), path + ": clock_skew_tolerance_s");
  return o;
}

struct SchedulerProcess::Impl {
  SchedulerProcessOptions opt;
  std::unique_ptr<EventLoop> loop;
  SchedulerCore core;
  std::optional<ClockMap> clock;  // loop clock <-> Unix time (made in the constructor)
  SchedulerRunSummary summary;
  std::ofstream csv;
  std::map<std::string, std::string> writer_task;  // writer GUID -> task (loop thread)
  // The live writers of each task: the task is lost with the last of them,
  // not with any writer that once named it (a restarted task's old writers, a
  // stray participant's samples going away).
  std::map<std::string, std::set<std::string>> task_writers;
  struct Pending {
    TaskRequest request;
    std::string participant;  // of its writer
    EventLoop::TimerId timer = 0;
  };
  TaskOwners owners;  // which participant serves each task (loop thread)
  // Profiles of claimants, held back: task -> participant -> policy|condition -> (profile, meta).
  std::map<std::string, std::map<std::string, std::map<std::string, std::pair<PerformanceProfile, dds::SampleMeta>>>>
      held;
  std::map<std::string, int64_t> conflicts_of;  // "what|task|participant" -> count (for the log)
  std::map<std::string, Pending> pending_requests;  // waiting for the task's first profile
  GrantReaderGate gate;  // which tasks the grant writer reaches (loop thread; clock seconds)
  std::map<std::string, double> reachable_since;  // task -> when the gate last opened for it (clock s)
  std::map<dds::GrantKey, uint32_t> last_revision;  // of each grant written, while it may be repeated
  EventLoop::TimerId report_timer = 0;
  double report_at = 0;
  std::atomic<int64_t> rejected_samples{0};
  bool stopping = false;
  dds::ClockSkewMonitor skew;  // the tasks' timestamps (DDS threads)

  // Endpoints last: they are destroyed first, so no callback outlives the rest.
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<dds::msg::CycleGrant>> grants;
  std::unique_ptr<dds::Reader<dds::msg::PerformanceProfile>> profiles;
  std::unique_ptr<dds::Reader<dds::msg::CycleRequest>> requests;
  std::unique_ptr<dds::Reader<dds::msg::TaskOutcome>> outcomes;

  explicit Impl(SchedulerProcessOptions o)
      : opt(std::move(o)),
        loop(EventLoop::MakeReal(opt.time_scale)),
        core(Config(opt)),
        gate(opt.grant_reader_report_s * opt.time_scale, opt.grant_reader_settle_s * opt.time_scale),
        skew(dds::ClockSkewOptions{.tolerance_s = opt.clock_skew_tolerance_s}) {}

  static SchedulerConfig Config(const SchedulerProcessOptions& o) {
    SchedulerConfig c = o.scheduler;
    c.first_frame_s = o.first_frame_s;
    // OnTime() runs a little after each frame start; plan it from slot 0.
    if (c.frame_start_tolerance_slots == 0.0) c.frame_start_tolerance_slots = 0.25;
    // A grant id's epoch tells one scheduler run from the next: the start
    // time in milliseconds (modulo 2^32; a restart within the same
    // millisecond is not a concern).
    c.epoch = static_cast<uint32_t>(static_cast<uint64_t>(UnixTimeNow() * 1000.0) & 0xffffffffULL);
    if (c.epoch == 0) c.epoch = 1;
    c.require_grant_reader = true;  // grants only to tasks whose grant reader matched (the gate)
    c.outcome_grace_s = o.outcome_grace_s * o.time_scale;
    return c;
  }

  double ToUnix(double clock_s) const { return clock->ToUnix(clock_s); }
  double FromUnix(double unix_s) const { return clock->ToLoop(unix_s); }

  void Pump() {
    for (const CycleGrant& g : core.TakeGrants()) {
      dds::msg::CycleGrant m;
      m.id(dds::MakeGrantId(g.id.epoch, g.id.sequence));
      m.revision(g.revision);
      m.task(g.task);
      m.cycles(static_cast<uint16_t>(std::clamp(g.cycles, 0, dds::kMaxCyclesPerGrant)));
      m.start_unix_s(ToUnix(g.start_s));
      m.period_s(g.period_s / opt.time_scale);
      m.deadline_unix_s(ToUnix(g.deadline_s));
      m.issued_at_unix_s(UnixTimeNow());
      if (grants->Write(m)) {
        ++summary.grants_published;
      } else {
        ++summary.grant_write_failures;
      }
      Log()->debug("grant task={} id={}:{} revision={} cycles={} start_in_s={:.3f}", g.task, g.id.epoch, g.id.sequence,
                   g.revision, g.cycles, m.start_unix_s() - UnixTimeNow());
      ScheduleRepeats(m);
    }
  }

  // See kRepeatWindowWallS.
  void ScheduleRepeats(const dds::msg::CycleGrant& m) {
    const dds::GrantKey key = dds::KeyOf(m.id());
    const std::string task = m.task().to_string();
    const auto since = reachable_since.find(task);
    const double now = loop->Now();
    if (since == reachable_since.end() || now - since->second > kRepeatWindowWallS * opt.time_scale) {
      last_revision.erase(key);
      return;
    }
    last_revision[key] = m.revision();
    for (size_t i = 0; i < std::size(kRepeatDelaysWallS); ++i) {
      const bool last = i + 1 == std::size(kRepeatDelaysWallS);
      loop->CallAt(now + kRepeatDelaysWallS[i] * opt.time_scale, [this, again = m, task, key, last]() mutable {
        const auto it = last_revision.find(key);
        if (it == last_revision.end() || it->second != again.revision() || stopping) return;
        if (!gate.Reachable(task)) return;
        // A first revision more than a period past its start is refused as stale (dds/validate.h).
        if (again.revision() == 0 && UnixTimeNow() - again.start_unix_s() > again.period_s()) return;
        again.issued_at_unix_s(UnixTimeNow());  // written now (the tasks check this stamp against the clock)
        if (grants->Write(again)) ++summary.grants_repeated;
        Log()->debug("grant repeated task={} id={} revision={}", task, dds::ToString(again.id()), again.revision());
        if (last) last_revision.erase(it);
      });
    }
  }

  void CountCoreVerdict(const Verdict& v) {
    if (!v.accepted) ++summary.rejected_by_core;
  }

  // Called for samples the core accepted only: a rejected sample naming a
  // task (a garbage outcome, a request for someone else) does not make its
  // writer one of the task's.
  void Remember(const std::string& writer, const std::string& task) {
    auto [it, inserted] = writer_task.try_emplace(writer, task);
    if (!inserted && it->second != task) {
      task_writers[it->second].erase(writer);
      it->second = task;
    }
    task_writers[task].insert(writer);
  }

  // Hands the gate's changes to the core (which re-plans) and arms the
  // report of tasks waiting too long for their grant reader.
  void SyncGate() {
    const double now = loop->Now();
    gate.Poll(now);
    for (const std::string& task : gate.TakeChanged()) {
      const bool reachable = gate.Reachable(task);
      if (reachable) {
        reachable_since[task] = now;
        Log()->info("grant reader matched task={}", task);
      } else {
        Log()->warn("grant reader lost task={} note=\"no grants until one matches again\"", task);
      }
      core.SetGrantReader(task, reachable, now);
    }
    std::optional<double> next = gate.next_report_s();
    if (const auto settle = gate.next_settle_s(); settle && (!next || *settle < *next)) next = settle;
    if (next && (report_timer == 0 || *next < report_at)) {
      if (report_timer) loop->Cancel(report_timer);
      report_at = *next;
      report_timer = loop->CallAt(std::max(*next, now), [this] { ReportGrantReaderWaits(); });
    }
  }

  void ReportGrantReaderWaits() {
    report_timer = 0;
    const std::vector<std::string> live = core.live_tasks();
    for (const auto& o : gate.TakeOverdue(loop->Now())) {
      // A task that is not alive any more (its writers were lost too) has had its own message.
      if (std::find(live.begin(), live.end(), o.task) == live.end()) continue;
      ++summary.grant_reader_waits;
      Log()->warn("no grant reader task={} waited_s={:.2f} note=\"not granted until its grant reader matches\"", o.task,
                  o.waited_s / opt.time_scale);
    }
    SyncGate();
    Pump();  // a settle that passed may have made a task reachable
  }

  void OnGrantReader(const dds::MatchEvent& e) {
    gate.OnGrantReader(e.peer, e.participant, e.matched, loop->Now());
    SyncGate();
    Pump();
  }

  // A sample naming `task` from a participant that does not own it: logged
  // (the first of each kind and participant, then every 1000th) and counted.
  bool Conflict(const char* what, const std::string& task, const std::string& participant) {
    if (!owners.Conflicts(task, participant)) return false;
    ++summary.conflicts;
    const int64_t n = ++conflicts_of[std::string(what) + "|" + task + "|" + participant];
    if (n == 1 || n % 1000 == 0) {
      Log()->warn("conflict kind={} task={} participant={} owner={} count={} note=\"the task is served by another "
                  "participant; ignored\"",
                  what, task, participant, owners.owner(task).value_or("-"), n);
    }
    return true;
  }

  // A claimant's profile, kept (bounded) for a handover.
  void Hold(const PerformanceProfile& p, const dds::SampleMeta& meta) {
    owners.Claim(p.task, meta.participant);
    auto& mine = held[p.task][meta.participant];
    constexpr size_t kMaxHeld = 64;
    const std::string key = p.policy + "|" + p.condition;
    if (mine.size() < kMaxHeld || mine.count(key)) mine[key] = {p, meta};
    for (auto it = held[p.task].begin(); it != held[p.task].end();) {  // claimants TaskOwners dropped
      const auto c = owners.claimants(p.task);
      it = std::find(c.begin(), c.end(), it->first) == c.end() ? held[p.task].erase(it) : std::next(it);
    }
  }

  // A participant left: the tasks it owned pass to their latest claimant
  // (its held profiles are replayed) or are free.
  void OnPeerGone(const std::string& participant) {
    for (const TaskOwners::Handover& h : owners.OnParticipantGone(participant)) {
      std::map<std::string, std::pair<PerformanceProfile, dds::SampleMeta>> replay;
      if (!h.to.empty()) replay = std::move(held[h.task][h.to]);
      held.erase(h.task);
      Log()->warn("task owner left task={} participant={} now={} note=\"{}\"", h.task, h.from,
                  h.to.empty() ? "-" : h.to, h.to.empty() ? "the task is free" : "the latest claimant serves it");
      for (const auto& [key, entry] : replay) OnProfile(entry.first, entry.second);
    }
    for (auto& [task, by_participant] : held) by_participant.erase(participant);
  }

  void OnProfile(const PerformanceProfile& p, const dds::SampleMeta& meta) {
    const double now = loop->Now();
    if (Conflict("profile", p.task, meta.participant)) {
      Hold(p, meta);
      return;
    }
    const Verdict v = core.OnProfile(p, now, std::min(now, FromUnix(meta.source_timestamp_unix_s)));
    CountCoreVerdict(v);
    if (v.accepted) {
      owners.Own(p.task, meta.participant);
      Remember(meta.writer, p.task);
      gate.OnProfileWriter(p.task, meta.participant, now);
      SyncGate();
      // Always: the core forgets a task that left, the gate does not.
      core.SetGrantReader(p.task, gate.Reachable(p.task), now);
      if (auto it = pending_requests.find(p.task); it != pending_requests.end()) {
        loop->Cancel(it->second.timer);
        const TaskRequest r = it->second.request;
        const std::string from = it->second.participant;
        pending_requests.erase(it);
        if (!Conflict("request", r.task, from)) CountCoreVerdict(core.OnRequest(r, now));
      }
    }
    Pump();
  }

  TaskRequest Convert(const dds::msg::CycleRequest& m) const {
    TaskRequest r;
    r.task = m.task().to_string();
    r.weight = m.weight();
    if (m.required_success_rate() > 0) r.required_success = m.required_success_rate();
    // A standing request's absolute deadline is taken relative to the
    // current frame's start: it applies in every frame at that offset.
    if (m.deadline_unix_s() != 0.0) {
      const FrameRecord* f = core.current_frame();
      const double frame_start = f ? f->start_s : core.next_frame_start_s();
      r.deadline_after_frame_start_s = std::max(0.0, FromUnix(m.deadline_unix_s()) - frame_start);
    }
    // max_cycles is at most kMaxCyclesPerGrant (validated); 0 means "no cap".
    r.max_k = m.max_cycles() == 0 ? -1 : static_cast<int>(m.max_cycles());
    return r;
  }

  void OnRequest(const dds::msg::CycleRequest& m, const dds::SampleMeta& meta) {
    const TaskRequest r = Convert(m);
    const double now = loop->Now();
    if (Conflict("request", r.task, meta.participant)) return;
    const std::string& writer = meta.writer;
    if (!core.PlanningProfile(r.task, now)) {
      // The profile may still be on its way (the topics are not ordered).
      auto& pending = pending_requests[r.task];
      if (pending.timer) loop->Cancel(pending.timer);
      pending.request = r;
      pending.participant = meta.participant;
      const std::string task = r.task;
      pending.timer = loop->CallAfter(opt.request_grace_s * opt.time_scale, [this, task] {
        auto it = pending_requests.find(task);
        if (it == pending_requests.end()) return;
        const TaskRequest late = it->second.request;
        const std::string from = it->second.participant;
        pending_requests.erase(it);
        if (!Conflict("request", task, from)) CountCoreVerdict(core.OnRequest(late, loop->Now()));  // rejected unless the task appeared
        Pump();
      });
      return;
    }
    const Verdict v = core.OnRequest(r, now);
    CountCoreVerdict(v);
    if (v.accepted) Remember(writer, r.task);
    Pump();
  }

  void OnOutcome(const dds::msg::TaskOutcome& m, const dds::SampleMeta& meta) {
    const std::string task = m.task().to_string();
    const std::string& writer = meta.writer;
    if (Conflict("outcome", task, meta.participant)) return;
    if (m.grant_id().epoch() > std::numeric_limits<uint32_t>::max()) {
      Log()->warn("rejected outcome task={} reason=\"grant epoch {} is not one of this scheduler's\"", task,
                  m.grant_id().epoch());
      ++summary.rejected_by_core;
      return;
    }
    TaskOutcome o;
    o.task = task;
    o.grant = {static_cast<uint32_t>(m.grant_id().epoch()), m.grant_id().seq()};
    o.cycles_executed = m.cycles_executed();
    o.success = m.success();
    o.final_p_cols = core.ColumnsOf(task, m.final_p_px(), loop->Now());  // in the task's own columns
    const Verdict v = core.OnOutcome(o, loop->Now());
    CountCoreVerdict(v);
    if (v.accepted) {
      ++summary.outcomes_accepted;
      Remember(writer, task);
    }
    Pump();
  }

  void OnLiveliness(const dds::LivelinessEvent& e) {
    const auto it = writer_task.find(e.writer);
    if (it == writer_task.end()) return;  // a writer that never sent a sample
    const std::string task = it->second;
    auto& live = task_writers[task];
    if (e.alive) {
      live.insert(e.writer);
      core.OnTaskJoined(task, loop->Now());
    } else {
      live.erase(e.writer);
      if (e.alive_count == -1) writer_task.erase(it);  // unmatched: gone for good
      if (live.empty()) core.OnLivelinessLost(task, loop->Now());
    }
    Pump();
  }

  void OnProfileGone(const dds::msg::PerformanceProfile& key, dds::InstanceGone why) {
    if (why != dds::InstanceGone::kDisposed || !key.condition().to_string().empty()) return;
    owners.Release(key.task().to_string());
    held.erase(key.task().to_string());
    core.OnTaskLeft(key.task().to_string(), loop->Now());
    Pump();
  }

  void OnFrame(const FrameRecord& f) {
    ++summary.frames;
    summary.predicted_sum += f.predicted_utility;
    summary.realised_sum += f.realised_utility;
    if (csv.is_open()) {
      csv << FrameLogRow(f);
      csv.flush();
    }
  }

  void FrameTick() {
    if (stopping) return;
    const FrameRecord* cur = core.current_frame();
    const uint64_t next = cur ? cur->frame + 1 : 0;
    if (opt.frames > 0 && next >= static_cast<uint64_t>(opt.frames)) {
      // The last frame is over: wait briefly for its outcomes, then stop.
      stopping = true;
      loop->CallAfter(std::max(0.3 * opt.time_scale, 0.1 * opt.scheduler.frame_length_s()), [this] { loop->Stop(); });
      return;
    }
    core.OnTime(loop->Now());
    Pump();
    loop->CallAt(core.next_frame_start_s(), [this] { FrameTick(); });
  }

  void CreateEndpoints() {
    participant = std::make_unique<dds::Participant>(dds::ParticipantOptionsFor(opt.dds, "scheduler"));
    participant->OnPeerEvent([this](const dds::PeerEvent& e) {
      if (e.kind == dds::PeerEvent::Kind::kDiscovered) return;
      loop->Post([this, p = e.guid_prefix] { OnPeerGone(p); });
    });
    dds::Writer<dds::msg::CycleGrant>::Options grant_options;
    grant_options.on_matched = [this](const dds::MatchEvent& e) { loop->Post([this, e] { OnGrantReader(e); }); };
    grants = std::make_unique<dds::Writer<dds::msg::CycleGrant>>(*participant, std::move(grant_options));
    auto on_rejected = [this](const std::string&) { ++rejected_samples; };
    auto liveliness = [this](const dds::LivelinessEvent& e) { loop->Post([this, e] { OnLiveliness(e); }); };
    const int max_budgets = std::min(opt.scheduler.max_k, static_cast<int>(dds::msg::kMaxBudgets));
    profiles = std::make_unique<dds::Reader<dds::msg::PerformanceProfile>>(
        *participant,
        dds::Reader<dds::msg::PerformanceProfile>::Options{
            .on_sample =
                [this](const dds::msg::PerformanceProfile& m, const dds::SampleMeta& meta) {
                  // Transient-local: a late joiner receives old stamps; only future ones are skew.
                  skew.ObserveNow({m.task().to_string(), "verge/performance_profile", "computed_at_unix_s",
                                   dds::kOnlyFutureStamps},
                                  m.computed_at_unix_s());
                  PerformanceProfile p = dds::FromMsg(m);
                  loop->Post([this, p = std::move(p), meta] { OnProfile(p, meta); });
                },
            .validate =
                [max_budgets](const dds::msg::PerformanceProfile& m) {
                  dds::ValidationContext c;
                  c.max_k = max_budgets;
                  return dds::Validate(m, c);
                },
            .on_instance_gone =
                [this](const dds::msg::PerformanceProfile& key, dds::InstanceGone why) {
                  loop->Post([this, key, why] { OnProfileGone(key, why); });
                },
            .on_liveliness = liveliness,
            .on_rejected = on_rejected});
    // Alike the outcomes reader below on purpose: one reader per topic, each
    // with its own stamp field and handler.
    requests = std::make_unique<dds::Reader<dds::msg::CycleRequest>>(
        *participant, dds::Reader<dds::msg::CycleRequest>::Options{
                          .on_sample =
                              [this](const dds::msg::CycleRequest& m, const dds::SampleMeta& meta) {
                                // Transient-local too: only future stamps are skew.
                                skew.ObserveNow({m.task().to_string(), "verge/cycle_request", "sent_at_unix_s",
                                                 dds::kOnlyFutureStamps},
                                                m.sent_at_unix_s());
                                loop->Post([this, m, meta] { OnRequest(m, meta); });
                              },
                          .on_liveliness = liveliness,
                          .on_rejected = on_rejected});
    outcomes = std::make_unique<dds::Reader<dds::msg::TaskOutcome>>(
        *participant, dds::Reader<dds::msg::TaskOutcome>::Options{
                          .on_sample =
                              [this](const dds::msg::TaskOutcome& m, const dds::SampleMeta& meta) {
                                skew.ObserveNow({m.task().to_string(), "verge/task_outcome", "finished_at_unix_s"},
                                                m.finished_at_unix_s());
                                loop->Post([this, m, meta] { OnOutcome(m, meta); });
                              },
                          .on_liveliness = liveliness,
                          .on_rejected = on_rejected});
  }
};

SchedulerProcess::SchedulerProcess(SchedulerProcessOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& m = *impl_;
  if (!m.opt.csv_path.empty()) {
    m.csv.open(m.opt.csv_path, std::ios::out | std::ios::trunc);
    if (!m.csv) throw InputError(m.opt.csv_path, "cannot be written (frame log)");
    m.csv << FrameLogHeader();
    m.csv.flush();
  }
  m.core.SetFrameSink([&m](const FrameRecord& f) { m.OnFrame(f); });
  m.clock.emplace(*m.loop);
  m.CreateEndpoints();
}

SchedulerProcess::~SchedulerProcess() {
  // Endpoints first (their callbacks post to the loop), then the rest.
  // Alike ~AnytimeTaskProcess on purpose: other endpoints, in an order of their own.
  impl_->outcomes.reset();
  impl_->requests.reset();
  impl_->profiles.reset();
  impl_->grants.reset();
  impl_->participant.reset();
}

void SchedulerProcess::Stop() { impl_->loop->Stop(); }

SchedulerRunSummary SchedulerProcess::Run() {
  Impl& m = *impl_;
  Log()->info("start {} policy={} horizon_slots={} period_s={} time_scale={} epoch={} frames={}",
              dds::Describe(m.opt.dds), m.core.config().policy, m.core.config().horizon_slots, m.core.config().period_s,
              m.opt.time_scale, m.core.config().epoch, m.opt.frames);
  m.loop->CallAt(m.core.next_frame_start_s(), [&m] { m.FrameTick(); });
  if (m.opt.duration_s > 0) m.loop->CallAfter(m.opt.duration_s * m.opt.time_scale, [&m] { m.loop->Stop(); });
  m.loop->Run();
  m.core.CheckOutcomes(m.loop->Now());
  m.core.Finish();
  m.summary.rejected_samples = m.rejected_samples.load();
  m.summary.outcomes_missing = m.core.outcomes_missing();
  m.summary.calibration_flagged = m.core.calibration().flagged_tasks();
  std::string flagged;
  for (const auto& t : m.summary.calibration_flagged) flagged += (flagged.empty() ? "" : ",") + t;
  Log()->info("stop frames={} grants_published={} grants_repeated={} grant_write_failures={} outcomes={} rejected_samples={} "
              "rejected_by_core={} grant_reader_waits={} conflicts={} outcomes_missing={} predicted_utility_mean={:.4f} "
              "realised_utility_mean={:.4f} calibration_flagged={}",
              m.summary.frames, m.summary.grants_published, m.summary.grants_repeated, m.summary.grant_write_failures, m.summary.outcomes_accepted,
              m.summary.rejected_samples, m.summary.rejected_by_core, m.summary.grant_reader_waits, m.summary.conflicts,
              m.summary.outcomes_missing,
              m.summary.frames ? m.summary.predicted_sum / double(m.summary.frames) : 0.0,
              m.summary.frames ? m.summary.realised_sum / double(m.summary.frames) : 0.0, flagged.empty() ? "-" : flagged);
  for (const auto& line : m.skew.Summary()) Log()->info("clock {}", line);
  return m.summary;
}

}  // namespace verge::sched
