#include "sim/camera_timing.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace verge {
namespace {
uint64_t Mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace

CameraTiming::CameraTiming(CameraTimingConfig config) : config_(config) {
  if (!(config_.frame_period_s > 0)) throw std::invalid_argument("CameraTiming: frame_period_s must be positive");
  if (config_.pipeline_latency_s < 0 || config_.delivery_jitter_s < 0 || config_.exposure_s < 0)
    throw std::invalid_argument("CameraTiming: latency, jitter and exposure must be non-negative");
}

int64_t CameraTiming::FirstFrameStartingAtOrAfter(double t_s) const {
  // A small tolerance so that a time computed as exactly a frame start counts as that frame.
  return static_cast<int64_t>(std::ceil((t_s - config_.phase_s) / config_.frame_period_s - 1e-9));
}

double CameraTiming::ReadyS(int64_t frame) const {
  const uint64_t h = Mix(config_.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(frame));
  const double u = (h >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  return ExposureStartS(frame) + config_.pipeline_latency_s + u * config_.delivery_jitter_s;
}

std::vector<CycleSample> SimulateCycles(int n, const CameraTiming& camera, DriveModel& drive, double host_compute_s,
                                        uint64_t seed, double vergence_min_deg, double vergence_max_deg) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, std::size(kVergenceActionsDeg) - 1);
  std::vector<CycleSample> out;
  out.reserve(n);
  int64_t frame = camera.FirstFrameStartingAtOrAfter(0.0);
  const double mid = 0.5 * (vergence_min_deg + vergence_max_deg);
  drive.SetPosition(0.0, mid);
  for (int i = 0; i < n; ++i) {
    const double ready = camera.ReadyS(frame);
    const double t_cmd = ready + host_compute_s;
    double delta = kVergenceActionsDeg[pick(rng)];
    if (rng() & 1) delta = -delta;
    const double pos = drive.commanded_target();
    if (pos + delta > vergence_max_deg || pos + delta < vergence_min_deg) delta = -delta;
    drive.StartMove(t_cmd, pos + delta, 0, 0, 0);
    const int64_t next = camera.FirstFrameStartingAtOrAfter(drive.reached_at_s());
    CycleSample s;
    s.adjustment_deg = delta;
    s.duration_s = camera.ReadyS(next) - ready;
    s.motion_s = drive.last_motion_s();
    s.settle_s = drive.last_settle_s();
    s.slow_move = drive.last_move_slow();
    s.frame = frame;
    out.push_back(s);
    frame = next;
  }
  return out;
}

std::vector<CycleStats> SummariseCycles(const std::vector<CycleSample>& samples, double schedule_s) {
  std::vector<CycleStats> out;
  for (double a : kVergenceActionsDeg) {
    CycleStats st;
    st.adjustment_deg = a;
    double sum = 0;
    int over = 0;
    for (const auto& s : samples) {
      if (std::abs(std::abs(s.adjustment_deg) - a) > 1e-9) continue;
      if (st.count == 0) st.min_s = st.max_s = s.duration_s;
      st.min_s = std::min(st.min_s, s.duration_s);
      st.max_s = std::max(st.max_s, s.duration_s);
      sum += s.duration_s;
      over += s.duration_s > schedule_s;
      ++st.count;
    }
    if (st.count) {
      st.mean_s = sum / st.count;
      st.frac_over_schedule = double(over) / st.count;
    }
    out.push_back(st);
  }
  return out;
}

}  // namespace verge
