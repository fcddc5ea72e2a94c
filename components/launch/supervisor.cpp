#include "supervisor.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <dirent.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <map>
#include <stdexcept>

#include "common/signals.h"
#include "common/log.h"

extern char** environ;

namespace verge::launch {
namespace {

constexpr size_t kMaxLineBytes = 64 * 1024;   // a longer "line" is printed in pieces
constexpr double kStreamGraceS = 1.0;          // output of escaped descendants after the last exit
constexpr int kPollMs = 50;

double MonotonicNow() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void WriteAll(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;  // our own output is gone (closed pipe): nothing sensible to do
    }
    done += static_cast<size_t>(n);
  }
}

std::string DescribeStatus(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  return "ended (wait status " + std::to_string(status) + ")";
}

void CloseStream(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Descendants that escaped their process group (setsid) and were reparented
// to us as the subreaper: SIGKILL, so that nothing outlives the launch.
void KillOrphans() {
  const pid_t self = ::getpid();
  DIR* proc = ::opendir("/proc");
  if (!proc) return;
  int killed = 0;
  for (dirent* entry; (entry = ::readdir(proc)) != nullptr;) {
    const pid_t pid = static_cast<pid_t>(std::atoi(entry->d_name));
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::string(entry->d_name) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto close = line.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 1));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == self && state != 'Z') {
      ::kill(pid, SIGKILL);
      ++killed;
    }
  }
  ::closedir(proc);
  if (killed > 0) log::Get("launch")->warn("killed {} leftover descendant process(es)", killed);
  for (int i = 0; i < 200 && killed > 0; ++i) {  // at most 2 s
    const pid_t reaped = ::waitpid(-1, nullptr, WNOHANG);
    if (reaped < 0) break;  // no children left
    if (reaped > 0) {
      --killed;
    } else {
      ::usleep(10000);
    }
  }
}

}  // namespace

Supervisor::Supervisor(LaunchConfig config, SupervisorOptions options)
    : config_(std::move(config)), options_(options) {
  size_t width = 0;
  for (const auto& p : config_.processes) width = std::max(width, p.name.size());
  static const char* kColors[] = {"\033[36m", "\033[33m", "\033[32m", "\033[35m", "\033[34m", "\033[31m"};
  children_.resize(config_.processes.size());
  for (size_t i = 0; i < children_.size(); ++i) {
    Child& c = children_[i];
    c.config = &config_.processes[i];
    c.err.to_stderr = true;
    std::string name = c.config->name;
    name.resize(width, ' ');
    c.label = options_.color ? std::string(kColors[i % 6]) + name + " |\033[0m " : name + " | ";
  }
}

Supervisor::~Supervisor() {
  for (auto& c : children_) {
    if (c.pid > 0) {
      ::kill(-c.pid, SIGKILL);
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, nullptr, 0);
    }
    CloseStream(c.out.fd);
    CloseStream(c.err.fd);
  }
}

