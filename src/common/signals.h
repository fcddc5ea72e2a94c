// Process signals for every executable: SIGINT, SIGTERM, SIGHUP and SIGUSR1
// reach the program's own loop whichever thread the kernel delivers them to.
//
//   int main(int argc, char** argv) {
//     verge::signals::Install();             // first thing: before any library starts a thread
//     ...
//     verge::SignalWatch watch(loop, [&](int signo) { ... });   // on the loop thread
//     // or, without an event loop:
//     verge::SignalThread thread([&](int signo) { process.Stop(); });
//   }
//
// Why a handler and not a blocked mask: a process-directed signal goes to any
// thread that does not block it, and libraries start threads before main (a
// static initialiser: OpenBLAS's worker threads start in its library
// constructor with an empty mask). Blocking in main cannot cover those, and
// the default action would kill the process there. A sigaction handler runs
// in whichever thread receives the signal; it only records the number and
// writes one byte to a self-pipe (write(2) is async-signal-safe), and the
// loop or the signal thread reads the pipe and does the work. Nothing runs in
// handler context but that.
//
// A signal that arrives before the consumer exists waits in the pipe, and
// StopRequested() tells long start-up steps (training, booting drives) to
// give up early.
#pragma once

#include <signal.h>

#include <functional>
#include <initializer_list>
#include <thread>

namespace verge {

class EventLoop;

namespace signals {

// Installs the handler for each of `signos` (SA_RESTART) and creates the
// pipe. Idempotent; throws std::runtime_error when sigaction or pipe fails.
void Install(std::initializer_list<int> signos = {SIGINT, SIGTERM, SIGHUP, SIGUSR1});
// The pipe's read end (non-blocking), or -1 before Install().
int ReadFd();
// The next pending signal from the pipe, 0 when none is pending. Reads only;
// call from the one consumer (SignalWatch or SignalThread).
int Take();
// A SIGINT, SIGTERM or SIGHUP arrived since Install(); which one (0: none).
bool StopRequested();
int StopSignal();
// For tests: forgets the stop request (the pipe is drained by Take()).
void ResetForTest();

}  // namespace signals

// Calls `on_signal(signo)` on the loop's thread for every signal received.
// signals::Install() must have run.
class SignalWatch {
 public:
  SignalWatch(EventLoop& loop, std::function<void(int)> on_signal);
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

 private:
  EventLoop& loop_;
  std::function<void(int)> on_signal_;
};

// Calls `on_signal(signo)` on a thread of its own for every signal received,
// for processes without an event loop. signals::Install() must have run.
class SignalThread {
 public:
  explicit SignalThread(std::function<void(int)> on_signal);
  ~SignalThread();
  SignalThread(const SignalThread&) = delete;
  SignalThread& operator=(const SignalThread&) = delete;

 private:
  std::function<void(int)> on_signal_;
  int wake_[2] = {-1, -1};  // the destructor's wake-up
  std::thread thread_;
};

}  // namespace verge
