// `verge top`: a live one-screen view of this system's DDS graph:
// the participants, and per task its profiles, request, grants, outcomes and
// telemetry, refreshed every --interval seconds.
//
//   verge top                       # refreshes until Ctrl-C
//   verge top --once --window 3     # listens 3 s, prints one table, exits
//   verge top --duration 10         # refreshes for 10 s
//
// It joins the domain like any component (VERGE_DDS_DOMAIN / --domain, QoS
// profile from VERGE_QOS_PROFILE / --qos-profile, default loopback) and only
// subscribes. Stereo frames are not subscribed (0.5 MB each).
#if __has_include("SchedulingPubSubTypes.h")  // built with VERGE_WITH_DDS

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "cli.h"
#include "common/signals.h"
#include "common/clock.h"
#include "common/error.h"
#include "dds/process_flags.h"
#include "dds/endpoint.h"

namespace {

using namespace verge::dds;


struct TaskView {
  std::set<std::string> policies;
  std::string serving_policy;
  int budgets = 0;                 // K of the serving (or latest) profile
  double serving_r_at_k = -1;      // success rate at k = K
  bool has_request = false;
  int wanted = 0;
  uint64_t grants = 0;
  std::string last_grant;          // "epoch:seq r<revision> x<cycles>"
  uint64_t outcomes = 0;
  uint64_t successes = 0;
  double last_p_px = 0;
  bool has_outcome = false;
  uint64_t telemetry = 0;
  double last_vergence_deg = 0;
};

// What verge top has seen; written from Fast DDS threads, read by the printer.
class GraphView {
 public:
  void Peer(const PeerEvent& e) {
    std::lock_guard lock(mutex_);
    if (e.kind == PeerEvent::Kind::kDiscovered) {
      participants_[e.guid_prefix] = e.name;
    } else {
      participants_.erase(e.guid_prefix);
      ++departed_;
    }
  }
  void Profile(const msg::PerformanceProfile& p) {
    std::lock_guard lock(mutex_);
    TaskView& t = tasks_[p.task().to_string()];
    const std::string condition = p.condition().to_string();
    t.policies.insert(p.policy().to_string() + (condition.empty() ? "" : "[" + condition + "]"));
    if (p.serving() || t.serving_policy.empty()) {
      if (p.serving()) t.serving_policy = p.policy().to_string();
      t.budgets = static_cast<int>(p.budgets().size());
      t.serving_r_at_k = p.budgets().empty() ? -1 : p.budgets().back().success_rate();
    }
  }
  void Request(const msg::CycleRequest& r) {
    std::lock_guard lock(mutex_);
    TaskView& t = tasks_[r.task().to_string()];
    t.has_request = true;
    t.wanted = r.wanted_cycles();
  }
  void Grant(const msg::CycleGrant& g) {
    std::lock_guard lock(mutex_);
    TaskView& t = tasks_[g.task().to_string()];
    ++t.grants;
    t.last_grant = fmt::format("{}:{} r{} x{}", g.id().epoch() % 100000, g.id().seq(), g.revision(), g.cycles());
  }
  void Outcome(const msg::TaskOutcome& o) {
    std::lock_guard lock(mutex_);
    TaskView& t = tasks_[o.task().to_string()];
    ++t.outcomes;
    t.successes += o.success() ? 1 : 0;
    t.last_p_px = o.final_p_px();
    t.has_outcome = true;
  }
  void Telemetry(const msg::VergenceTelemetry& v) {
    std::lock_guard lock(mutex_);
    TaskView& t = tasks_[v.task().to_string()];
    ++t.telemetry;
    t.last_vergence_deg = v.vergence_deg();
  }