void Supervisor::Start(Child& child, double now_s) {
  auto logger = log::Get("launch");
  // Output still buffered from a previous run of this process.
  if (child.out.fd >= 0) Drain(child, child.out, true);
  if (child.err.fd >= 0) Drain(child, child.err, true);

  const ProcessConfig& p = *child.config;
  std::vector<std::string> args{p.command};
  args.insert(args.end(), p.args.begin(), p.args.end());
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string entry(*e);
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  for (const auto& [k, v] : p.environment) env[k] = v;
  std::vector<std::string> env_strings;
  for (const auto& [k, v] : env) env_strings.push_back(k + "=" + v);
  std::vector<char*> argv, envp;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + ::strerror(errno));
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    throw std::runtime_error(std::string("pipe: ") + ::strerror(errno));
  }
  const pid_t launcher = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + ::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls from here to execve. The
    // launcher's handlers first: they would write to its signal pipe.
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGCHLD}) ::signal(sig, SIG_DFL);
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != launcher) ::_exit(127);  // the launcher died before prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    if (!p.working_dir.empty() && ::chdir(p.working_dir.c_str()) != 0) {
      const char msg[] = "verge_launch: cannot change to the working folder\n";
      (void)!::write(2, msg, sizeof msg - 1);
      ::_exit(127);
    }
    ::execve(argv[0], argv.data(), envp.data());
    const char msg[] = "verge_launch: cannot execute the command\n";
    (void)!::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: no race with a signal sent before the child ran
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  for (int fd : {out_pipe[0], err_pipe[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  child.out.fd = out_pipe[0];
  child.err.fd = err_pipe[0];
  child.pid = pid;
  child.signalled_by_us = false;
  logger->info("started process={} pid={} restarts={} command={}", p.name, pid, child.restarts, p.command);
  (void)now_s;
}

void Supervisor::Drain(Child& child, Stream& stream, bool at_eof) {
  char buffer[8192];
  for (int round = 0; round < 1024 && stream.fd >= 0; ++round) {
    const ssize_t n = ::read(stream.fd, buffer, sizeof buffer);
    if (n > 0) {
      stream.partial.append(buffer, static_cast<size_t>(n));
      size_t start = 0;
      for (size_t nl; (nl = stream.partial.find('\n', start)) != std::string::npos; start = nl + 1) {
        EmitLine(child, stream, stream.partial.substr(start, nl - start));
      }
      stream.partial.erase(0, start);
      while (stream.partial.size() >= kMaxLineBytes) {
        EmitLine(child, stream, stream.partial.substr(0, kMaxLineBytes));
        stream.partial.erase(0, kMaxLineBytes);
      }
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && !at_eof) return;
    // EOF, an error, or a forced close: flush what is left.
    if (!stream.partial.empty()) EmitLine(child, stream, stream.partial);
    stream.partial.clear();
    CloseStream(stream.fd);
    return;
  }
  if (at_eof) {
    if (!stream.partial.empty()) EmitLine(child, stream, stream.partial);
    stream.partial.clear();
    CloseStream(stream.fd);
  }
}

void Supervisor::EmitLine(const Child& child, const Stream& stream, const std::string& line) {
  const int fd = stream.to_stderr ? 2 : 1;
  if (!options_.prefix_output) {
    WriteAll(fd, line + "\n");
    return;
  }
  WriteAll(fd, child.label + line + "\n");
}

void Supervisor::OnExit(Child& child, int status, double now_s) {
  auto logger = log::Get("launch");
  const ProcessConfig& p = *child.config;
  // Whatever the process wrote before it ended comes before the news of its end.
  if (child.out.fd >= 0) Drain(child, child.out, false);
  if (child.err.fd >= 0) Drain(child, child.err, false);
  // What is left of its process group goes with it.
  ::kill(-child.pid, SIGKILL);
  const pid_t pid = child.pid;
  child.pid = -1;
  const bool clean_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string what = DescribeStatus(status);

  if (stopping_) {
    child.ended_for_good = true;
    // Asked to stop: any way of ending counts as clean, except being killed
    // after the timeout (counted in killed_after_timeout_).
    logger->info("stopped process={} pid={} how='{}'", p.name, pid, what);
    return;
  }
  const bool wants_restart = p.restart.policy == RestartPolicy::kAlways ||
                             (p.restart.policy == RestartPolicy::kOnFailure && !clean_exit);
  if (wants_restart && child.restarts < p.restart.max_restarts) {
    ++child.restarts;
    child.next_start_s = now_s + p.restart.delay_s;
    logger->warn("process={} pid={} {}; restarting in {}s (restart {} of {})", p.name, pid, what,
                 p.restart.delay_s, child.restarts, p.restart.max_restarts);
    return;
  }
  child.ended_for_good = true;
  child.failed = !clean_exit;
  if (child.failed) {
    logger->error("process={} pid={} {}{}", p.name, pid, what,
                  wants_restart ? "; no restarts left (" + std::to_string(p.restart.max_restarts) + " used)" : "");
  } else {
    logger->info("process={} pid={} {}", p.name, pid, what);
  }
  if (p.required) BeginStop(SIGTERM, "required process " + p.name + " ended", now_s);
}

void Supervisor::BeginStop(int signal, const std::string& why, double now_s) {
  if (stopping_) return;
  stopping_ = true;
  stop_deadline_s_ = now_s + config_.stop_timeout_s;
  log::Get("launch")->info("stopping all processes reason='{}' signal={} timeout_s={}", why, signal,
                           config_.stop_timeout_s);
  for (auto& c : children_) {
    if (c.pid < 0) c.ended_for_good = true;  // not (re)started yet: never will be
  }
  SignalAll(signal);
}

void Supervisor::SignalAll(int signal) {
  for (auto& c : children_) {
    if (c.pid <= 0) continue;
    c.signalled_by_us = true;
    if (::kill(-c.pid, signal) != 0) ::kill(c.pid, signal);
  }
}

void Supervisor::ReapAll(double now_s) {
  for (int round = 0; round < 4096; ++round) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) return;
    for (auto& c : children_) {
      if (c.pid == pid) {
        OnExit(c, status, now_s);
        break;
      }
    }
    // Otherwise an orphaned descendant reparented to us (subreaper): reaped.
  }
}

bool Supervisor::AnyRunning() const {
  return std::any_of(children_.begin(), children_.end(), [](const Child& c) { return c.pid > 0; });
}

bool Supervisor::AnyStreamOpen() const {
  return std::any_of(children_.begin(), children_.end(),
                     [](const Child& c) { return c.out.fd >= 0 || c.err.fd >= 0; });
}

// Starts every process whose start time has come; stops the launch when its
// duration is over or nothing is left to run.
void Supervisor::StartDue(double now, double t0) {
  auto logger = log::Get("launch");
  for (auto& c : children_) {
    if (c.pid < 0 && !c.ended_for_good && now >= c.next_start_s) {
      try {
        Start(c, now);
      } catch (const std::exception& e) {
        logger->error("process={} cannot be started: {}", c.config->name, e.what());
        c.ended_for_good = true;
        c.failed = true;
        if (c.config->required) BeginStop(SIGTERM, "required process " + c.config->name + " cannot start", now);
      }
    }
  }
  if (config_.duration_s && now - t0 >= *config_.duration_s) {
    BeginStop(SIGTERM, "duration of " + std::to_string(*config_.duration_s) + " s elapsed", now);
  }
  if (std::all_of(children_.begin(), children_.end(), [](const Child& c) { return c.ended_for_good; })) {
    stopping_ = true;  // nothing left to run
  }
}

