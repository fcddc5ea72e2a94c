// vergence_component: the learned, time-constrained vergence task as a
// process.
//
//  - Loads the Q-table and the performance profiles (or trains first on the
//    in-process rig and evaluates, when asked), publishes every profile
//    (reliable, transient-local, keep-last 1 per key) and republishes the
//    serving one when online learning changes it (at a bounded rate).
//  - Reads the grants on verge/cycle_grant; GrantTracker keeps delivery
//    idempotent (a repeated or older revision is ignored, another task's
//    grants too). Grants are executed one after the other on the loop thread
//    with BudgetExecutor: the length-k policy for a grant of k <= K cycles;
//    for k > K the length-K policy and the rest returned in the outcome (or,
//    with online learning, spent exploring). A later revision shortens the
//    grant under way (SetBudget: the short-cut behaviour); 0 revokes it.
//  - Serves only its scheduler (docs/COMPONENTS.md, "Whose grants are
//    served"): grants from the DDS participant named `grants.
//    scheduler_participant` that matched first (GrantSourcePin), revisions
//    only from the writer of the grant's first revision (GrantTracker), and
//    grants within `grants:` limits (CheckGrantLimits: the period, the length
//    in time, the start ahead, the queue). A refused new grant from the
//    scheduler gets an outcome with no cycle executed and the reason;
//    everything refused is logged with the reason and counted.
//  - Publishes exactly one TaskOutcome per grant and one VergenceTelemetry per
//    cycle (executed, dropped or invalid).
//  - The hardware: CiA 402 axis clients (pan, tilt, vergence) on the
//    configured CAN transport and a StereoCamera: the StereoFrame topic or
//    real cameras (cv::VideoCapture).
#pragma once

#include <atomic>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/stall_watch.h"
#include "can/axis_config.h"
#include "can/canopen_master.h"
#include "head/head_axis.h"
#include "common/event_loop.h"
#include "common/realtime.h"
#include "dds/dds_choice.h"
#include "dds/clock_skew.h"
#include "dds/endpoint.h"
#include "dds/grant_tracker.h"
#include "learning/learned_policy.h"
#include "learning/qtable_file.h"
#include "profiles/performance_profile.h"
#include "profiles/trial_record.h"
#include "vergence/executor.h"
#include "cameras/video_camera.h"
#include "vergence_component/dds_camera.h"
#include "common/clock_map.h"
#include "common/signals.h"
#include "vision/stereo_match.h"
#include "vergence_component/train.h"

namespace verge::component {


struct OnlineLearningConfig {
  bool enabled = false;
  double min_alpha = 0.05;
  std::string checkpoint;  // Q-table checkpoints (atomic); "" = <qtable>.online.yaml
  int checkpoint_every = 50;
  int window = 2000;
  int min_trials = 30;
  double republish_min_interval_s = 10.0;  // wall seconds
};

// Which grants are served (key `grants:`; docs/COMPONENTS.md).
struct GrantsConfig {
  std::string scheduler_participant = "scheduler";  // DDS participant name of the scheduler
  double period_tolerance = 0.05;   // relative, against executor.tick_period_s / time_scale
  double max_duration_s = 120.0;    // wall seconds: cycles x period_s
  double max_start_ahead_s = 60.0;  // wall seconds a grant may start after its receipt
  int max_pending = 16;             // grants waiting, not under way
};

struct VergenceConfig {
  std::string task = "vergence";
  std::string bus = "udp:127.0.0.1:29001:29000";
  double time_scale = 1.0;
  dds::DdsChoice dds;  // domain and QoS profile (dds/dds_choice.h: flag, environment, file, default)
  std::vector<std::string> axes;
  double boot_wait_s = 15.0;  // wall seconds to wait for the drives to appear on the bus
  double sync_period_s = 0.05;
  std::string qtable, profiles;
  // The stereo matcher served (key `matcher`: fixed | dense); the Q-table
  // must have been learned with it, and --train learns with it.
  MatcherKind matcher = MatcherKind::kDense;
  TrainConfig train;
  std::string camera_source = "dds";  // dds | video
  double sync_tolerance_s = 0.005;
  double clock_skew_tolerance_s = dds::kDefaultClockSkewToleranceS;  // peers' stamps (grants, frames); 0: off
  VideoCameraConfig video;
  ExecutorConfig executor;
  OnlineLearningConfig online;
  GrantsConfig grants;
  // Field runs: SCHED_FIFO for every thread and locked memory (docs/COMPONENTS.md).
  RealtimeConfig realtime;
  int opencv_threads = 1;  // cv::setNumThreads: the match works on small strips, one thread is fastest
  std::string log_level;
};

VergenceConfig LoadVergenceConfig(const std::string& path);
void ValidateVergenceConfig(const VergenceConfig& c, const std::string& where);


// Counters, for logs and tests.
struct VergenceStats {
  uint64_t grants_started = 0, grants_ignored = 0, revisions = 0, outcomes = 0, telemetry = 0;
  // Refused: not from the pinned scheduler participant, a revision from
  // another writer, or beyond the `grants:` limits.
  uint64_t grants_rejected = 0;
  uint64_t profile_publications = 0, checkpoints = 0;
};

class VergenceApp {
 public:
  explicit VergenceApp(VergenceConfig config);
  ~VergenceApp();
  // Serves grants until SIGINT/SIGTERM (or Stop()); returns the exit status.
  int Run();
  void Stop();
  const VergenceStats& stats() const { return stats_; }

