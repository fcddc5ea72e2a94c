#include "common/signals.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "common/event_loop.h"

namespace verge {
namespace signals {
namespace {

int g_pipe[2] = {-1, -1};
std::atomic<int> g_stop_signal{0};
std::mutex g_install_mutex;

void Handler(int signo) {
  const int saved = errno;
  if (signo == SIGINT || signo == SIGTERM || signo == SIGHUP) {
    int expected = 0;
    g_stop_signal.compare_exchange_strong(expected, signo);
  }
  const unsigned char byte = static_cast<unsigned char>(signo);
  // Non-blocking: with the pipe full (thousands pending) the signal is
  // dropped, the stop flag above still holds.
  [[maybe_unused]] const ssize_t n = ::write(g_pipe[1], &byte, 1);
  errno = saved;
}

std::runtime_error SysError(const std::string& what) {
  return std::runtime_error("signals: " + what + ": " + std::strerror(errno));
}

}  // namespace

void Install(std::initializer_list<int> signos) {
  std::lock_guard lock(g_install_mutex);
  if (g_pipe[0] < 0) {
    if (::pipe2(g_pipe, O_NONBLOCK | O_CLOEXEC) != 0) throw SysError("pipe2");
  }
  for (int signo : signos) {
    struct sigaction sa {};
    sa.sa_handler = Handler;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    if (::sigaction(signo, &sa, nullptr) != 0) throw SysError("sigaction(" + std::to_string(signo) + ")");
  }
  // A mask inherited from the parent (or set by an older start-up) would
  // keep the signals from this thread and its children: unblock them.
  sigset_t set;
  sigemptyset(&set);
  for (int signo : signos) sigaddset(&set, signo);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

int ReadFd() { return g_pipe[0]; }

int Take() {
  if (g_pipe[0] < 0) return 0;
  unsigned char byte = 0;
  const ssize_t n = ::read(g_pipe[0], &byte, 1);
  return n == 1 ? static_cast<int>(byte) : 0;
}

bool StopRequested() { return g_stop_signal.load() != 0; }
int StopSignal() { return g_stop_signal.load(); }

void ResetForTest() {
  while (Take() != 0) {
  }
  g_stop_signal = 0;
}

}  // namespace signals

SignalWatch::SignalWatch(EventLoop& loop, std::function<void(int)> on_signal)
    : loop_(loop), on_signal_(std::move(on_signal)) {
  if (signals::ReadFd() < 0) throw std::logic_error("SignalWatch: signals::Install() has not run");
  loop_.WatchFd(signals::ReadFd(), [this] {
    for (int i = 0; i < 16; ++i) {
      const int signo = signals::Take();
      if (signo == 0) break;
      on_signal_(signo);
    }
  });
  // A signal that came before this watch existed is in the pipe: the loop
  // sees the fd readable on its next turn.
}

SignalWatch::~SignalWatch() { loop_.UnwatchFd(signals::ReadFd()); }

SignalThread::SignalThread(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
  if (signals::ReadFd() < 0) throw std::logic_error("SignalThread: signals::Install() has not run");
  if (::pipe2(wake_, O_CLOEXEC) != 0) throw signals::SysError("pipe2");
  thread_ = std::thread([this] {
    for (;;) {
      pollfd fds[2] = {{signals::ReadFd(), POLLIN, 0}, {wake_[0], POLLIN, 0}};
      if (::poll(fds, 2, -1) < 0) {
        if (errno == EINTR) continue;
        return;
      }
      if (fds[1].revents != 0) return;
      for (int signo = signals::Take(); signo != 0; signo = signals::Take()) on_signal_(signo);
    }
  });
}

SignalThread::~SignalThread() {
  const unsigned char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_[1], &byte, 1);
  thread_.join();
  ::close(wake_[0]);
  ::close(wake_[1]);
}

}  // namespace verge
