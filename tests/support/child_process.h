// The tests' one child-process class: a program started with fork/exec, its
// stdout and stderr in a log file, stopped and reaped by the destructor
// (SIGTERM, then SIGKILL after 5 s), and given PR_SET_PDEATHSIG so that even
// a crashed test leaves none behind. (PR_SET_PDEATHSIG follows the thread
// that started the child: start children from one that outlives them, as the
// test's own thread does.)
#pragma once

#include <signal.h>    // the signals Signal() and Stop() send
#include <sys/types.h>
#include <sys/wait.h>  // WIFEXITED and the like, for the wait statuses

#include <optional>
#include <string>
#include <vector>

namespace verge::testing {

class ChildProcess {
 public:
  // Runs `argv`: argv[0] is the executable's path, or a name looked up in
  // PATH (e.g. "ip"). stdout and stderr go to `log_path` (truncated), or
  // stay this process's when it is "". `env`: NAME=VALUE entries that replace
  // or add to this process's environment. Throws when fork fails; when exec
  // fails, the child writes why to the log and exits 127.
  explicit ChildProcess(const std::vector<std::string>& argv, std::string log_path = "",
                        const std::vector<std::string>& env = {});
  // Stop(SIGTERM, 5.0).
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The child's pid (kept after it ended; never signalled then).
  pid_t pid() const { return pid_; }
  // Still running? Reaps it, without blocking, when it has ended.
  bool Running();
  // Sends `sig` while it runs (a no-op once it ended).
  void Signal(int sig);
  // Waits up to `timeout_s` for its end: the wait status, or nullopt while it
  // still runs (it is left running).
  std::optional<int> Wait(double timeout_s);
  // Sends `sig`, waits up to `grace_s`, then SIGKILL: the wait status (-1
  // when fork had failed). At once when it already ended.
  int Stop(int sig, double grace_s);
  // Whether Stop() had to SIGKILL it.
  bool needed_sigkill() const { return killed_; }
  // SIGKILL and reap (a no-op once it ended).
  void Kill();
  // The wait status once it ended and was reaped.
  std::optional<int> status() const { return status_; }

  // The log so far ("" when it has none).
  std::string Log() const;
  const std::string& log_path() const { return log_path_; }

 private:
  void Reap(bool block);

  std::string log_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;
  bool killed_ = false;
};

// A wait status as a shell would report it: the exit status, 128 + the
// signal when a signal ended the process, -1 for none (still running).
int ExitCode(const std::optional<int>& wait_status);

}  // namespace verge::testing
