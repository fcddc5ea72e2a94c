// Validation of every incoming DDS sample ("bad input"). Each
// Validate() returns "" for a sample that may travel inward, or a reason that
// names the field and what is wrong with it, e.g.
//   "budgets[3].success_rate: NaN"
//   "start_unix_s: 2.10 s in the past, more than one period (0.70 s)"
// Generated deserialisers do not enforce IDL bounds, so the bounds are checked
// here again. Nothing here throws.
#pragma once

#include <functional>
#include <set>
#include <string>

#include "dds/topics.h"

namespace verge::dds {

// Largest number of cycles one grant or request may name. The scheduler's
// largest frame is H = 1000 slots.
inline constexpr int kMaxCyclesPerGrant = 1000;
// Largest plausible |p| in pixels and columns: half a frame width and then some.
inline constexpr double kMaxAbsPPx = 1024.0;
inline constexpr int kMaxAbsColumn = 1024;
inline constexpr double kMaxPeriodS = 60.0;
inline constexpr double kMaxCycleDurationS = 3600.0;

struct ValidationContext {
  double now_unix_s = 0.0;        // 0: UnixTimeNow() when Validate runs
  double max_clock_skew_s = 5.0;  // timestamps may lie this far in the future
  int max_k = static_cast<int>(msg::kMaxBudgets);
  // Tasks a reader knows (e.g. the scheduler's configured tasks); null: any.
  const std::set<std::string>* known_tasks = nullptr;
  // Grants the reader issued (the scheduler, for outcomes); empty: any.
  std::function<bool(const msg::GrantId&)> is_known_grant;
};

std::string Validate(const msg::PerformanceProfile& profile, const ValidationContext& context);
std::string Validate(const msg::CycleRequest& request, const ValidationContext& context);
// Besides the fields: the first revision (0) of a grant must not start more
// than one period in the past nor after its deadline. Later revisions of a
// grant under way naturally start in the past; GrantTracker handles them.
std::string Validate(const msg::CycleGrant& grant, const ValidationContext& context);
std::string Validate(const msg::TaskOutcome& outcome, const ValidationContext& context);
std::string Validate(const msg::StereoFrame& frame, const ValidationContext& context);
std::string Validate(const msg::VergenceTelemetry& telemetry, const ValidationContext& context);

// Field checks the validators share; each returns "" or "<field>: <problem>".
std::string CheckName(const std::string& field, const std::string& value, bool allow_empty);
std::string CheckFinite(const std::string& field, double value);
std::string CheckRange(const std::string& field, double value, double low, double high);

}  // namespace verge::dds
