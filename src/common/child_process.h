// A child process with its stdout and stderr in a file, SIGKILLed (and
// reaped) if still running when destroyed: for a tool that starts processes
// and watches them, e.g. `verge experiment --live`.
//
//   verge::ChildProcess scheduler({bin + "/scheduler", "--domain", "7"}, "scheduler.log", {"VERGE_LOG=info"});
//   ...
//   scheduler.Signal(SIGTERM);
//   if (!scheduler.Wait(5.0)) ...;   // SIGKILL at destruction
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace verge {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with `argv`, stdout and stderr to `log`
  // (truncated), the environment of this process plus `extra_env`
  // ("NAME=value" each). Throws std::runtime_error "cannot start <argv[0]>: ...".
  ChildProcess(const std::vector<std::string>& argv, const std::string& log,
               const std::vector<std::string>& extra_env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Sends signal `s` while it runs (not yet reaped).
  void Signal(int s);
  bool running();
  // True when it ended within `timeout_s`.
  bool Wait(double timeout_s);
  // Its wait status (waitpid) once reaped; 0 before.
  int status() const { return status_; }

 private:
  void Reap(bool block);
  pid_t pid_ = -1;
  int status_ = 0;
};

}  // namespace verge
