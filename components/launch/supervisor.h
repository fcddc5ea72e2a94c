// Runs the processes of a launch configuration and supervises them.
//
// Lifecycle: Run() starts every process (after its start_delay_s), each in a
// process group of its own and with PR_SET_PDEATHSIG(SIGKILL), so that a
// launcher that dies takes its children with it. The launcher is a child
// subreaper: descendants that a process leaves behind are reparented to it and
// reaped. Each line a process writes is printed with its name as a prefix
// ("scheduler | ..."), stdout to stdout and stderr to stderr.
//
// A process that ends is restarted when its restart policy says so, at most
// max_restarts times; when a required process has ended for good, or on
// SIGINT/SIGTERM (forwarded as they are to every process group), or when
// duration_s has passed, the launcher stops everything: the signal (SIGTERM
// for the latter two), then SIGKILL to the groups still alive after
// stop_timeout_s. A second SIGINT/SIGTERM sends SIGKILL at once. When a
// process's main process ends, what is left of its group is killed.
//
// Run() returns the launch's exit status:
//   0  every process ended with status 0 or was stopped by the launcher and
//      ended within the stop timeout;
//   1  a process failed for good (non-zero status, killed by a signal the
//      launcher did not send, could not be started) or had to be SIGKILLed.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "launch_config.h"

namespace verge::launch {

struct SupervisorOptions {
  bool prefix_output = true;   // "name | line"; false passes output through untouched
  bool color = false;          // colour the prefixes (a terminal)
};

class Supervisor {
 public:
  Supervisor(LaunchConfig config, SupervisorOptions options = {});
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Blocks until every process has ended. Installs its own SIGINT, SIGTERM,
  // SIGHUP and SIGCHLD handling (a signalfd) for the duration.
  int Run();

 private:
  struct Stream {
    int fd = -1;
    bool to_stderr = false;
    std::string partial;
  };
  struct Child {
    const ProcessConfig* config = nullptr;
    pid_t pid = -1;          // main process (and process group id); -1 when not running
    int restarts = 0;
    bool ended_for_good = false;
    bool failed = false;     // ended for good with a failure
    bool signalled_by_us = false;
    double next_start_s = 0; // monotonic time of the next (re)start when pid == -1
    Stream out, err;
    std::string label;       // the padded "name | " prefix
  };

  void Start(Child& child, double now_s);
  void OnExit(Child& child, int status, double now_s);
  void BeginStop(int signal, const std::string& why, double now_s);
  void SignalAll(int signal);
  void Drain(Child& child, Stream& stream, bool at_eof);
  void EmitLine(const Child& child, const Stream& stream, const std::string& line);
  void ReapAll(double now_s);
  bool AnyRunning() const;
  bool AnyStreamOpen() const;
  // The steps of Run's loop.
  void StartDue(double now, double t0);
  void ForceStop();
  bool StreamsDone(double now, double& all_ended_at);
  void PollOnce();
  void HandleSignals();

  LaunchConfig config_;
  SupervisorOptions options_;
  std::vector<Child> children_;
  int signal_fd_ = -1;
  bool stopping_ = false;
  double stop_deadline_s_ = 0;
  bool killed_after_timeout_ = false;
  bool forced_ = false;
};

}  // namespace verge::launch