  std::string Render(int domain, const std::string& profile, double elapsed_s, uint64_t rejected) const {
    std::lock_guard lock(mutex_);
    std::ostringstream out;
    out << fmt::format("verge top  domain {}  profile {}  {:.1f} s  participants {}  tasks {}  rejected samples {}\n",
                       domain, profile, elapsed_s, participants_.size(), tasks_.size(), rejected);
    out << "\nPARTICIPANTS\n";
    if (participants_.empty()) out << "  (none seen)\n";
    std::multimap<std::string, std::string> by_name;
    for (const auto& [guid, name] : participants_) by_name.emplace(name, guid);
    for (const auto& [name, guid] : by_name) out << fmt::format("  {:<24} {}\n", name.empty() ? "(unnamed)" : name, guid);
    if (departed_ > 0) out << fmt::format("  ({} departed)\n", departed_);
    out << "\nTASKS\n";
    out << fmt::format("  {:<16} {:<22} {:>3} {:>7} {:>6} {:>7} {:<22} {:>8} {:>7} {:>8} {:>9}\n", "task", "profiles",
                       "K", "r(K)", "wants", "grants", "last grant", "outcomes", "success", "last p", "telemetry");
    if (tasks_.empty()) out << "  (none seen)\n";
    for (const auto& [name, t] : tasks_) {
      std::string policies;
      for (const auto& p : t.policies) policies += (policies.empty() ? "" : ",") + p;
      if (policies.size() > 22) policies = policies.substr(0, 19) + "...";
      out << fmt::format("  {:<16} {:<22} {:>3} {:>7} {:>6} {:>7} {:<22} {:>8} {:>7} {:>8} {:>9}\n", name,
                         policies.empty() ? "-" : policies, t.budgets,
                         t.serving_r_at_k < 0 ? std::string("-") : fmt::format("{:.2f}", t.serving_r_at_k),
                         t.has_request ? std::to_string(t.wanted) : "-", t.grants,
                         t.last_grant.empty() ? "-" : t.last_grant, t.outcomes,
                         t.outcomes ? fmt::format("{:.0f}%", 100.0 * t.successes / t.outcomes) : std::string("-"),
                         t.has_outcome ? fmt::format("{:.2f}", t.last_p_px) : std::string("-"), t.telemetry);
    }
    return out.str();
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> participants_;  // guid prefix -> name
  uint64_t departed_ = 0;
  std::map<std::string, TaskView> tasks_;
};

struct TopOptions {
  verge::dds::DdsFlags dds;  // --domain, --qos-profile
  bool once = false;
  double window_s = 2.0;
  double duration_s = 0;  // 0: until interrupted
  double interval_s = 1.0;
};

void RunTop(const TopOptions& o) {
  const ParticipantOptions options = ParticipantOptionsFor(ResolveDds({}, o.dds), "verge-top");

  GraphView view;
  Participant participant(options);
  participant.OnPeerEvent([&](const PeerEvent& e) { view.Peer(e); });
  Reader<msg::PerformanceProfile> profiles(participant, {.on_sample = [&](const auto& s, const SampleMeta&) {
    view.Profile(s);
  }});
  Reader<msg::CycleRequest> requests(participant, {.on_sample = [&](const auto& s, const SampleMeta&) {
    view.Request(s);
  }});
  Reader<msg::CycleGrant> grants(participant, {.on_sample = [&](const auto& s, const SampleMeta&) {
    view.Grant(s);
  }});
  Reader<msg::TaskOutcome> outcomes(participant, {.on_sample = [&](const auto& s, const SampleMeta&) {
    view.Outcome(s);
  }});
  Reader<msg::VergenceTelemetry> telemetry(participant, {.on_sample = [&](const auto& s, const SampleMeta&) {
    view.Telemetry(s);
  }});
  auto rejected = [&] {
    return profiles.stats().rejected + requests.stats().rejected + grants.stats().rejected +
           outcomes.stats().rejected + telemetry.stats().rejected;
  };

  verge::signals::Install({SIGINT, SIGTERM});

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto sleep_until = [&](double t_s) {
    while (!verge::signals::StopRequested() && elapsed() < t_s) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  if (o.once) {
    sleep_until(o.window_s);
    std::fputs(view.Render(options.domain_id, options.profile, elapsed(), rejected()).c_str(), stdout);
  } else {
    const bool tty = ::isatty(1);
    for (double next = o.interval_s; !verge::signals::StopRequested(); next += o.interval_s) {
      if (o.duration_s > 0) next = std::min(next, o.duration_s);
      sleep_until(next);
      const std::string screen = view.Render(options.domain_id, options.profile, elapsed(), rejected());
      if (tty) {
        std::fputs("\033[H\033[2J", stdout);  // one screen, redrawn
      } else {
        std::fputs("----\n", stdout);         // a log of snapshots when piped
      }
      std::fputs(screen.c_str(), stdout);
      std::fflush(stdout);
      if (o.duration_s > 0 && elapsed() >= o.duration_s) break;
    }
  }
  std::fflush(stdout);
}

verge::cli::Registrar reg("top", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("top", "Live view of the DDS graph: participants, tasks, profiles, grants, outcomes");
  auto o = std::make_shared<TopOptions>();
  AddDdsFlags(*cmd, o->dds);
  cmd->add_flag("--once", o->once, "listen for --window seconds, print one table and exit");
  cmd->add_option("--window", o->window_s, "seconds to listen before --once prints (default 2)")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--duration", o->duration_s, "stop refreshing after S seconds (default: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--interval", o->interval_s, "seconds between refreshes (default 1)")->check(CLI::Range(0.05, 3600.0));
  cmd->callback([o] { RunTop(*o); });
});

}  // namespace

#endif  // __has_include("SchedulingPubSubTypes.h")
