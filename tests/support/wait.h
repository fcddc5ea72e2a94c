// The tests' one bounded wait: poll a condition until it holds or the time is up.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace verge::testing {

// Polls `done` every `poll_ms` until it holds or `timeout_s` passed; true
// when it held. `done` is asked once more at the end, so a zero timeout is
// one check. A `done` that reads a whole log file may poll more slowly.
inline bool WaitUntil(const std::function<bool()>& done, double timeout_s, int poll_ms = 5) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
  }
  return done();
}

}  // namespace verge::testing
