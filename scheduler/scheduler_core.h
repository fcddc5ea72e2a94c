// SchedulerCore: the scheduler without DDS. The scheduler process
// is a thin shell around it: it turns DDS samples and liveliness changes into
// the On*() calls below, calls OnTime() at next_frame_start_s() (and whenever
// it likes), and publishes what TakeGrants() returns. Experiments drive the
// same class on a virtual clock.
//
// Frames: frame n starts at first_frame_s + n * H * period_s and offers H
// cycle slots, slot s starting at frame start + s * period_s. At the start of
// a frame the configured policy allocates the slots among the live tasks that
// have a planning profile; grants run one after another in the policy's
// order. Mid-frame, a profile change, a request, a task joining, leaving or
// losing liveliness re-plans the rest of the frame: grants not yet started
// are re-issued (a new revision, 0 cycles = withdrawn), a running grant may
// only be shortened (a new revision with fewer cycles), new grants get a new
// sequence number. A grant id is (epoch, sequence); the epoch tells one
// scheduler run from the next.
//
// Planning profile of a task: its conditional profile (condition != "") if
// one younger than one frame was received and it belongs to the serving
// policy; else its overall profile flagged `serving` (or its only overall
// profile). Times passed to On*() are the scheduler's clock (seconds); the
// age of a conditional profile is measured from its receipt.
//
// Bad input (invalid profile, request or outcome) is rejected with a logged
// reason in the returned Verdict; nothing else changes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <compare>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "profiles/performance_profile.h"
#include "scheduler/allocation.h"
#include "scheduler/calibration.h"
#include "scheduler/utility.h"

namespace verge::sched {

struct SchedulerConfig {
  int horizon_slots = 20;      // H: cycle slots per frame
  double period_s = 0.7;       // one slot per perception-action cycle (paper section 3)
  double first_frame_s = 0.0;  // clock time of frame 0
  std::string policy = "exact";
  UtilityFunction utility;
  bool use_conditional_profiles = true;
  int max_k = 64;  // the largest budget accepted in a profile or a request
  double calibration_margin = 0.1;
  int calibration_min_outcomes = 30;
  // Real time: OnTime() runs a little after the frame start. A frame that
  // started less than this many slots ago is still planned from slot 0 (its
  // first grant then starts that much in the past). 0 on a virtual clock.
  double frame_start_tolerance_slots = 0.0;
  uint32_t epoch = 1;
  // Plan a task only while its grant reader is known to be matched
  // (SetGrantReader). The scheduler process sets it: a grant written before
  // the grant writer matched the task's reader is lost (the grant topic is
  // volatile). Off (every live task is planned) on a virtual clock. Not a
  // YAML key.
  bool require_grant_reader = false;
  // Clock seconds after a grant's end (its deadline) by which its outcome
  // must have arrived; a grant still without one then is a miss: counted in
  // its frame's deadline_misses and outcomes_missing, and in
  // outcomes_missing(). So is every grant without an outcome in a frame
  // reported because it is two frames old. Negative: off (virtual-clock
  // experiments). The scheduler process sets it from its outcome_grace_s
  // (wall seconds). Not a key of the `scheduler:` map.
  double outcome_grace_s = -1.0;
  // Reads the keys of a `scheduler:` map (all optional; unknown keys are
  // errors naming `where`): horizon_slots, period_s, policy, utility,
  // use_conditional_profiles, max_k, calibration_margin,
  // calibration_min_outcomes, frame_start_tolerance_slots.
  static SchedulerConfig FromYaml(const YAML::Node& node, const std::string& where);
  double frame_length_s() const { return horizon_slots * period_s; }
};

struct GrantId {
  uint32_t epoch = 0;
  uint64_t sequence = 0;
  auto operator<=>(const GrantId&) const = default;
};

struct CycleGrant {
  GrantId id;
  uint32_t revision = 0;  // 0 first; a later revision replaces the earlier one
  std::string task;
  uint64_t frame = 0;
  int cycles = 0;          // 0: withdrawn
  double start_s = 0.0;    // first cycle starts here
  double period_s = 0.0;   // cycle ticks
  double deadline_s = 0.0; // the last cycle ends by start_s + cycles * period_s
  double predicted_success = 0.0;  // r(cycles) of the planning profile
  std::string profile_condition;   // "" if planned with the overall profile
};

struct TaskRequest {
  std::string task;
  double weight = 1.0;
  std::optional<double> required_success;
  // Relative to the start of each frame: the grant must end by then.
  std::optional<double> deadline_after_frame_start_s;
  int max_k = -1;  // at most this many cycles (-1: the profile's K)
};

struct TaskOutcome {
  std::string task;
  GrantId grant;
  int cycles_executed = 0;  // <= the grant's cycles (cycles may be dropped)
  bool success = false;
  double final_p_cols = 0.0;  // the final best column (accuracy), if success
};

struct Verdict {
  bool accepted = true;
  std::string reason;  // why it was rejected
};

// One task's part in a frame.
struct TaskPlan {
  std::string task;
  double weight = 1.0;
  std::optional<double> required_success;
  int deadline_slot = -1;       // frame-relative; -1 none
  std::vector<double> utility;  // U(k) of the planning profile at its last plan
  std::vector<double> success;
  std::string condition;
  std::optional<GrantId> grant;
  int cycles = 0;
  std::string unmet_reason;  // "" if its requirement (if any) is met
  bool active = true;        // false once the task left or lost liveliness
  std::optional<double> realised;  // weighted, once its outcome arrived
};

struct FrameRecord {
  uint64_t frame = 0;
  double start_s = 0.0;
  std::string policy;
  int plans = 0;                    // 1 + re-plans
  std::vector<double> decision_us;  // wall-clock time of each plan
  std::vector<TaskPlan> tasks;
  double predicted_utility = 0.0;   // sum of w U(k) over tasks
  double realised_utility = 0.0;    // sum of w u(outcome); w U(0) for tasks without cycles
  int grants = 0;                   // tasks with cycles
  int outcomes = 0;
  int requirements = 0, requirements_met = 0;
  int deadline_misses = 0;          // deadlines missed as planned, and outcomes missing
  int outcomes_missing = 0;         // grants whose outcome did not arrive in time (config.outcome_grace_s)
  int shortened = 0;                // revisions that cut cycles
  bool complete() const { return outcomes >= grants; }
};

struct Rejection {
  double time_s = 0.0;
  std::string what;  // "profile", "request", "outcome"
  std::string task;
  std::string reason;
};

class SchedulerCore {
 public:
  // Throws InputError on an unknown policy or bad numbers in `config`.
  explicit SchedulerCore(SchedulerConfig config);
  ~SchedulerCore();

