// A one-line progress display on stderr: count, rate, time left. Redrawn in
// place on a terminal, printed every 10 % otherwise (logs stay readable).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace verge::cli {

class Progress {
 public:
  Progress(std::string what, std::string unit) : what_(std::move(what)), unit_(std::move(unit)), tty_(::isatty(2)) {}
  void Update(int64_t done, int64_t total) {
    const auto now = std::chrono::steady_clock::now();
    const double el = std::chrono::duration<double>(now - start_).count();
    const bool last = done >= total;
    if (tty_) {
      if (!last && std::chrono::duration<double>(now - last_draw_).count() < 0.25) return;
    } else {
      const int64_t step = std::max<int64_t>(1, total / 10);
      if (!last && done % step != 0) return;
    }
    last_draw_ = now;
    const double rate = el > 0 ? done / el : 0.0;
    const double left = rate > 0 ? (total - done) / rate : 0.0;
    std::fprintf(stderr, "%s[%s] %lld/%lld %s  %.1f %s/s  %.0f s left   %s", tty_ ? "\r" : "", what_.c_str(),
                 static_cast<long long>(done), static_cast<long long>(total), unit_.c_str(), rate, unit_.c_str(), left,
                 (tty_ && !last) ? "" : "\n");
    std::fflush(stderr);
  }
  double elapsed_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::string what_, unit_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace verge::cli
