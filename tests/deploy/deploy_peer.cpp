// deploy_peer: small stand-ins for the scheduler and the vergence component
// (and for intruders and listeners) in the deployment tests, until the real
// components take their place. They use the project's topics, QoS profiles
// and environment exactly as the components do:
//   VERGE_DDS_DOMAIN   domain id           VERGE_QOS_DIR      XML folder
//   VERGE_QOS_PROFILE  participant profile (loopback, field, secure_<identity>)
//   VERGE_PROCESS      participant name    ROS_DISCOVERY_SERVER (field profile)
// and print one logfmt line per event on stdout (what the tests read):
//   event=grant_sent seq=3 task=vergence t=...
//
//   deploy_peer --role scheduler --task vergence [--period 0.2]
//       publishes a grant for the task every period, reads outcomes, reports
//       peers and the liveliness of the outcome writers.
//   deploy_peer --role task --task vergence [--switch-partition P]
//       publishes its profile, answers every grant for it with an outcome;
//       --switch-partition: after 1 s moves its publisher into partition P
//       (run time, Publisher::set_qos) and publishes the profile again as
//       task "<task>-in-P" (docs/DEPLOY.md, "Partitions").
//   deploy_peer --role intruder --task vergence [--forge-profile-task vergence]
//       tries to publish grants for the task and a profile of its own
//       (task intruder-$VERGE_PROCESS), or forged profiles of the named task
//       (policy "specialised", success 0.999 at every budget).
//   deploy_peer --role listen
//       reports every grant, profile and outcome it receives.
//   --clock-offset S: every timestamp written is S seconds off (clock skew tests).
// Every role ends after --duration seconds (default 30) or on SIGINT/SIGTERM.
// Exit: 0 done, 2 bad arguments, 3 the participant could not be created
// (e.g. refused credentials), 1 another failure.
#include <CLI/CLI.hpp>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/clock.h"
#include "common/error.h"
#include "common/log.h"
#include "dds/endpoint.h"

