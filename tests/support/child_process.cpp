#include "support/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/wait.h"

extern char** environ;

namespace verge::testing {

namespace {

// `name` when it names a path, else the first executable `name` in PATH
// (resolved before fork: the child may only make async-signal-safe calls).
std::string Executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return name;  // exec fails and says so in the log
}

// This process's environment with `overrides` (NAME=VALUE) replacing or added.
std::vector<std::string> Environment(const std::vector<std::string>& overrides) {
  auto name_of = [](const std::string& entry) { return entry.substr(0, entry.find('=') + 1); };
  std::vector<std::string> out;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    bool replaced = false;
    for (const auto& o : overrides) replaced = replaced || name_of(o) == name_of(entry);
    if (!replaced) out.push_back(entry);
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, std::string log_path,
                           const std::vector<std::string>& env)
    : log_path_(std::move(log_path)) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  // Everything the child needs is built here: after fork, only
  // async-signal-safe calls (the test process has DDS threads).
  const std::string exe = Executable(argv[0]);
  std::vector<std::string> args = argv;
  std::vector<char*> arg_ptrs;
  for (auto& a : args) arg_ptrs.push_back(a.data());
  arg_ptrs.push_back(nullptr);
  std::vector<std::string> env_strings = Environment(env);
  std::vector<char*> env_ptrs;
  for (auto& e : env_strings) env_ptrs.push_back(e.data());
  env_ptrs.push_back(nullptr);
  static const char kExecFailed[] = "ChildProcess: exec failed: ";
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    if (!log_path_.empty()) {
      const int fd = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
    }
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(exe.c_str(), arg_ptrs.data(), env_ptrs.data());
    [[maybe_unused]] ssize_t w = ::write(2, kExecFailed, sizeof kExecFailed - 1);
    w = ::write(2, exe.c_str(), exe.size());
    w = ::write(2, "\n", 1);
    ::_exit(127);
  }
}

ChildProcess::~ChildProcess() { Stop(SIGTERM, 5.0); }

void ChildProcess::Reap(bool block) {
  if (pid_ <= 0 || status_) return;
  int status = 0;
  if (::waitpid(pid_, &status, block ? 0 : WNOHANG) == pid_) status_ = status;
}

bool ChildProcess::Running() {
  Reap(false);
  return pid_ > 0 && !status_;
}

void ChildProcess::Signal(int sig) {
  if (Running()) ::kill(pid_, sig);
}

std::optional<int> ChildProcess::Wait(double timeout_s) {
  WaitUntil([&] { return !Running(); }, timeout_s);
  return status_;
}

int ChildProcess::Stop(int sig, double grace_s) {
  if (pid_ <= 0) return -1;
  if (Running()) {
    ::kill(pid_, sig);
    if (!Wait(grace_s)) {
      ::kill(pid_, SIGKILL);
      Reap(true);
      killed_ = true;
    }
  }
  return status_.value_or(-1);
}

void ChildProcess::Kill() {
  if (!Running()) return;
  ::kill(pid_, SIGKILL);
  Reap(true);
}

std::string ChildProcess::Log() const {
  if (log_path_.empty()) return "";
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int ExitCode(const std::optional<int>& wait_status) {
  if (!wait_status) return -1;
  if (WIFEXITED(*wait_status)) return WEXITSTATUS(*wait_status);
  if (WIFSIGNALED(*wait_status)) return 128 + WTERMSIG(*wait_status);
  return -1;
}

}  // namespace verge::testing
