#include "anytime_task_process.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "common/clock.h"
#include "common/clock_map.h"
#include "common/error.h"
#include "common/event_loop.h"
#include "common/log.h"
#include "common/stall_watch.h"
#include "common/yaml_util.h"
#include "dds/clock_skew.h"
#include "dds/convert.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"
#include "dds/validate.h"

namespace verge::sched {
namespace {

std::shared_ptr<spdlog::logger> Log() { return log::Get("anytime"); }

SyntheticTask DefaultTask(const std::string& name) {
  const YAML::Node n = YAML::Load("profile: {shape: concave, r_max: 0.9, rate: 0.4, max_k: 10}");
  return SyntheticTask::FromYaml(n, "built-in default profile", name, "");
}

// Burns CPU for `seconds` of wall time: the "work" of one cycle.
void Work(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  volatile double x = 1.0;
  while (std::chrono::steady_clock::now() < end)
    for (int i = 0; i < 1000; ++i) x = x * 1.0000001 + 1e-9;
}

}  // namespace

AnytimeTaskOptions AnytimeTaskOptions::FromYaml(const std::string& path, const std::string& task_override) {
  const YAML::Node root = LoadYamlFile(path);
  RejectUnknownKeys(root, {"task", "weight", "required_success", "max_k", "profile", "states", "state_persistence",
                           "state_period_s", "drop_probability", "work_fraction", "seed", "clock_skew_tolerance_s", "domain",
                           "qos_profile"},
                    path);
  AnytimeTaskOptions o;
  dds::ReadDdsKeys(root, path, o.dds);
  o.task = task_override.empty() ? YamlGet<std::string>(root, "task", path, o.task) : task_override;
  if (std::string why = dds::CheckName("task", o.task, false); !why.empty()) throw InputError(path, why);
  const std::string base = std::filesystem::path(path).parent_path().string();
  o.synthetic = SyntheticTask::FromYaml(root, path, o.task, base);
  o.weight = RequireInRange(YamlGet<double>(root, "weight", path, o.weight), 1e-6, 1e6, path + ": weight");
  if (root["required_success"])
    o.required_success = RequireInRange(YamlGet<double>(root, "required_success", path), 0, 1, path + ": required_success");
  o.max_k = YamlGet<int>(root, "max_k", path, o.max_k);
  RequireInRange(o.max_k, 0, dds::kMaxCyclesPerGrant, path + ": max_k");
  o.state_period_s =
      RequireInRange(YamlGet<double>(root, "state_period_s", path, o.state_period_s), 1e-3, 1e6, path + ": state_period_s");
  o.work_fraction = RequireInRange(YamlGet<double>(root, "work_fraction", path, o.work_fraction), 0, 0.9, path + ": work_fraction");
  o.seed = YamlGet<uint64_t>(root, "seed", path, o.seed);
  o.clock_skew_tolerance_s = dds::CheckClockSkewTolerance(
      YamlGet<double>(root, "clock_skew_tolerance_s", path, o.clock_skew_tolerance_s), path + ": clock_skew_tolerance_s");
  if (o.synthetic->overall_profile().max_k() > static_cast<int>(dds::msg::kMaxBudgets))
    throw InputError(path, fmt::format("profile has K = {}, more than {} budgets", o.synthetic->overall_profile().max_k(),
                                       dds::msg::kMaxBudgets));
  return o;
}

struct AnytimeTaskProcess::Impl {
  AnytimeTaskOptions opt;
  SyntheticTask task;
  std::unique_ptr<EventLoop> loop = EventLoop::MakeReal(1.0);
  std::optional<ClockMap> clock;  // loop clock <-> Unix time
  std::mt19937_64 state_rng, outcome_rng;
  dds::GrantTracker tracker;
  AnytimeTaskSummary summary;
  struct Execution {
    dds::msg::GrantId id;
    uint32_t revision = 0;
    int granted = 0;  // first revision's cycles
    int total = 0;    // latest revision's cycles
    int done = 0;     // cycles whose work was done
    double start_unix_s = 0, period_s = 0;
    EventLoop::TimerId timer = 0;
  };
  std::map<dds::GrantKey, Execution> running;

  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<dds::msg::PerformanceProfile>> profiles;
  std::unique_ptr<dds::Writer<dds::msg::CycleRequest>> requests;
  std::unique_ptr<dds::Writer<dds::msg::TaskOutcome>> outcomes;
  std::unique_ptr<dds::Reader<dds::msg::CycleGrant>> grants;
  std::optional<dds::msg::PerformanceProfile> last_conditional;
  std::unique_ptr<StallWatch> stall_watch;  // from the first profile publication on
  std::unique_ptr<dds::ClockSkewMonitor> skew;  // the scheduler's grant stamps (DDS thread)

