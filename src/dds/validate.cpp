#include "dds/validate.h"

#include <cmath>

#include <fmt/format.h>

#include "common/clock.h"

namespace verge::dds {
namespace {

// Runs checks in order and keeps the first failure.
class Checker {
 public:
  explicit Checker(const ValidationContext& context)
      : context_(context), now_(context.now_unix_s > 0 ? context.now_unix_s : UnixTimeNow()) {}

  bool ok() const { return reason_.empty(); }
  const std::string& reason() const { return reason_; }
  double now() const { return now_; }

  Checker& Add(std::string reason) {
    if (reason_.empty() && !reason.empty()) reason_ = std::move(reason);
    return *this;
  }
  Checker& Fail(const std::string& field, const std::string& problem) { return Add(field + ": " + problem); }
  Checker& Name(const std::string& field, const std::string& value, bool allow_empty = false) {
    return Add(CheckName(field, value, allow_empty));
  }
  Checker& Finite(const std::string& field, double value) { return Add(CheckFinite(field, value)); }
  Checker& Range(const std::string& field, double value, double low, double high) {
    return Add(CheckRange(field, value, low, high));
  }
  // A timestamp: finite, after 2001 (any real clock), not in the future
  // beyond the allowed skew.
  Checker& Timestamp(const std::string& field, double value_unix_s) {
    Finite(field, value_unix_s);
    if (!ok()) return *this;
    if (value_unix_s < 1e9) return Fail(field, fmt::format("{} is not a Unix time", value_unix_s));
    if (value_unix_s > now_ + context_.max_clock_skew_s) {
      return Fail(field, fmt::format("{:.3f} s in the future", value_unix_s - now_));
    }
    return *this;
  }
  Checker& KnownTask(const std::string& field, const std::string& task) {
    if (ok() && context_.known_tasks && !context_.known_tasks->count(task)) {
      Fail(field, "unknown task '" + task + "'");
    }
    return *this;
  }
  Checker& Count(const std::string& field, int value, int max) {
    if (ok() && value > max) Fail(field, fmt::format("{} exceeds the maximum {}", value, max));
    return *this;
  }

 private:
  const ValidationContext& context_;
  double now_;
  std::string reason_;
};

bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == ':' || c == '=' || c == ',' || c == '/' || c == '+';
}

constexpr double kEps = 1e-9;

}  // namespace

std::string CheckName(const std::string& field, const std::string& value, bool allow_empty) {
  if (value.empty()) return allow_empty ? "" : field + ": empty";
  if (value.size() > msg::kMaxNameLength) {
    return fmt::format("{}: {} characters, more than {}", field, value.size(), msg::kMaxNameLength);
  }
  for (size_t i = 0; i < value.size(); ++i) {
    if (!IsNameChar(value[i])) {
      return fmt::format("{}: character {} (byte 0x{:02x}) is not allowed in a name", field, i,
                         static_cast<unsigned>(static_cast<unsigned char>(value[i])));
    }
  }
  return "";
}

std::string CheckFinite(const std::string& field, double value) {
  if (std::isnan(value)) return field + ": NaN";
  if (std::isinf(value)) return field + (value > 0 ? ": +inf" : ": -inf");
  return "";
}

std::string CheckRange(const std::string& field, double value, double low, double high) {
  if (auto finite = CheckFinite(field, value); !finite.empty()) return finite;
  if (value < low || value > high) return fmt::format("{}: {} outside [{}, {}]", field, value, low, high);
  return "";
}

