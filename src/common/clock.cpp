#include "common/clock.h"

#include <stdexcept>

namespace verge {

RealClock::RealClock(double time_scale) : time_scale_(time_scale), start_(std::chrono::steady_clock::now()) {
  if (!(time_scale > 0.0)) throw std::invalid_argument("RealClock: time_scale must be > 0");
}

double RealClock::Now() const {
  const auto dt = std::chrono::steady_clock::now() - start_;
  return std::chrono::duration<double>(dt).count() * time_scale_;
}

std::chrono::nanoseconds RealClock::ToWall(double clock_s) const {
  if (clock_s <= 0) return std::chrono::nanoseconds(0);
  return std::chrono::nanoseconds(static_cast<long long>(clock_s / time_scale_ * 1e9));
}

double UnixTimeNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace verge