// SIGKILL to every process still running after the stop timeout.
void Supervisor::ForceStop() {
  auto logger = log::Get("launch");
  for (const auto& c : children_) {
    if (c.pid > 0) logger->warn("process={} pid={} did not stop within {} s: SIGKILL", c.config->name, c.pid,
                                config_.stop_timeout_s);
  }
  killed_after_timeout_ = AnyRunning();
  forced_ = true;
  SignalAll(SIGKILL);
}

// Once every process has ended: true when their output is read to the end
// (or, after kStreamGraceS, drained as far as it goes).
bool Supervisor::StreamsDone(double now, double& all_ended_at) {
  if (all_ended_at < 0) all_ended_at = now;
  if (!AnyStreamOpen()) return true;
  if (now - all_ended_at <= kStreamGraceS) return false;
  for (auto& c : children_) {  // a descendant escaped its group and holds a pipe
    if (c.out.fd >= 0) Drain(c, c.out, true);
    if (c.err.fd >= 0) Drain(c, c.err, true);
  }
  return true;
}

// One poll of the signal pipe and every process' output (kPollMs at most).
void Supervisor::PollOnce() {
  std::vector<pollfd> fds{{signal_fd_, POLLIN, 0}};
  std::vector<std::pair<Child*, Stream*>> owners{{nullptr, nullptr}};
  for (auto& c : children_) {
    for (Stream* s : {&c.out, &c.err}) {
      if (s->fd >= 0) {
        fds.push_back({s->fd, POLLIN, 0});
        owners.push_back({&c, s});
      }
    }
  }
  const int ready = ::poll(fds.data(), fds.size(), kPollMs);
  if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + ::strerror(errno));
  if (ready <= 0) return;
  for (size_t i = 1; i < fds.size(); ++i) {
    if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) Drain(*owners[i].first, *owners[i].second, false);
  }
  if (fds[0].revents & POLLIN) HandleSignals();
}

void Supervisor::HandleSignals() {
  for (int sig = signals::Take(); sig != 0; sig = signals::Take()) {
    const double t = MonotonicNow();
    if (sig == SIGCHLD) {
      ReapAll(t);
    } else if (!stopping_) {
      BeginStop(sig == SIGHUP ? SIGTERM : sig, std::string("received ") + ::strsignal(sig), t);
    } else if (!forced_ && AnyRunning()) {
      log::Get("launch")->warn("second {} while stopping: SIGKILL to every process", ::strsignal(sig));
      forced_ = true;
      killed_after_timeout_ = true;
      SignalAll(SIGKILL);
    }
  }
  ReapAll(MonotonicNow());  // SIGCHLDs coalesce; never miss an exit
}

int Supervisor::Run() {
  auto logger = log::Get("launch");
  // Signals through the process' self-pipe (common/signals.h), whichever
  // thread takes them.
  signals::Install({SIGINT, SIGTERM, SIGHUP, SIGCHLD});
  ::signal(SIGPIPE, SIG_IGN);
  signal_fd_ = signals::ReadFd();
  // Descendants that a process leaves behind (a daemonising script) become
  // ours, so that they are reaped and cannot outlive the launch unseen.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);

  const double t0 = MonotonicNow();
  for (auto& c : children_) c.next_start_s = t0 + c.config->start_delay_s;
  logger->info("launch name={} file={} processes={}", config_.name, config_.path, children_.size());

  double all_ended_at = -1;
  for (;;) {
    const double now = MonotonicNow();
    if (!stopping_) StartDue(now, t0);
    if (stopping_ && AnyRunning() && now >= stop_deadline_s_ && !forced_) ForceStop();
    if (stopping_ && !AnyRunning() && StreamsDone(now, all_ended_at)) break;
    PollOnce();
  }

  KillOrphans();
  // Reap what is left (orphans reparented to us), bounded.
  for (int i = 0; i < 100; ++i) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) break;
  }
  signal_fd_ = -1;  // the process' signal pipe: not ours to close

  const bool failed = killed_after_timeout_ ||
                      std::any_of(children_.begin(), children_.end(), [](const Child& c) { return c.failed; });
  if (failed) {
    std::string names;
    for (const auto& c : children_) {
      if (c.failed) names += (names.empty() ? "" : ",") + c.config->name;
    }
    logger->error("launch name={} failed processes='{}' killed_after_timeout={}", config_.name, names,
                  killed_after_timeout_);
  } else {
    logger->info("launch name={} ended cleanly", config_.name);
  }
  return failed ? 1 : 0;
}

}  // namespace verge::launch