std::string Validate(const msg::PerformanceProfile& profile, const ValidationContext& context) {
  Checker c(context);
  c.Name("task", profile.task().to_string())
      .KnownTask("task", profile.task().to_string())
      .Name("policy", profile.policy().to_string())
      .Name("condition", profile.condition().to_string(), /*allow_empty=*/true)
      .Timestamp("computed_at_unix_s", profile.computed_at_unix_s())
      .Range("column_px", profile.column_px(), 1e-3, kMaxAbsPPx);
  const auto& budgets = profile.budgets();
  if (c.ok() && budgets.empty()) c.Fail("budgets", "empty (a profile needs k = 1..K)");
  c.Count("budgets", static_cast<int>(budgets.size()), context.max_k);
  for (size_t i = 0; c.ok() && i < budgets.size(); ++i) {
    const auto& b = budgets[i];
    const std::string at = fmt::format("budgets[{}].", i);
    if (b.k() != i + 1) {
      c.Fail(at + "k", fmt::format("{}, expected {}", b.k(), i + 1));
      break;
    }
    c.Range(at + "success_rate", b.success_rate(), 0.0, 1.0)
        .Range(at + "success_ci_low", b.success_ci_low(), 0.0, 1.0)
        .Range(at + "success_ci_high", b.success_ci_high(), 0.0, 1.0);
    if (c.ok() && !(b.success_ci_low() <= b.success_rate() + kEps && b.success_rate() <= b.success_ci_high() + kEps)) {
      c.Fail(at + "success_rate", fmt::format("{} outside its interval [{}, {}]", b.success_rate(),
                                              b.success_ci_low(), b.success_ci_high()));
    }
    c.Range(at + "sigma_c", b.sigma_c(), 0.0, kMaxAbsPPx)
        .Range(at + "sigma_c_ci_low", b.sigma_c_ci_low(), 0.0, kMaxAbsPPx)
        .Range(at + "sigma_c_ci_high", b.sigma_c_ci_high(), 0.0, kMaxAbsPPx);
    if (c.ok() && b.sigma_c_ci_low() > b.sigma_c_ci_high() + kEps) {
      c.Fail(at + "sigma_c_ci_low", "above sigma_c_ci_high");
    }
    // Bins of at least a thousandth of a column, starting within the columns' range.
    c.Range(at + "accuracy_bin_cols", b.accuracy_bin_cols(), 1e-3, 1.0)
        .Range(at + "accuracy_hist_min_bin", b.accuracy_hist_min_bin(), -kMaxAbsColumn * 1000, kMaxAbsColumn * 1000);
    if (c.ok() && std::abs(b.accuracy_hist_min_bin() * b.accuracy_bin_cols()) > kMaxAbsColumn) {
      c.Fail(at + "accuracy_hist_min_bin", fmt::format("{} bins of {} columns starts beyond {} columns",
                                                       b.accuracy_hist_min_bin(), b.accuracy_bin_cols(), kMaxAbsColumn));
    }
    c.Count(at + "accuracy_hist", static_cast<int>(b.accuracy_hist().size()), static_cast<int>(msg::kMaxHistBins));
    if (c.ok()) {
      uint64_t total = 0;
      for (auto count : b.accuracy_hist()) total += count;
      if (total > b.trials()) {
        c.Fail(at + "accuracy_hist", fmt::format("holds {} trials, more than trials = {}", total, b.trials()));
      }
    }
    c.Range(at + "cycle_mean_s", b.cycle_mean_s(), 0.0, kMaxCycleDurationS)
        .Range(at + "cycle_p50_s", b.cycle_p50_s(), 0.0, kMaxCycleDurationS)
        .Range(at + "cycle_p90_s", b.cycle_p90_s(), 0.0, kMaxCycleDurationS)
        .Range(at + "cycle_max_s", b.cycle_max_s(), 0.0, kMaxCycleDurationS);
    if (c.ok() && !(b.cycle_p50_s() <= b.cycle_p90_s() + kEps && b.cycle_p90_s() <= b.cycle_max_s() + kEps &&
                    b.cycle_mean_s() <= b.cycle_max_s() + kEps)) {
      c.Fail(at + "cycle_p50_s", "cycle statistics out of order (p50 <= p90 <= max, mean <= max)");
    }
    c.Range(at + "dropped_fraction", b.dropped_fraction(), 0.0, 1.0);
  }
  return c.reason();
}

std::string Validate(const msg::CycleRequest& request, const ValidationContext& context) {
  Checker c(context);
  c.Name("task", request.task().to_string())
      .KnownTask("task", request.task().to_string())
      .Count("max_cycles", request.max_cycles(), kMaxCyclesPerGrant);
  if (c.ok() && request.min_cycles() > request.max_cycles()) {
    c.Fail("min_cycles", fmt::format("{} above max_cycles {}", request.min_cycles(), request.max_cycles()));
  }
  if (c.ok() && (request.wanted_cycles() < request.min_cycles() || request.wanted_cycles() > request.max_cycles())) {
    c.Fail("wanted_cycles", fmt::format("{} outside [min_cycles, max_cycles] = [{}, {}]", request.wanted_cycles(),
                                        request.min_cycles(), request.max_cycles()));
  }
  c.Range("required_success_rate", request.required_success_rate(), 0.0, 1.0)
      .Range("weight", request.weight(), 0.0, 1e6);
  if (c.ok() && request.weight() <= 0.0) c.Fail("weight", "must be positive");
  if (c.ok() && request.deadline_unix_s() != 0.0) c.Finite("deadline_unix_s", request.deadline_unix_s());
  if (c.ok() && request.deadline_unix_s() < 0.0) c.Fail("deadline_unix_s", "negative");
  c.Timestamp("sent_at_unix_s", request.sent_at_unix_s());
  return c.reason();
}