 private:
  struct Pending {
    dds::msg::CycleGrant grant;
    int total = 0;          // the latest total of cycles (revisions change it)
    uint32_t revision = 0;  // the latest applied revision
    double received_unix_s = 0;
  };
  void LoadOrTrain();
  void BootAxes();
  void PublishProfiles();
  void PublishConditionalProfile(const MatchResult& latest);
  void OnGrant(const dds::msg::CycleGrant& grant, const dds::SampleMeta& meta);  // DDS thread
  void RejectGrant(const dds::msg::CycleGrant& grant, const std::string& why);   // any thread: logged, counted
  bool RefusedByLimits(const dds::msg::CycleGrant& grant, bool revision, double received);  // loop
  void ApplyDecision(const dds::msg::CycleGrant& grant, dds::GrantTracker::Result r, double received);  // loop
  struct GrantTiming;
  void Execute(Pending pending);
  void RepublishLearnedProfiles();
  void Shutdown();
  ExecutorConfig ExecutorConfigFor(double period_s) const;
  // "" when the vergence drive is usable (recovered from a fault if it was
  // in one); else why not, for the outcome of a grant that could not run.
  std::string RecoverDrive(const dds::msg::CycleGrant& grant);
  std::string FailureOf(const BudgetOutcome& out, const std::string& drive_problem) const;
  void LogGrantTiming(const dds::msg::CycleGrant& grant, const BudgetOutcome& out, const GrantTiming& timing) const;
  void PublishOutcome(const Pending& p, int executed, int dropped, int returned, const BudgetOutcome* out,
                      const std::string& failure);
  void PublishTelemetry(const Pending& p, const CycleRecord& rec);
  void LearnOnline(int budget, const BudgetOutcome& out);
  int RunBudgetFor(int total) const;  // cycles the executor runs for a grant of `total`

  VergenceConfig config_;
  std::unique_ptr<EventLoop> loop_;
  std::optional<ClockMap> clock_;
  std::atomic<bool> stop_{false};
  // Learned state.
  std::unique_ptr<LearnerState> learner_;
  std::vector<PerformanceProfile> profiles_;
  std::string last_condition_;  // state of the latest valid frame ("pbin=..,nb=..")
  int max_k_ = 5;
  std::unique_ptr<Explorer> explorer_;
  std::deque<TrialRecord> recent_;
  int grants_since_checkpoint_ = 0;
  double last_republish_unix_s_ = 0;
  std::unique_ptr<StallWatch> stall_watch_;  // from the first profile publication on
  bool profiles_dirty_ = false;
  FovealMatcher matcher_;
  // Hardware.
  std::unique_ptr<can::CanBus> bus_;
  std::unique_ptr<can::CanOpenMaster> master_;
  // The axes as HeadAxis only (head/head_axis.h): the CiA 402 client behind
  // them is made in BootAxes and never reached past this interface.
  std::vector<std::unique_ptr<HeadAxis>> axes_;
  HeadAxis* vergence_ = nullptr;
  HeadAxis* pan_ = nullptr;
  HeadAxis* tilt_ = nullptr;
  double head_still_since_s_ = 0;
  std::unique_ptr<dds::ClockSkewMonitor> skew_;  // peers' timestamps; outlives camera_, which points to it
  // DDS (created after the hardware, deleted before it).
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<PushedStereoCamera> camera_;
  std::unique_ptr<dds::Writer<dds::msg::PerformanceProfile>> profile_writer_;
  std::unique_ptr<dds::Writer<dds::msg::TaskOutcome>> outcome_writer_;
  std::unique_ptr<dds::Writer<dds::msg::VergenceTelemetry>> telemetry_writer_;
  dds::GrantTracker tracker_;
  dds::GrantSourcePin pin_;
  dds::GrantLimits limits_;
  std::atomic<uint64_t> rejected_{0};  // grants refused (stats_.grants_rejected on the loop thread)
  std::unique_ptr<dds::Reader<dds::msg::CycleGrant>> grant_reader_;
  // Loop-thread state of the grants.
  std::deque<Pending> queue_;
  std::optional<Pending> current_;
  BudgetExecutor* current_executor_ = nullptr;
  VergenceStats stats_;
};

}  // namespace verge::component