namespace {

using namespace verge::dds;
std::atomic<bool> g_stop{false};
std::mutex g_print_mutex;
// Grants of intruders carry this epoch, so that a listener can tell them apart.
constexpr uint64_t kIntruderEpoch = 42;
std::string g_switch_partition;  // --switch-partition

template <class... Args>
void Event(const char* format, Args... args) {
  std::lock_guard lock(g_print_mutex);
  std::printf(format, args...);
  std::printf(" t=%.6f\n", verge::UnixTimeNow());
  std::fflush(stdout);
}

std::string EnvOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// Alike dds/dds_test_util.h's MakeBudget on purpose: this stand-in is a program
// of its own (verge_dds only, no test headers) with a profile of its own values.
msg::PerformanceProfile MakeProfile(const std::string& task) {
  msg::PerformanceProfile p;
  p.task(task);
  p.policy("specialised");
  p.serving(true);
  p.computed_at_unix_s(verge::UnixTimeNow());
  p.column_px(8.0);
  for (int k = 1; k <= 5; ++k) {
    msg::BudgetStats b;
    b.k(static_cast<uint16_t>(k));
    b.success_rate(1.0 - 0.5 / k);
    b.success_ci_low(b.success_rate() - 0.05);
    b.success_ci_high(std::min(1.0, b.success_rate() + 0.05));
    b.sigma_c(1.0 / k);
    b.sigma_c_ci_low(0.5 / k);
    b.sigma_c_ci_high(1.5 / k);
    b.accuracy_bin_cols(1.0);
    b.cycle_mean_s(0.9);
    b.cycle_p50_s(0.85);
    b.cycle_p90_s(1.3);
    b.cycle_max_s(1.74);
    b.trials(100);
    p.budgets().push_back(b);
  }
  return p;
}

// --clock-offset: the stand-in's clock runs this far ahead (> 0) or behind
// (< 0) of the host's: every timestamp it writes is shifted by it.
double g_clock_offset_s = 0;

msg::CycleGrant MakeGrant(const std::string& task, uint64_t epoch, uint64_t seq) {
  msg::CycleGrant g;
  g.id().epoch(epoch);
  g.id().seq(seq);
  g.revision(0);
  g.task(task);
  g.cycles(3);
  const double now = verge::UnixTimeNow() + g_clock_offset_s;
  g.start_unix_s(now + 0.05);
  g.period_s(0.7);
  g.deadline_unix_s(now + 0.05 + 0.7 * 3);
  g.issued_at_unix_s(now);
  return g;
}

void WatchPeers(Participant& participant) {
  participant.OnPeerEvent([](const PeerEvent& e) {
    Event("event=peer kind=%s name=%s", ToString(e.kind), e.name.c_str());
  });
}

void SleepUntilStopped(double until_s) {
  while (!g_stop && verge::UnixTimeNow() < until_s) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

int RunScheduler(Participant& participant, const std::string& task, double period_s, double end_s) {
  WatchPeers(participant);
  Reader<msg::TaskOutcome> outcomes(participant, {
      .on_sample = [&](const msg::TaskOutcome& o, const SampleMeta&) {
        Event("event=outcome seq=%llu task=%s", static_cast<unsigned long long>(o.grant_id().seq()),
              o.task().c_str());
      },
      .on_liveliness = [](const LivelinessEvent& e) {
        Event("event=liveliness topic=task_outcome alive=%d writer=%s", e.alive ? 1 : 0, e.writer.c_str());
      }});
  Writer<msg::CycleGrant> grants(participant, {.on_matched = [](const MatchEvent& e) {
    Event("event=matched topic=cycle_grant matched=%d count=%d", e.matched ? 1 : 0, e.current_count);
  }});
  const uint64_t epoch = static_cast<uint64_t>(verge::UnixTimeNow() * 1e6);
  uint64_t seq = 0;
  double next = verge::UnixTimeNow();
  while (!g_stop && verge::UnixTimeNow() < end_s) {
    if (grants.matched_readers() > 0) {
      ++seq;
      if (grants.Write(MakeGrant(task, epoch, seq))) Event("event=grant_sent seq=%llu task=%s",
                                                           static_cast<unsigned long long>(seq), task.c_str());
    }
    next += period_s;
    SleepUntilStopped(next);
  }
  return 0;
}

// After a second, moves the participant's publisher (and so its writers)
// into partition g_switch_partition at run time and publishes the profile
// again as task "<task>-in-<partition>" (does access control see the move?).
template <class ProfileWriter>
void SwitchPartition(Participant& participant, ProfileWriter& profiles, const std::string& task) {
  SleepUntilStopped(verge::UnixTimeNow() + 1.0);
  auto* publisher = participant.core()->publisher();
  fdds::PublisherQos qos = publisher->get_qos();
  qos.partition().clear();
  qos.partition().push_back(g_switch_partition.c_str());
  const auto rc = publisher->set_qos(qos);
  Event("event=partition_switched partition=%s rc=%d", g_switch_partition.c_str(), static_cast<int>(rc()));
  SleepUntilStopped(verge::UnixTimeNow() + 1.0);
  const std::string moved = task + "-in-" + g_switch_partition;
  for (int i = 0; i < 5 && !g_stop; ++i) {
    if (profiles.Write(MakeProfile(moved))) Event("event=profile_sent task=%s", moved.c_str());
    SleepUntilStopped(verge::UnixTimeNow() + 0.2);
  }
}

int RunTask(Participant& participant, const std::string& task, double end_s) {
  WatchPeers(participant);
  Writer<msg::PerformanceProfile> profiles(participant);
  Writer<msg::TaskOutcome> outcomes(participant);
  Reader<msg::CycleGrant> grants(participant, {
      .on_sample = [&](const msg::CycleGrant& g, const SampleMeta&) {
        if (g.task() != task) return;
        Event("event=grant seq=%llu task=%s", static_cast<unsigned long long>(g.id().seq()), g.task().c_str());
        msg::TaskOutcome o;
        o.grant_id(g.id());
        o.revision(g.revision());
        o.task(task);
        o.cycles_executed(g.cycles());
        o.success(true);
        o.final_p_px(0.5);
        o.utility(1.0);
        o.finished_at_unix_s(verge::UnixTimeNow());
        outcomes.Write(o);
      }});
  if (!profiles.Write(MakeProfile(task))) return 1;
  Event("event=profile_sent task=%s", task.c_str());
  if (!g_switch_partition.empty()) SwitchPartition(participant, profiles, task);
  SleepUntilStopped(end_s);
  return 0;
}

// Creates an endpoint, or reports that Fast DDS (e.g. access control) refused it.
template <class Endpoint, class... Args>
std::unique_ptr<Endpoint> TryCreate(const char* kind, const char* topic, Participant& participant, Args&&... args) {
  try {
    return std::make_unique<Endpoint>(participant, std::forward<Args>(args)...);
  } catch (const std::exception& e) {
    Event("event=%s_refused topic=%s", kind, topic);
    return nullptr;
  }
}

// A forged profile that overclaims: success 0.999 at every budget (the
// frame log's curve 0.999000/0.999000/..., r(K) 0.9990 in `verge record`).
msg::PerformanceProfile MakeForgedProfile(const std::string& task) {
  msg::PerformanceProfile p = MakeProfile(task);
  for (auto& b : p.budgets()) {
    b.success_rate(0.999);
    b.success_ci_low(0.99);
    b.success_ci_high(1.0);
  }
  return p;
}

int RunIntruder(Participant& participant, const std::string& task, const std::string& forge_profile_task,
                double end_s) {
  auto grants = TryCreate<Writer<msg::CycleGrant>>("writer", "cycle_grant", participant);
  auto profiles = TryCreate<Writer<msg::PerformanceProfile>>("writer", "performance_profile", participant);
  const std::string own =
      forge_profile_task.empty() ? "intruder-" + EnvOr("VERGE_PROCESS", "x") : forge_profile_task;
  uint64_t seq = 0;
  while (!g_stop && verge::UnixTimeNow() < end_s) {
    ++seq;
    const bool g = grants && grants->Write(MakeGrant(task, kIntruderEpoch, seq));
    const bool p = profiles && profiles->Write(forge_profile_task.empty() ? MakeProfile(own) : MakeForgedProfile(own));
    Event("event=intrusion seq=%llu grant_written=%d profile_written=%d grant_readers=%d profile_readers=%d",
          static_cast<unsigned long long>(seq), g ? 1 : 0, p ? 1 : 0, grants ? grants->matched_readers() : 0,
          profiles ? profiles->matched_readers() : 0);
    SleepUntilStopped(verge::UnixTimeNow() + 0.1);
  }
  return 0;
}

int RunListener(Participant& participant, double end_s) {
  WatchPeers(participant);
  auto grants = TryCreate<Reader<msg::CycleGrant>>("reader", "cycle_grant", participant,
      Reader<msg::CycleGrant>::Options{.on_sample = [](const msg::CycleGrant& g, const SampleMeta& m) {
        Event("event=grant_received task=%s epoch=%llu seq=%llu writer=%s", g.task().c_str(),
              static_cast<unsigned long long>(g.id().epoch()), static_cast<unsigned long long>(g.id().seq()),
              m.writer.c_str());
      }});
  auto profiles = TryCreate<Reader<msg::PerformanceProfile>>("reader", "performance_profile", participant,
      Reader<msg::PerformanceProfile>::Options{.on_sample = [](const msg::PerformanceProfile& p, const SampleMeta& m) {
        Event("event=profile_received task=%s writer=%s", p.task().c_str(), m.writer.c_str());
      }});
  auto outcomes = TryCreate<Reader<msg::TaskOutcome>>("reader", "task_outcome", participant,
      Reader<msg::TaskOutcome>::Options{.on_sample = [](const msg::TaskOutcome& o, const SampleMeta&) {
        Event("event=outcome_received task=%s seq=%llu", o.task().c_str(),
              static_cast<unsigned long long>(o.grant_id().seq()));
      }});
  Event("event=listening");
  SleepUntilStopped(end_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"deploy_peer: stand-in scheduler / task / intruder / listener for the deployment tests"};
  std::string role, task = "vergence", name, profile, forge_profile_task;
  double period_s = 0.2, duration_s = 30;
  int domain = -1;
  app.add_option("--role", role, "scheduler, task, intruder or listen")
      ->required()->check(CLI::IsMember({"scheduler", "task", "intruder", "listen"}));
  app.add_option("--task", task, "task name the grants are for");
  app.add_option("--forge-profile-task", forge_profile_task, "intruder: forge profiles of this task (default: its own)");
  app.add_option("--switch-partition", g_switch_partition,
                 "task: move the publisher into this partition after 1 s and publish again");
  app.add_option("--name", name, "participant name (default: $VERGE_PROCESS, else the role)");
  app.add_option("--profile", profile, "participant QoS profile (default: $VERGE_QOS_PROFILE, else loopback)");
  app.add_option("--domain", domain, "DDS domain (default: $VERGE_DDS_DOMAIN, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--period", period_s, "seconds between grants (scheduler)")->check(CLI::Range(0.01, 60.0));
  app.add_option("--duration", duration_s, "end after this many seconds")->check(CLI::Range(0.0, 600.0));
  app.add_option("--clock-offset", g_clock_offset_s, "shift every timestamp written by S seconds (a skewed host)")
      ->check(CLI::Range(-10.0, 10.0));
  CLI11_PARSE(app, argc, argv);

  struct sigaction action {};
  action.sa_handler = [](int) { g_stop = true; };
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  try {
    verge::log::Init("deploy_peer");
    ParticipantOptions options;
    options.domain_id = domain >= 0 ? domain : DomainIdFromEnvironment(0);
    options.profile = profile.empty() ? EnvOr("VERGE_QOS_PROFILE", "loopback") : profile;
    options.name = name.empty() ? EnvOr("VERGE_PROCESS", role) : name;
    std::unique_ptr<Participant> participant;
    try {
      participant = std::make_unique<Participant>(options);
    } catch (const verge::InputError&) {
      throw;
    } catch (const std::exception& e) {
      Event("event=participant_refused profile=%s reason=\"%s\"", options.profile.c_str(), e.what());
      return 3;
    }
    Event("event=started role=%s name=%s profile=%s domain=%d", role.c_str(), options.name.c_str(),
          options.profile.c_str(), options.domain_id);
    const double end_s = verge::UnixTimeNow() + duration_s;
    int rc = 0;
    if (role == "scheduler") rc = RunScheduler(*participant, task, period_s, end_s);
    if (role == "task") rc = RunTask(*participant, task, end_s);
    if (role == "intruder") rc = RunIntruder(*participant, task, forge_profile_task, end_s);
    if (role == "listen") rc = RunListener(*participant, end_s);
    Event("event=stopped role=%s", role.c_str());
    return rc;
  } catch (const verge::InputError& e) {
    std::fprintf(stderr, "deploy_peer: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deploy_peer: failed: %s\n", e.what());
    return 1;
  }
}
