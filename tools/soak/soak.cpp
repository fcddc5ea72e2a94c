// Soak of the deployment (docs/RELIABILITY.md "Soak"): real
// processes -- sim_head, vergence_component and one or two anytime_task --
// served by a scheduler-role participant that sends N grants in all (k = 1..3
// cycles, at most --window outstanding per task). Checks that every grant gets
// exactly one outcome (none lost, none duplicated, none for a grant never
// sent, each from the task it was sent to, cycles accounted within the grant),
// that every process is still running at the end, and samples the resident
// memory (/proc/PID/status VmRSS) of each process after a warm-up (the first
// 10 % of the outcomes) and at the end: with --rss-check the drift must be
// below --rss-tolerance (10 %). Prints a table. Exit 0 when every check holds,
// 1 when one fails, 2 on a bad option.
//
//   build-rel/bin/verge_soak --grants 10000 --rss-check            # the full soak (minutes)
//   build-rel/bin/verge_soak --grants 300                          # the ctest version (no RSS check)
//   options: --time-scale S (10)  --anytime 0|1|2 (2)  --window W (4)  --vergence-share F (0.3)
//            --vergence-period S (0.7)  --anytime-period S (0.1)  --learned DIR  --keep-logs
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "support/components.h"
#include "support/ports.h"
#include "support/test_domain.h"

using namespace verge;
using namespace verge::testing;

namespace {

constexpr uint64_t kEpoch = 11;

long RssKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

struct Task {
  std::string name, label;
  std::unique_ptr<ChildProcess> child;  // null for the vergence task (its process is `comp`)
  pid_t pid = 0;
  int quota = 0, sent = 0;
  double period_s = 0.1;
  std::map<uint64_t, int> cycles_of;  // seq -> cycles granted
};

struct Seen {
  std::mutex mutex;
  // (task, seq) -> outcomes received
  std::map<std::pair<std::string, uint64_t>, int> count;
  std::map<std::string, int> per_task;  // outcomes received per task
  std::vector<verge::dds::msg::TaskOutcome> all;
  std::set<std::string> profiles;  // tasks whose profile arrived
  size_t total = 0;
};

void Usage() {
  std::cerr << "verge_soak [--grants N] [--time-scale S] [--anytime 0|1|2] [--window W] [--vergence-share F]\n"
               "           [--vergence-period S] [--anytime-period S] [--rss-check] [--rss-tolerance F]\n"
               "           [--learned DIR] [--keep-logs]\n";
}

}  // namespace