  explicit Impl(AnytimeTaskOptions o)
      : opt(std::move(o)),
        task(opt.synthetic ? *opt.synthetic : DefaultTask(opt.task)),
        state_rng(opt.seed * 1000003ULL + 1),
        outcome_rng(opt.seed * 2000029ULL + 2),
        tracker(opt.task) {}

  double ClockOf(double unix_s) const { return clock->ToLoop(unix_s); }

  void Publish(const PerformanceProfile& p) {
    PerformanceProfile stamped = p;
    stamped.computed_at_unix_s = UnixTimeNow();
    const dds::msg::PerformanceProfile m = dds::ToMsg(stamped);
    profiles->Write(m);
    if (!p.condition.empty()) {
      // Only the current state's conditional profile is offered.
      if (last_conditional && last_conditional->condition() != m.condition())
        profiles->raw()->dispose(&*last_conditional, eprosima::fastdds::dds::HANDLE_NIL);
      last_conditional = m;
    }
  }

  void PublishRequest() {
    dds::msg::CycleRequest r;
    r.task(opt.task);
    const int cap = opt.max_k > 0 ? opt.max_k : task.overall_profile().max_k();
    r.max_cycles(static_cast<uint16_t>(cap));
    r.wanted_cycles(static_cast<uint16_t>(cap));
    r.min_cycles(0);
    r.required_success_rate(opt.required_success.value_or(0.0));
    r.weight(opt.weight);
    r.deadline_unix_s(0.0);
    r.sent_at_unix_s(UnixTimeNow());
    requests->Write(r);
  }

  void StateTick() {
    task.DrawState(state_rng);
    Publish(task.conditional_profile());
    loop->CallAfter(opt.state_period_s / opt.time_scale, [this] { StateTick(); });
  }

  void Finish(Execution& e) {
    const int done = std::min(e.done, e.total);
    const SyntheticOutcome o = task.Execute(done, outcome_rng);
    dds::msg::TaskOutcome m;
    m.grant_id(e.id);
    m.revision(e.revision);
    m.task(opt.task);
    m.cycles_executed(static_cast<uint16_t>(o.cycles_executed));
    m.cycles_dropped(static_cast<uint16_t>(done - o.cycles_executed));
    m.cycles_returned(static_cast<uint16_t>(std::max(0, e.granted - done)));
    m.success(o.success);
    m.final_p_px(o.final_p_cols * task.conditional_profile().column_px);  // in pixels, as the profile's columns
    m.utility(o.success ? 1.0 : 0.0);
    m.finished_at_unix_s(UnixTimeNow());
    outcomes->Write(m);
    ++summary.outcomes;
    summary.successes += o.success;
    summary.cycles_executed += o.cycles_executed;
    Log()->debug("outcome grant={} revision={} executed={} success={}", dds::ToString(e.id), e.revision,
                 o.cycles_executed, o.success);
    tracker.Finish(e.id);
    running.erase(dds::KeyOf(e.id));
  }

  // Cycle i occupies [start + i period, start + (i + 1) period): its work is
  // done at its tick; the outcome goes out at the end of the last one.
  void Tick(dds::GrantKey key) {
    auto it = running.find(key);
    if (it == running.end()) return;
    Execution& e = it->second;
    e.timer = 0;
    if (e.done >= e.total) {
      Finish(e);
      return;
    }
    Work(opt.work_fraction * e.period_s);
    ++e.done;
    e.timer = loop->CallAt(ClockOf(e.start_unix_s + e.done * e.period_s), [this, key] { Tick(key); });
  }

  void OnGrant(const dds::msg::CycleGrant& g) {
    const dds::GrantTracker::Result r = tracker.Accept(g, UnixTimeNow());
    const dds::GrantKey key = dds::KeyOf(g.id());
    using D = dds::GrantTracker::Decision;
    switch (r.decision) {
      case D::kStart: {
        Execution e;
        e.id = g.id();
        e.revision = g.revision();
        e.granted = e.total = r.cycles;
        e.start_unix_s = g.start_unix_s();
        e.period_s = g.period_s();
        auto& slot = running[key] = e;
        slot.timer = loop->CallAt(ClockOf(e.start_unix_s), [this, key] { Tick(key); });
        ++summary.grants_started;
        Log()->debug("grant start id={} cycles={}", dds::ToString(g.id()), r.cycles);
        return;
      }
      case D::kRevise: {
        ++summary.revisions;
        auto it = running.find(key);
        if (it == running.end()) return;
        Execution& e = it->second;
        e.revision = g.revision();
        e.total = r.cycles;
        // Shortened below the cycles already done: end now.
        if (e.done >= e.total && e.done > 0 && UnixTimeNow() >= e.start_unix_s + e.done * e.period_s - 1e-6) {
          if (e.timer) loop->Cancel(e.timer);
          Finish(e);
        }
        return;
      }
      case D::kRevoke: {
        ++summary.revoked;
        auto it = running.find(key);
        if (it == running.end()) return;
        if (it->second.timer) loop->Cancel(it->second.timer);
        running.erase(it);
        return;
      }
      case D::kIgnoreOtherTask:
        return;
      default:
        ++summary.ignored;
        Log()->info("grant ignored id={} decision={} reason=\"{}\"", dds::ToString(g.id()), dds::ToString(r.decision),
                    r.reason);
    }
  }