std::string Validate(const msg::CycleGrant& grant, const ValidationContext& context) {
  Checker c(context);
  c.Name("task", grant.task().to_string())
      .KnownTask("task", grant.task().to_string())
      .Count("cycles", grant.cycles(), kMaxCyclesPerGrant)
      .Range("period_s", grant.period_s(), 0.0, kMaxPeriodS);
  if (c.ok() && grant.period_s() <= 0.0) c.Fail("period_s", "must be positive");
  c.Finite("start_unix_s", grant.start_unix_s()).Finite("deadline_unix_s", grant.deadline_unix_s());
  if (c.ok() && grant.start_unix_s() < 1e9) c.Fail("start_unix_s", "not a Unix time");
  if (c.ok() && grant.start_unix_s() > c.now() + 86400.0) c.Fail("start_unix_s", "more than a day ahead");
  if (c.ok() && grant.deadline_unix_s() != 0.0 && grant.deadline_unix_s() < grant.start_unix_s()) {
    c.Fail("deadline_unix_s", "before start_unix_s");
  }
  c.Timestamp("issued_at_unix_s", grant.issued_at_unix_s());
  if (c.ok() && grant.revision() == 0) {
    if (grant.cycles() == 0) c.Fail("cycles", "0 in the first revision (nothing to revoke)");
    const double late_s = c.now() - grant.start_unix_s();
    if (c.ok() && late_s > grant.period_s()) {
      c.Fail("start_unix_s", fmt::format("{:.3f} s in the past, more than one period ({:.3f} s)", late_s,
                                         grant.period_s()));
    }
    if (c.ok() && grant.deadline_unix_s() != 0.0 && grant.deadline_unix_s() < c.now()) {
      c.Fail("deadline_unix_s", fmt::format("passed {:.3f} s ago", c.now() - grant.deadline_unix_s()));
    }
  }
  return c.reason();
}

std::string Validate(const msg::TaskOutcome& outcome, const ValidationContext& context) {
  Checker c(context);
  c.Name("task", outcome.task().to_string()).KnownTask("task", outcome.task().to_string());
  if (c.ok() && context.is_known_grant && !context.is_known_grant(outcome.grant_id())) {
    c.Fail("grant_id", fmt::format("unknown grant {}:{}", outcome.grant_id().epoch(), outcome.grant_id().seq()));
  }
  c.Count("cycles_executed + cycles_dropped + cycles_returned",
          outcome.cycles_executed() + outcome.cycles_dropped() + outcome.cycles_returned(), kMaxCyclesPerGrant)
      .Range("final_p_px", outcome.final_p_px(), -kMaxAbsPPx, kMaxAbsPPx)
      .Finite("utility", outcome.utility())
      .Timestamp("finished_at_unix_s", outcome.finished_at_unix_s());
  if (c.ok()) {
    const std::string failure = outcome.failure().to_string();
    for (size_t i = 0; i < failure.size(); ++i) {
      const auto byte = static_cast<unsigned char>(failure[i]);
      if (byte < 0x20 || byte > 0x7e) {
        c.Fail("failure", fmt::format("byte {} (0x{:02x}) is not printable ASCII", i, static_cast<unsigned>(byte)));
        break;
      }
    }
  }
  return c.reason();
}

std::string Validate(const msg::StereoFrame& frame, const ValidationContext& context) {
  Checker c(context);
  if (frame.width() != msg::kFrameWidth || frame.height() != msg::kFrameHeight) {
    c.Fail("width x height", fmt::format("{} x {}, expected {} x {}", frame.width(), frame.height(),
                                         msg::kFrameWidth, msg::kFrameHeight));
  }
  c.Timestamp("left_exposure_unix_s", frame.left_exposure_unix_s())
      .Timestamp("right_exposure_unix_s", frame.right_exposure_unix_s());
  if (c.ok() && std::abs(frame.left_exposure_unix_s() - frame.right_exposure_unix_s()) > 1.0) {
    c.Fail("right_exposure_unix_s", "more than 1 s from left_exposure_unix_s");
  }
  return c.reason();
}

std::string Validate(const msg::VergenceTelemetry& t, const ValidationContext& context) {
  Checker c(context);
  c.Name("task", t.task().to_string()).KnownTask("task", t.task().to_string());
  if (c.ok() && static_cast<uint32_t>(t.drive_state()) > static_cast<uint32_t>(msg::DRIVE_DISABLED)) {
    c.Fail("drive_state", fmt::format("{} is not a DriveState", static_cast<uint32_t>(t.drive_state())));
  }
  c.Count("cycle_index", t.cycle_index(), kMaxCyclesPerGrant)
      .Range("p_col", t.p_col(), -kMaxAbsColumn, kMaxAbsColumn)
      .Range("p2_col", t.p2_col(), -kMaxAbsColumn, kMaxAbsColumn)
      .Range("p_px", t.p_px(), -kMaxAbsPPx, kMaxAbsPPx)
      .Range("action_deg", t.action_deg(), -360.0, 360.0)
      .Range("vergence_deg", t.vergence_deg(), -360.0, 360.0)
      .Range("pan_deg", t.pan_deg(), -360.0, 360.0)
      .Range("tilt_deg", t.tilt_deg(), -360.0, 360.0)
      .Range("cycle_duration_s", t.cycle_duration_s(), 0.0, kMaxCycleDurationS)
      .Timestamp("t_unix_s", t.t_unix_s());
  return c.reason();
}

}  // namespace verge::dds