int main(int argc, char** argv) {
  int grants = 10000, anytime = 2, window = 4;
  double scale = 10.0, vergence_share = 0.3, vergence_period = 0.7, anytime_period = 0.1, rss_tolerance = 0.10;
  bool rss_check = false, keep_logs = false;
  std::string learned = COMPONENTS_LEARNED_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--grants") grants = std::atoi(value().c_str());
    else if (a == "--time-scale") scale = std::atof(value().c_str());
    else if (a == "--anytime") anytime = std::atoi(value().c_str());
    else if (a == "--window") window = std::atoi(value().c_str());
    else if (a == "--vergence-share") vergence_share = std::atof(value().c_str());
    else if (a == "--vergence-period") vergence_period = std::atof(value().c_str());
    else if (a == "--anytime-period") anytime_period = std::atof(value().c_str());
    else if (a == "--rss-tolerance") rss_tolerance = std::atof(value().c_str());
    else if (a == "--learned") learned = value();
    else if (a == "--rss-check") rss_check = true;
    else if (a == "--keep-logs") keep_logs = true;
    else {
      std::cerr << "unknown option " << a << "\n";
      Usage();
      return 2;
    }
  }
  if (grants < 10 || grants > 1000000 || !(scale > 0 && scale <= 100) || anytime < 0 || anytime > 2 || window < 1 ||
      !(vergence_share >= 0 && vergence_share <= 1) || !(vergence_period > 0) || !(anytime_period > 0) ||
      !(rss_tolerance > 0) || (anytime == 0 && vergence_share < 1)) {
    std::cerr << "bad option value (--grants 10..1000000, --time-scale (0,100], --anytime 0..2, "
                 "--vergence-share [0,1] (1 when --anytime 0), periods > 0)\n";
    return 2;
  }
  ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  ::setenv("VERGE_LOG", "warn", 0);
  const int domain = TestDomain();
  const std::vector<uint16_t> ports = FreeUdpPorts(2);  // sim_head's and the component's CAN-over-UDP ports
  const std::string dir = "/tmp/verge_soak_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  if (!std::filesystem::exists(learned + "/profiles.yaml")) {
    std::cerr << "[soak] training the component's Q-table and profiles into " << learned << "\n";
  }
  if (!EnsureLearnedFiles(learned, dir + "/train.log", 900.0)) {
    std::cerr << "[soak] training failed; see " << dir << "/train.log\n";
    return 1;
  }
  const std::string s = std::to_string(scale);
  const std::string suffix = std::to_string(::getpid());
  const std::string vtask = "soak_vergence_" + suffix;
  int exit_code = 0;
  {
    const std::string p0 = std::to_string(ports[0]), p1 = std::to_string(ports[1]);
    ChildProcess head({Bin("sim_head"), "--bus", "udp:127.0.0.1:" + p0 + ":" + p1, "--domain", std::to_string(domain),
                       "--time-scale", s, "--frame-rate", "15"},
                      dir + "/sim_head.log");
    ChildProcess comp({Bin("vergence_component"), "--bus", "udp:127.0.0.1:" + p1 + ":" + p0, "--domain",
                       std::to_string(domain), "--time-scale", s, "--task", vtask, "--qtable",
                       learned + "/qtable.yaml", "--profiles", learned + "/profiles.yaml", "--config",
                       ComponentConfig(dir + "/vergence.yaml", std::string(VERGE_SOURCE_DIR) + "/deploy/axes",
                                       vergence_period, scale)},
                      dir + "/vergence.log");
    std::vector<Task> tasks;
    {
      Task v;
      v.name = vtask;
      v.label = "vergence_component";
      v.pid = comp.pid();
      v.period_s = vergence_period;
      tasks.push_back(std::move(v));
    }
    const char* configs[2] = {"anytime_concave.yaml", "anytime_table.yaml"};
    for (int i = 0; i < anytime; ++i) {
      Task t;
      t.name = std::string("soak_") + static_cast<char>('a' + i) + "_" + suffix;
      t.label = std::string("anytime_task ") + static_cast<char>('a' + i);
      t.period_s = anytime_period;
      t.child = std::make_unique<ChildProcess>(
          std::vector<std::string>{Bin("anytime_task"), "--config",
                                   std::string(VERGE_SOURCE_DIR) + "/deploy/config/" + configs[i], "--task", t.name,
                                   "--domain", std::to_string(domain), "--time-scale", s, "--seed",
                                   std::to_string(17 + i)},
          dir + "/anytime_" + static_cast<char>('a' + i) + ".log");
      t.pid = t.child->pid();
      tasks.push_back(std::move(t));
    }
    // Quotas: the vergence component's share, the rest split among the anytime tasks.
    tasks[0].quota = anytime == 0 ? grants : static_cast<int>(grants * vergence_share + 0.5);
    for (int i = 0; i < anytime; ++i) {
      const int rest = grants - tasks[0].quota;
      tasks[1 + i].quota = rest / anytime + (i < rest % anytime ? 1 : 0);
    }

    verge::dds::Participant participant(verge::dds::ParticipantOptions{.domain_id = domain, .name = "scheduler"});
    Seen seen;
    verge::dds::Reader<verge::dds::msg::TaskOutcome> outcomes(
        participant, {.on_sample = [&](const verge::dds::msg::TaskOutcome& o, const verge::dds::SampleMeta&) {
          std::lock_guard lock(seen.mutex);
          ++seen.count[{o.task().to_string(), o.grant_id().seq()}];
          ++seen.per_task[o.task().to_string()];
          seen.all.push_back(o);
          ++seen.total;
        }});
    verge::dds::Reader<verge::dds::msg::PerformanceProfile> profiles(
        participant, {.on_sample = [&](const verge::dds::msg::PerformanceProfile& p, const verge::dds::SampleMeta&) {
          std::lock_guard lock(seen.mutex);
          seen.profiles.insert(p.task().to_string());
        }});
    verge::dds::Writer<verge::dds::msg::CycleGrant> writer(participant);
    const bool up = WaitUntil(
        [&] {
          std::lock_guard lock(seen.mutex);
          for (const Task& t : tasks)
            if (!seen.profiles.count(t.name)) return false;
          return static_cast<size_t>(writer.matched_readers()) >= tasks.size();
        },
        150.0);
    if (!up) {
      std::cerr << "[soak] the processes did not come up (profiles / grant readers); logs in " << dir << "\n";
      return 1;
    }
    std::printf("[soak] %d grants: vergence %d, anytime %d x ~%d; time scale %g, window %d, periods %g / %g s\n",
                grants, tasks[0].quota, anytime, anytime ? tasks[1].quota : 0, scale, window, vergence_period,
                anytime_period);
    std::fflush(stdout);

    std::mt19937 rng(42);
    std::uniform_int_distribution<int> k_of(1, 3);
    uint64_t seq = 1;
    const size_t warmup = std::max<size_t>(50, static_cast<size_t>(grants) / 10);
    std::map<pid_t, long> rss_warm, rss_end;
    auto sample = [&](std::map<pid_t, long>& into) {
      into[head.pid()] = RssKb(head.pid());
      for (const Task& t : tasks) into[t.pid] = RssKb(t.pid);
      into[::getpid()] = RssKb(::getpid());
    };
    const auto t0 = std::chrono::steady_clock::now();
    auto last_progress = t0;
    size_t last_total = 0;
    int next_report = 1;
    bool stalled = false;
    while (true) {
      size_t total = 0;
      std::map<std::string, int> per_task;
      {
        std::lock_guard lock(seen.mutex);
        total = seen.total;
        per_task = seen.per_task;
      }
      bool all_sent = true, sent_any = false;
      for (Task& t : tasks) {
        if (t.sent >= t.quota) continue;
        all_sent = false;
        if (t.sent - per_task[t.name] >= window) continue;
        const int k = k_of(rng);
        verge::dds::msg::CycleGrant g = SchedulerPeer::MakeGrant(t.name, seq, k, t.period_s, kEpoch);
        t.cycles_of[seq] = k;
        ++seq;
        ++t.sent;
        sent_any = true;
        if (!writer.Write(g)) {
          std::cerr << "[soak] writing grant " << seq - 1 << " failed\n";
          exit_code = 1;
        }
      }
      const auto now = std::chrono::steady_clock::now();
      if (total != last_total) {
        last_total = total;
        last_progress = now;
      }
      if (rss_warm.empty() && total >= warmup) sample(rss_warm);
      if (total * 10 >= static_cast<size_t>(grants) * next_report) {
        std::printf("[soak] %3d %%  %zu outcomes  %.0f s\n", next_report * 10, total,
                    std::chrono::duration<double>(now - t0).count());
        std::fflush(stdout);
        ++next_report;
      }
      if (all_sent && total >= static_cast<size_t>(grants)) break;
      if (now - last_progress > std::chrono::seconds(60)) {
        std::cerr << "[soak] no outcome for 60 s after " << total << " outcomes\n";
        stalled = true;
        break;
      }
      if (!sent_any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sample(rss_end);
    // Late duplicates would arrive now (a fixed wait: every grant is answered,
    // so no later outcome of the processes is left to wait for).
    std::this_thread::sleep_for(std::chrono::seconds(2));

    // Every process still up?
    bool all_running = head.Running() && comp.Running();
    for (Task& t : tasks)
      if (t.child) all_running = all_running && t.child->Running();

    // Accounting.
    int lost = 0, duplicated = 0, unexpected = 0, bad_cycles = 0;
    size_t received = 0;
    std::map<std::string, int> lost_of, dup_of;
    {
      std::lock_guard lock(seen.mutex);
      received = seen.all.size();
      std::map<std::string, const Task*> by_name;
      for (const Task& t : tasks) by_name[t.name] = &t;
      for (const Task& t : tasks) {
        for (const auto& [sq, k] : t.cycles_of) {
          const auto it = seen.count.find({t.name, sq});
          const int n = it == seen.count.end() ? 0 : it->second;
          if (n == 0) ++lost, ++lost_of[t.name];
          if (n > 1) duplicated += n - 1, dup_of[t.name] += n - 1;
        }
      }
      for (const auto& o : seen.all) {
        const auto t = by_name.find(o.task().to_string());
        if (o.grant_id().epoch() != kEpoch || t == by_name.end() || !t->second->cycles_of.count(o.grant_id().seq())) {
          ++unexpected;
          continue;
        }
        const int k = t->second->cycles_of.at(o.grant_id().seq());
        if (o.cycles_executed() + o.cycles_dropped() + o.cycles_returned() > k || o.cycles_executed() > k) ++bad_cycles;
      }
    }
    std::printf("\n%-20s %8s %8s %6s %11s\n", "task", "granted", "outcomes", "lost", "duplicated");
    for (const Task& t : tasks) {
      int n = 0;
      {
        std::lock_guard lock(seen.mutex);
        n = seen.per_task[t.name];
      }
      std::printf("%-20s %8d %8d %6d %11d\n", t.label.c_str(), t.sent, n, lost_of[t.name], dup_of[t.name]);
    }
    std::printf("all: %d grants, %zu outcomes, lost %d, duplicated %d, unexpected %d, cycles over the grant %d; "
                "%.1f s wall (%.1f grants/s)\n",
                grants, received, lost, duplicated, unexpected, bad_cycles, wall_s, grants / wall_s);

    std::printf("\n%-20s %8s %14s %14s %8s\n", "process", "pid", "RSS warm-up kB", "RSS end kB", "drift");
    bool rss_ok = true;
    auto row = [&](const std::string& label, pid_t pid, bool checked) {
      const long w = rss_warm.count(pid) ? rss_warm[pid] : -1, e = rss_end.count(pid) ? rss_end[pid] : -1;
      const double drift = w > 0 && e > 0 ? static_cast<double>(e - w) / static_cast<double>(w) : 0.0;
      std::printf("%-20s %8d %14ld %14ld %+7.1f %%%s\n", label.c_str(), static_cast<int>(pid), w, e, 100.0 * drift,
                  checked ? "" : "  (not checked)");
      if (checked && (w <= 0 || e <= 0 || std::abs(drift) >= rss_tolerance)) rss_ok = false;
    };
    row("sim_head", head.pid(), true);
    for (const Task& t : tasks) row(t.label, t.pid, true);
    row("verge_soak (driver)", ::getpid(), false);

    const bool counts_ok = lost == 0 && duplicated == 0 && unexpected == 0 && bad_cycles == 0 && !stalled;
    std::printf("\nno loss / duplication: %s;  processes running: %s;  RSS drift < %.0f %%: %s\n",
                counts_ok ? "yes" : "NO", all_running ? "yes" : "NO", 100 * rss_tolerance,
                rss_check ? (rss_ok ? "yes" : "NO") : (rss_ok ? "yes (not checked)" : "no (not checked)"));
    if (!counts_ok || !all_running || (rss_check && !rss_ok)) exit_code = 1;
    if (exit_code) keep_logs = true;
  }
  if (keep_logs) std::printf("logs: %s\n", dir.c_str());
  else std::filesystem::remove_all(dir);
  return exit_code;
}