  Verdict OnProfile(const PerformanceProfile& profile, double now_s);  // also marks the task alive
  // As above, with the age of a conditional profile measured from
  // `published_s` (<= now_s; the scheduler process passes the sample's source
  // timestamp on its clock) instead of its receipt.
  Verdict OnProfile(const PerformanceProfile& profile, double now_s, double published_s);
  Verdict OnRequest(const TaskRequest& request, double now_s);
  Verdict OnOutcome(const TaskOutcome& outcome, double now_s);
  void OnTaskJoined(const std::string& task, double now_s);
  void OnTaskLeft(const std::string& task, double now_s);       // forgets its profiles
  void OnLivelinessLost(const std::string& task, double now_s); // keeps them for a return
  // Whether the task's grant reader is matched (config.require_grant_reader):
  // false withdraws its grants not started and cuts a running one, as a loss
  // of liveliness does, but leaves the task alive (its requests and outcomes
  // are still judged). Ignored for a task without a profile.
  void SetGrantReader(const std::string& task, bool matched, double now_s);
  // Starts every frame whose start has passed (plans the latest of them);
  // checks for missing outcomes first (CheckOutcomes).
  void OnTime(double now_s);
  // Marks every grant whose outcome is overdue at `now_s` (its end plus
  // config.outcome_grace_s) as missing (logged). Also called by OnTime.
  void CheckOutcomes(double now_s);
  int64_t outcomes_missing() const { return outcomes_missing_; }

  double next_frame_start_s() const;
  // Grants and revisions decided since the last call, in decision order.
  std::vector<CycleGrant> TakeGrants();
  // Called once per frame when all its outcomes arrived, or when it is two
  // frames old, or from Finish().
  void SetFrameSink(std::function<void(const FrameRecord&)> sink);
  void Finish();

  const SchedulerConfig& config() const { return cfg_; }
  const CalibrationTracker& calibration() const { return calibration_; }
  const std::vector<Rejection>& rejections() const { return rejections_; }  // the latest 256
  const FrameRecord* current_frame() const;
  // The profile the task would be planned with now; nullptr if none.
  const PerformanceProfile* PlanningProfile(const std::string& task, double now_s) const;
  // An outcome's final p (pixels, as TaskOutcome carries it) in the task's
  // columns: p_px / the column_px of its profile (8 px without one).
  double ColumnsOf(const std::string& task, double p_px, double now_s) const;
  std::vector<std::string> live_tasks() const;

 private:
  struct TaskState;
  struct GrantRecord;
  Verdict Reject(double now_s, const std::string& what, const std::string& task, const std::string& reason);
  const PerformanceProfile* PlanningProfileOf(const TaskState& ts, double now_s) const;
  bool Plannable(const TaskState& ts) const;
  // A live task's entry in one plan: its TaskPlan and the cycles of its
  // running grant already under way (-1: not running).
  struct PlanEntry {
    size_t plan;  // index into FrameRecord::tasks
    int elapsed;
  };
  void Plan(double now_s, const char* why);
  void WithdrawGone(FrameRecord& fr, int now_slot, double now_s);
  AllocationProblem BuildDemands(FrameRecord& fr, int now_slot, double now_s, std::vector<PlanEntry>& entries);
  void Reconcile(FrameRecord& fr, int now_slot, const Allocation& a, const std::vector<PlanEntry>& entries);
  void LogPlan(const FrameRecord& fr, const char* why, int now_slot, double decision_us) const;
  void Issue(GrantRecord& g);
  void Summarise(FrameRecord& fr);
  // Marks the frame's overdue grants missing; `aged`: every grant without an outcome.
  bool MarkMissing(FrameRecord& fr, double now_s, bool aged);
  void ReportFrames(bool force_all);
  FrameRecord* FindFrame(uint64_t frame);

  SchedulerConfig cfg_;
  std::unique_ptr<AllocationPolicy> policy_;
  CalibrationTracker calibration_;
  std::map<std::string, std::unique_ptr<TaskState>> tasks_;
  std::map<GrantId, std::unique_ptr<GrantRecord>> grants_;
  std::deque<FrameRecord> frames_;  // unreported frames, oldest first; back() is current
  bool started_ = false;
  uint64_t next_sequence_ = 1;
  std::vector<CycleGrant> outbox_;
  std::vector<Rejection> rejections_;
  std::function<void(const FrameRecord&)> sink_;
  double latest_now_s_ = -1e300;  // the latest time CheckOutcomes saw
  int64_t outcomes_missing_ = 0;
};

}  // namespace verge::sched
