// SIGINT/SIGTERM -> stop(), for the DDS processes (scheduler, anytime_task).
//
// StopSignals blocks SIGINT and SIGTERM in the calling thread before any
// other thread exists (so Fast DDS threads inherit the mask and never take
// them), and a thread of its own waits for them with sigwait() and calls the
// callback: nothing runs in signal-handler context. Construct it first in
// main(); its destructor ends the waiting thread.
#pragma once

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <functional>
#include <thread>

namespace verge::process {

class StopSignals {
 public:
  explicit StopSignals(std::function<void(int signal)> on_stop) : on_stop_(std::move(on_stop)) {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGUSR2);  // our own wake-up at destruction
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    thread_ = std::thread([this] {
      for (;;) {
        int signal = 0;
        if (sigwait(&set_, &signal) != 0) continue;
        if (done_.load()) return;
        if (signal == SIGUSR2) continue;
        received_ = signal;
        if (on_stop_) on_stop_(signal);
      }
    });
  }
  ~StopSignals() {
    done_ = true;
    pthread_kill(thread_.native_handle(), SIGUSR2);
    thread_.join();
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal that asked for the stop; 0 if none.
  int received() const { return received_.load(); }

 private:
  std::function<void(int)> on_stop_;
  sigset_t set_;
  std::atomic<bool> done_{false};
  std::atomic<int> received_{0};
  std::thread thread_;
};

}  // namespace verge::process
