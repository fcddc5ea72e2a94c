// The real component processes as the multi-process tests and the tools
// (tools/soak, tools/latency) run them: the learned files they serve, a
// vergence_component configuration, and a participant in the scheduler's
// role. Needs verge_dds.
#pragma once

#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "common/clock.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"
#include "support/child_process.h"
#include "support/paths.h"
#include "support/wait.h"

namespace verge::testing {

// The Q-table and profiles the multi-process tests serve: in ctest the fixture
// `components_learn` trains them once (tests/components/CMakeLists.txt, the
// same command); a run outside ctest trains them here into `learned_dir`,
// bounded by `timeout_s`, with the log in `log_file`. True when both files are
// there afterwards.
inline bool EnsureLearnedFiles(const std::string& learned_dir, const std::string& log_file,
                               double timeout_s = 600.0) {
  namespace fs = std::filesystem;
  auto present = [&] { return fs::exists(learned_dir + "/profiles.yaml") && fs::exists(learned_dir + "/qtable.yaml"); };
  if (present()) return true;
  ChildProcess train({Bin("vergence_component"), "--train-only", "--train-trials", "400", "--eval-trials", "40",
                      "--train-out", learned_dir, "--task", "vergence"},
                     log_file);
  WaitUntil([&] { return !train.Running(); }, timeout_s);
  return present();
}

// Writes a vergence_component configuration to `path` (returned) that serves
// grants of `grant_period_s` wall seconds at `time_scale`: the component
// accepts only grants whose period is executor.tick_period_s / time_scale
// (grants.period_tolerance), so the tick is grant_period_s * time_scale.
// `axes_dir`: the folder of pan.yaml, tilt.yaml and vergence.yaml; `extra`:
// more top-level YAML (whole lines).
inline std::string ComponentConfig(const std::string& path, const std::string& axes_dir, double grant_period_s,
                                   double time_scale, const std::string& extra = "") {
  std::ofstream out(path);
  out << "axes: [" << axes_dir << "/pan.yaml, " << axes_dir << "/tilt.yaml, " << axes_dir << "/vergence.yaml]\n"
      << "executor:\n  tick_period_s: " << grant_period_s * time_scale << "\n"
      << extra;
  return path;
}

// The scheduler's side: grants out; profiles, outcomes and telemetry in.
// Its participant is named "scheduler", the name the component serves
// (grants.scheduler_participant).
class SchedulerPeer {
 public:
  explicit SchedulerPeer(int domain)
      : participant_(dds::ParticipantOptions{.domain_id = domain, .name = "scheduler"}),
        outcomes_(participant_, {.on_sample = [this](const dds::msg::TaskOutcome& o, const dds::SampleMeta&) {
                    std::lock_guard lock(mutex_);
                    outcomes_seen_.push_back(o);
                  }}),
        telemetry_(participant_, {.on_sample = [this](const dds::msg::VergenceTelemetry& t, const dds::SampleMeta&) {
                     std::lock_guard lock(mutex_);
                     telemetry_seen_.push_back(t);
                   }}),
        grants_(participant_) {}

  dds::Participant& participant() { return participant_; }
  dds::Writer<dds::msg::CycleGrant>& grants() { return grants_; }

  // A first revision starting now.
  static dds::msg::CycleGrant MakeGrant(const std::string& task, uint64_t seq, int cycles, double period_s = 0.7,
                                        uint64_t epoch = 7) {
    dds::msg::CycleGrant g;
    g.id(dds::MakeGrantId(epoch, seq));
    g.revision(0);
    g.task(task);
    g.cycles(static_cast<uint16_t>(cycles));
    const double now = UnixTimeNow();
    g.start_unix_s(now);
    g.period_s(period_s);
    g.deadline_unix_s(0.0);
    g.issued_at_unix_s(now);
    return g;
  }

  std::vector<dds::msg::TaskOutcome> outcomes() {
    std::lock_guard lock(mutex_);
    return outcomes_seen_;
  }
  std::vector<dds::msg::TaskOutcome> OutcomesOf(uint64_t seq, uint64_t epoch = 7) {
    std::vector<dds::msg::TaskOutcome> out;
    for (const auto& o : outcomes()) {
      if (o.grant_id().seq() == seq && o.grant_id().epoch() == epoch) out.push_back(o);
    }
    return out;
  }
  std::vector<dds::msg::VergenceTelemetry> TelemetryOf(uint64_t seq, uint64_t epoch = 7) {
    std::lock_guard lock(mutex_);
    std::vector<dds::msg::VergenceTelemetry> out;
    for (const auto& t : telemetry_seen_) {
      if (t.grant_id().seq() == seq && t.grant_id().epoch() == epoch) out.push_back(t);
    }
    return out;
  }
  size_t telemetry_count() {
    std::lock_guard lock(mutex_);
    return telemetry_seen_.size();
  }

 private:
  dds::Participant participant_;
  std::mutex mutex_;
  std::vector<dds::msg::TaskOutcome> outcomes_seen_;
  std::vector<dds::msg::VergenceTelemetry> telemetry_seen_;
  dds::Reader<dds::msg::TaskOutcome> outcomes_;
  dds::Reader<dds::msg::VergenceTelemetry> telemetry_;
  dds::Writer<dds::msg::CycleGrant> grants_;
};

}  // namespace verge::testing