  void CreateEndpoints() {
    participant = std::make_unique<dds::Participant>(dds::ParticipantOptionsFor(opt.dds, opt.task));
    skew = std::make_unique<dds::ClockSkewMonitor>(dds::ClockSkewOptions{.tolerance_s = opt.clock_skew_tolerance_s});
    profiles = std::make_unique<dds::Writer<dds::msg::PerformanceProfile>>(*participant);
    requests = std::make_unique<dds::Writer<dds::msg::CycleRequest>>(*participant);
    outcomes = std::make_unique<dds::Writer<dds::msg::TaskOutcome>>(*participant);
    grants = std::make_unique<dds::Reader<dds::msg::CycleGrant>>(
        *participant, dds::Reader<dds::msg::CycleGrant>::Options{
                          .on_sample =
                              [this](const dds::msg::CycleGrant& g, const dds::SampleMeta&) {
                                skew->ObserveNow({"scheduler", "verge/cycle_grant", "issued_at_unix_s"},
                                                 g.issued_at_unix_s());
                                if (g.task().to_string() != opt.task) return;
                                loop->Post([this, g] { OnGrant(g); });
                              },
                          // A scheduler's grant writer matched (again, after a link cut longer
                          // than the lease both sides dropped each other for): it has
                          // forgotten this task, and a durable sample already written is not
                          // delivered twice to the same reader. Profile and request again.
                          .on_matched =
                              [this](const dds::MatchEvent& e) {
                                if (!e.matched) return;
                                loop->Post([this] {
                                  Publish(task.overall_profile());
                                  PublishRequest();
                                });
                              }});
  }
};

AnytimeTaskProcess::AnytimeTaskProcess(AnytimeTaskOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->clock.emplace(*impl_->loop);
  impl_->CreateEndpoints();
}

AnytimeTaskProcess::~AnytimeTaskProcess() {
  // Alike ~SchedulerProcess on purpose: each resets its own endpoints, readers
  // and writers before their participant.
  impl_->grants.reset();
  impl_->outcomes.reset();
  impl_->requests.reset();
  impl_->profiles.reset();
  impl_->participant.reset();
}

void AnytimeTaskProcess::Stop() { impl_->loop->Stop(); }

AnytimeTaskSummary AnytimeTaskProcess::Run() {
  Impl& m = *impl_;
  const PerformanceProfile& overall = m.task.overall_profile();
  Log()->info("start task={} {} policy={} K={} states={}", m.opt.task, dds::Describe(m.opt.dds), overall.policy,
              overall.max_k(), m.task.state_dependent() ? "yes" : "no");
  m.Publish(overall);
  m.PublishRequest();
  // Stopped longer than a DDS lease, the task was forgotten by the scheduler:
  // profile and request again (common/stall_watch.h).
  m.stall_watch = std::make_unique<StallWatch>(*m.loop, 1.0, 0.25, kStallWallS, [&m](double gap_s) {
    Log()->warn("process did not run for {:.2f} s (longer than a DDS lease may be): profile and request written again",
                gap_s);
    m.Publish(m.task.overall_profile());
    m.PublishRequest();
  });
  if (m.task.state_dependent()) m.StateTick();
  if (m.opt.duration_s > 0) m.loop->CallAfter(m.opt.duration_s, [&m] { m.loop->Stop(); });
  m.loop->Run();
  // Leaving: dispose the profiles so that the scheduler forgets the task at
  // once rather than after the liveliness lease.
  dds::msg::PerformanceProfile key = dds::ToMsg(overall);
  m.profiles->raw()->dispose(&key, eprosima::fastdds::dds::HANDLE_NIL);
  if (m.last_conditional) m.profiles->raw()->dispose(&*m.last_conditional, eprosima::fastdds::dds::HANDLE_NIL);
  m.profiles->WaitForAcknowledgments(0.5);
  Log()->info("stop task={} grants={} revisions={} revoked={} ignored={} outcomes={} successes={}", m.opt.task,
              m.summary.grants_started, m.summary.revisions, m.summary.revoked, m.summary.ignored, m.summary.outcomes,
              m.summary.successes);
  for (const auto& line : m.skew->Summary()) Log()->info("clock {}", line);
  return m.summary;
}

}  // namespace verge::sched
