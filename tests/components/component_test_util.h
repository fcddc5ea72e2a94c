// Multi-process test harness: child processes that are always killed (RAII,
// and PR_SET_PDEATHSIG should the test process itself die), per-test DDS
// domains and UDP ports, and a test participant in the scheduler's role.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/clock.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"

namespace verge::testing {

inline int TestDomain() { return 1 + static_cast<int>(::getpid() % 230); }
// Two UDP ports (sim_head's and the component's) of this test process.
inline int TestCanPort() { return 31000 + static_cast<int>(::getpid() % 15000) * 2; }
inline std::string Bin(const std::string& name) { return std::string(VERGE_BINARY_DIR) + "/bin/" + name; }

inline bool WaitUntil(const std::function<bool()>& cond, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (cond()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return cond();
}

// A child process; the destructor stops it (SIGTERM, then SIGKILL after
// `grace_s`) and reaps it. The child gets SIGKILL if this process dies.
class Child {
 public:
  // `environment`: NAME=VALUE entries added to the child's environment.
  Child(const std::vector<std::string>& argv, const std::string& log_file,
        const std::vector<std::string>& environment = {}) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      const int fd = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        ::close(fd);
      }
      for (const auto& entry : environment) ::putenv(const_cast<char*>(entry.c_str()));
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Child() { Stop(SIGTERM, 5.0); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // Still running?
  bool Running() {
    if (pid_ <= 0 || exited_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  // Sends `sig`, waits up to grace_s, then SIGKILL. Returns the wait status.
  int Stop(int sig, double grace_s) {
    if (pid_ <= 0) return -1;
    if (!exited_) {
      ::kill(pid_, sig);
      if (!WaitUntil([&] { return !Running(); }, grace_s)) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status_, 0);
        exited_ = true;
        killed_ = true;
      }
    }
    return status_;
  }
  bool needed_sigkill() const { return killed_; }

 private:
  pid_t pid_ = -1;
  bool exited_ = false, killed_ = false;
  int status_ = -1;
};

// The Q-table and profiles the multi-process tests serve: in ctest the fixture
// `components_learn` trains them once (tests/components/CMakeLists.txt, the
// same command); a run outside ctest trains them here into `learned_dir`,
// bounded by `timeout_s`, with the log in `log_file`. True when both files are
// there afterwards.
inline bool EnsureLearnedFiles(const std::string& learned_dir, const std::string& log_file,
                               double timeout_s = 600.0) {
  namespace fs = std::filesystem;
  auto present = [&] { return fs::exists(learned_dir + "/profiles.yaml") && fs::exists(learned_dir + "/qtable.yaml"); };
  if (present()) return true;
  Child train({Bin("vergence_component"), "--train-only", "--train-trials", "400", "--eval-trials", "40",
               "--train-out", learned_dir, "--task", "vergence"},
              log_file);
  WaitUntil([&] { return !train.Running(); }, timeout_s);
  return present();
}

// The scheduler's side: grants out; profiles, outcomes and telemetry in.
class SchedulerPeer {
 public:
  explicit SchedulerPeer(int domain)
      : participant_(dds::ParticipantOptions{.domain_id = domain, .name = "test-scheduler"}),
        outcomes_(participant_, {.on_sample = [this](const dds::msg::TaskOutcome& o, const dds::SampleMeta&) {
                    std::lock_guard lock(mutex_);
                    outcomes_seen_.push_back(o);
                  }}),
        telemetry_(participant_, {.on_sample = [this](const dds::msg::VergenceTelemetry& t, const dds::SampleMeta&) {
                     std::lock_guard lock(mutex_);
                     telemetry_seen_.push_back(t);
                   }}),
        grants_(participant_) {}

  dds::Participant& participant() { return participant_; }
  dds::Writer<dds::msg::CycleGrant>& grants() { return grants_; }

  // A first revision starting now.
  static dds::msg::CycleGrant MakeGrant(const std::string& task, uint64_t seq, int cycles, double period_s = 0.7,
                                        uint64_t epoch = 7) {
    dds::msg::CycleGrant g;
    g.id(dds::MakeGrantId(epoch, seq));
    g.revision(0);
    g.task(task);
    g.cycles(static_cast<uint16_t>(cycles));
    const double now = UnixTimeNow();
    g.start_unix_s(now);
    g.period_s(period_s);
    g.deadline_unix_s(0.0);
    g.issued_at_unix_s(now);
    return g;
  }

  std::vector<dds::msg::TaskOutcome> outcomes() {
    std::lock_guard lock(mutex_);
    return outcomes_seen_;
  }
  std::vector<dds::msg::TaskOutcome> OutcomesOf(uint64_t seq, uint64_t epoch = 7) {
    std::vector<dds::msg::TaskOutcome> out;
    for (const auto& o : outcomes()) {
      if (o.grant_id().seq() == seq && o.grant_id().epoch() == epoch) out.push_back(o);
    }
    return out;
  }
  std::vector<dds::msg::VergenceTelemetry> TelemetryOf(uint64_t seq, uint64_t epoch = 7) {
    std::lock_guard lock(mutex_);
    std::vector<dds::msg::VergenceTelemetry> out;
    for (const auto& t : telemetry_seen_) {
      if (t.grant_id().seq() == seq && t.grant_id().epoch() == epoch) out.push_back(t);
    }
    return out;
  }
  size_t telemetry_count() {
    std::lock_guard lock(mutex_);
    return telemetry_seen_.size();
  }

 private:
  dds::Participant participant_;
  std::mutex mutex_;
  std::vector<dds::msg::TaskOutcome> outcomes_seen_;
  std::vector<dds::msg::VergenceTelemetry> telemetry_seen_;
  dds::Reader<dds::msg::TaskOutcome> outcomes_;
  dds::Reader<dds::msg::VergenceTelemetry> telemetry_;
  dds::Writer<dds::msg::CycleGrant> grants_;
};

}  // namespace verge::testing
